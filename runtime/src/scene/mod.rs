//! Scenes: a RON file naming a camera, lights, an optional skybox and objects (mesh, effect,
//! textures per unit, uniform values, transform), the output size and the clear colour.
//!
//! Consumes a scene file; produces a [`Scene`] ready to render. Loading compiles only the
//! effects the scene names — each (effect, features) pair once, its pipeline shared by every
//! object that uses it — so an effect of the library that is broken but unused cannot stop a
//! scene. Textures and meshes are likewise made once per distinct source.
//!
//! One step per file: `file.rs` the format, its reading and validation ([`SceneFile`]);
//! `load.rs` the loading onto the GPU ([`Scene::load`], [`Options`], [`LoadReport`]); this file
//! the loaded [`Scene`] and its frames.

mod file;
mod load;

use std::path::PathBuf;

use glam::{Mat4, Vec3};

use crate::Gpu;
use crate::error::Result;
use crate::frame::Frame;
use crate::render::{self, Attachments, Draw, Target};
use crate::uniforms;

pub use file::{
    Camera, Light, MAX_ARRAY_LAYERS, MAX_OBJECTS, MAX_SCENE_BYTES, Object, Output, SceneFile,
    Skybox, TextureSource, Transform,
};
pub use load::{LoadReport, Options, confine_files, confine_object};

/// A scene with everything made on the GPU, ready to render any number of frames.
pub struct Scene {
    pub file: SceneFile,
    pub path: PathBuf,
    pub report: LoadReport,
    draws: Vec<Draw>,
    attachments: Attachments,
}

impl Scene {
    pub fn target(&self) -> Target {
        self.attachments.target()
    }

    /// The per-frame state the semantics are filled from.
    pub fn frame_state(&self) -> uniforms::Frame {
        let t = self.target();
        let cam = &self.file.camera;
        let mut lights = [(Vec3::ZERO, Vec3::ZERO); 2];
        for (slot, l) in lights.iter_mut().zip(&self.file.lights) {
            *slot = (l.position.into(), l.color.into());
        }
        uniforms::Frame {
            model_to_world: Mat4::IDENTITY,
            world_to_view: cam.world_to_view(),
            view_to_clip: cam.view_to_clip(t.width as f32 / t.height as f32),
            camera_position: cam.position.into(),
            lights,
            time: 0.0,
            viewport: (t.width as f32, t.height as f32),
            material: Default::default(),
        }
    }

    /// Renders one frame.
    ///
    /// # Errors
    /// wgpu reported an error, the device was lost, or the readback timed out.
    pub fn render(&mut self, gpu: &Gpu) -> Result<Frame> {
        let state = self.frame_state();
        let c = self.file.clear;
        render::render(
            gpu,
            &self.attachments,
            [c.0, c.1, c.2, c.3].map(f64::from),
            &mut self.draws,
            &state,
        )
    }

    /// Points the camera elsewhere (for tests and tools that look around a loaded scene).
    pub fn set_camera(&mut self, camera: Camera) {
        self.file.camera = camera;
    }

    pub fn draws(&self) -> &[Draw] {
        &self.draws
    }
}
