//! Scenes: a RON file naming a camera, lights, an optional skybox and objects (mesh, effect,
//! textures per unit, uniform values, transform), the output size and the clear colour.
//!
//! Consumes a scene file; produces a [`Scene`] ready to render. Loading compiles only the
//! effects the scene names — each (effect, features) pair once, its pipeline shared by every
//! object that uses it — so an effect of the library that is broken but unused cannot stop a
//! scene. Textures and meshes are likewise made once per distinct source.
//!
//! One step per file: `file.rs` the format, its reading and validation ([`SceneFile`]);
//! `objects.rs` the objects drawn and the paths they name; `load.rs` the loading onto the GPU
//! (`Scene::load`, `Options`, `LoadReport`); `loaded.rs` the loaded `Scene` and its frames;
//! `passes.rs` its rendered textures. This file holds the frame state a scene fills semantics
//! from.

mod file;
#[cfg(feature = "gpu")]
mod load;
#[cfg(feature = "gpu")]
mod loaded;
mod objects;
#[cfg(feature = "gpu")]
mod passes;

use glam::{Mat4, Vec3};

use crate::uniforms;

pub use file::{
    Camera, Light, MAX_ARRAY_LAYERS, MAX_DEPTH, MAX_OBJECTS, MAX_RENDERED_SIZE, MAX_SCENE_BYTES,
    Motion, Object, Output, Rendered, SceneFile, Skybox, TextureSource, Transform,
};
#[cfg(feature = "gpu")]
pub use load::{LeftOut, LoadReport, Options};
#[cfg(feature = "gpu")]
pub use loaded::Scene;
pub use objects::{confine_files, confine_object, objects_of};
#[cfg(feature = "gpu")]
pub use passes::{face_view, order as pass_order};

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
