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
mod passes;

use std::path::PathBuf;

use glam::{Mat4, Vec3};

use crate::Gpu;
use crate::error::Result;
use crate::frame::Frame;
use crate::render::{self, Attachments, Draw, Target};
use crate::uniforms;

pub use file::{
    Camera, Light, MAX_ARRAY_LAYERS, MAX_DEPTH, MAX_OBJECTS, MAX_RENDERED_SIZE, MAX_SCENE_BYTES,
    Motion, Object, Output, Rendered, SceneFile, Skybox, TextureSource, Transform,
};
pub(crate) use load::implied_features;
pub use load::{LoadReport, Options, confine_files, confine_object, objects_of};

/// A scene with everything made on the GPU, ready to render any number of frames.
pub struct Scene {
    pub file: SceneFile,
    pub path: PathBuf,
    pub report: LoadReport,
    draws: Vec<Draw>,
    attachments: Attachments,
    rendered: RenderedTextures,
    /// What the last frame drew before the frame itself.
    passes_drawn: Vec<String>,
    /// The objects drawn (the sky box first), one per draw, for their motion.
    objects: Vec<Object>,
    /// The scene's time, in seconds ([`Scene::set_time`]).
    time: f32,
}

/// The scene's rendered textures and what decides which a frame draws.
struct RenderedTextures {
    passes: Vec<passes::Pass>,
    /// Per frame draw: the passes whose textures it samples.
    samples: Vec<std::collections::BTreeSet<usize>>,
    /// Per frame draw: its bounding sphere in the world; `None` for a sky box (always seen).
    spheres: Vec<Option<passes::Sphere>>,
    /// Per frame draw: its origin in the world, where a map rendered from it is seen from.
    centres: Vec<Vec3>,
    /// Per pass: the frame draws it shows.
    pass_draws: Vec<Vec<usize>>,
}

/// The state a scene's semantics are filled from at time 0 in a `width × height` frame: its
/// camera and lights (no shadow map's light view: identity matrices).
pub fn frame_state_of(file: &SceneFile, width: u32, height: u32) -> uniforms::Frame {
    let cam = &file.camera;
    let mut lights = [(Vec3::ZERO, Vec3::ZERO); 2];
    for (slot, l) in lights.iter_mut().zip(&file.lights) {
        *slot = (l.position.into(), l.color.into());
    }
    uniforms::Frame {
        model_to_world: Mat4::IDENTITY,
        world_to_view: cam.world_to_view(),
        view_to_clip: cam.view_to_clip(width as f32 / height as f32),
        camera_position: cam.position.into(),
        lights,
        light_world_to_clip: [Mat4::IDENTITY; 2],
        time: 0.0,
        viewport: (width as f32, height as f32),
        material: Default::default(),
    }
}

impl Scene {
    pub fn target(&self) -> Target {
        self.attachments.target()
    }

    /// The per-frame state the semantics are filled from.
    pub fn frame_state(&self) -> uniforms::Frame {
        let t = self.target();
        let mut state = frame_state_of(&self.file, t.width, t.height);
        for (light, m) in self.rendered.passes.iter().filter_map(|p| p.light_view()) {
            if let Some(slot) = state.light_world_to_clip.get_mut(light as usize) {
                *slot = m;
            }
        }
        state.time = self.time;
        state
    }

    /// Renders one frame.
    ///
    /// # Errors
    /// wgpu reported an error, the device was lost, or the readback timed out.
    pub fn render(&mut self, gpu: &Gpu) -> Result<Frame> {
        let state = self.frame_state();
        let c = self.file.clear;
        let clear = [c.0, c.1, c.2, c.3].map(f64::from);
        let r = &mut self.rendered;
        if !r.passes.is_empty() {
            let world_to_clip = state.view_to_clip * state.world_to_view;
            let visible: Vec<bool> = r
                .spheres
                .iter()
                .map(|s| s.is_none_or(|s| passes::in_view(world_to_clip, s)))
                .collect();
            // What each pass sees: a cube map every direction, a view what is in its frustum.
            let seen: Vec<Vec<usize>> = r
                .passes
                .iter()
                .zip(&r.pass_draws)
                .map(|(p, shown)| match p.world_to_clip() {
                    // A shadow map's casters are drawn depth-only and a light map's object by the
                    // bake: they sample nothing there.
                    _ if p.samples_nothing() => Vec::new(),
                    None => shown.clone(),
                    Some(m) => shown
                        .iter()
                        .copied()
                        .filter(|d| r.spheres[*d].is_none_or(|s| passes::in_view(m, s)))
                        .collect(),
                })
                .collect();
            let needed = passes::needed(&r.samples, &visible, &seen);
            let cam = &self.file.camera;
            let drawn = passes::render(
                gpu,
                &mut r.passes,
                &needed,
                &r.centres,
                &state,
                clear,
                (cam.near, cam.far),
            )?;
            self.passes_drawn = drawn
                .iter()
                .map(|p| r.passes[*p].target.describe())
                .collect();
        }
        render::render(gpu, &self.attachments, clear, &mut self.draws, &state)
    }

    /// The passes the last frame drew before the frame itself, in order (a pass of a cycle once
    /// per bounce): `["ball cube map 6 × 256²"]`. A map no visible object samples, or one whose
    /// inputs did not change since it was drawn, is not among them.
    /// Makes the next frame draw every pass it needs again, as if everything had moved: what a
    /// frame costs when its rendered textures cannot be kept (the accuracy ladder times it so).
    pub fn forget_passes(&mut self) {
        for p in &mut self.rendered.passes {
            p.forget();
        }
    }

    pub fn passes_drawn(&self) -> &[String] {
        &self.passes_drawn
    }

    /// Moves the scene to time `t` (seconds): each object with a `motion` to where it is then,
    /// in the frame and in every rendered texture; the `Time` semantic reads it.
    pub fn set_time(&mut self, t: f32) {
        self.time = t;
        let r = &mut self.rendered;
        for (i, o) in self.objects.iter().enumerate() {
            if o.motion.is_none() {
                continue;
            }
            let m = o.model_at(t);
            if let Some(d) = self.draws.get_mut(i) {
                d.model_to_world = m;
            }
            let centre = m.transform_point3(Vec3::ZERO);
            if let Some(c) = r.centres.get_mut(i) {
                *c = centre;
            }
            if let Some(Some(sphere)) = r.spheres.get_mut(i) {
                sphere.0 = centre;
            }
            for (pass, shown) in r.passes.iter_mut().zip(&r.pass_draws) {
                if let Some(k) = shown.iter().position(|d| *d == i) {
                    pass.set_model(k, m);
                }
            }
        }
    }

    /// Points the camera elsewhere (for tests and tools that look around a loaded scene).
    pub fn set_camera(&mut self, camera: Camera) {
        self.file.camera = camera;
    }

    pub fn draws(&self) -> &[Draw] {
        &self.draws
    }
}
