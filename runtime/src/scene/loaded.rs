//! A scene loaded onto the GPU: its draws, attachments and rendered textures, and its frames.
//!
//! Consumes what `load.rs` made; produces [`Frame`]s.

use std::path::PathBuf;

use glam::Vec3;

use super::file::{Camera, Object, SceneFile};
use super::load::LoadReport;
use super::{frame_state_of, passes};
use crate::Gpu;
use crate::error::Result;
use crate::frame::Frame;
use crate::render::{self, Attachments, Draw, Target};
use crate::uniforms;

/// A scene with everything made on the GPU, ready to render any number of frames.
pub struct Scene {
    pub file: SceneFile,
    pub path: PathBuf,
    pub report: LoadReport,
    pub(super) draws: Vec<Draw>,
    pub(super) attachments: Attachments,
    pub(super) rendered: RenderedTextures,
    /// What the last frame drew before the frame itself.
    pub(super) passes_drawn: Vec<String>,
    /// The objects drawn (the sky box first), one per draw, for their motion.
    pub(super) objects: Vec<Object>,
    /// The scene's time, in seconds ([`Scene::set_time`]).
    pub(super) time: f32,
    /// Every rendered texture drawn each frame, seen or not ([`Scene::draw_every_pass`]).
    pub(super) every_pass: bool,
}

/// The scene's rendered textures and what decides which a frame draws.
pub(super) struct RenderedTextures {
    pub(super) passes: Vec<passes::Pass>,
    /// Per frame draw: the passes whose textures it samples.
    pub(super) samples: Vec<std::collections::BTreeSet<usize>>,
    /// Per frame draw: its bounding sphere in the world; `None` for a sky box (always seen).
    pub(super) spheres: Vec<Option<passes::Sphere>>,
    /// Per frame draw: its origin in the world, where a map rendered from it is seen from.
    pub(super) centres: Vec<Vec3>,
    /// Per pass: the frame draws it shows.
    pub(super) pass_draws: Vec<Vec<usize>>,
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
            let every = self.every_pass;
            let visible: Vec<bool> = r
                .spheres
                .iter()
                .map(|s| every || s.is_none_or(|s| passes::in_view(world_to_clip, s)))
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

    /// Makes every later frame time its render pass on the GPU ([`Frame::gpu_ms`]), where the
    /// adapter has timestamp queries; returns whether it has.
    pub fn time_gpu(&mut self, gpu: &Gpu) -> bool {
        self.attachments.time_passes(gpu)
    }

    /// Makes every later frame draw every rendered texture some object samples, whether or not
    /// the camera sees that object (a texture exported for a page whose camera moves).
    pub fn draw_every_pass(&mut self) {
        self.every_pass = true;
    }

    /// Each rendered texture as the last frame left it, read back from the GPU.
    ///
    /// # Errors
    /// The readback failed.
    pub fn rendered_texels(
        &self,
        gpu: &Gpu,
    ) -> Result<Vec<(super::file::Rendered, crate::texture::Texels)>> {
        self.rendered
            .passes
            .iter()
            .map(|p| {
                let texels = render::read_back_texels(gpu, &p.target.texture)?;
                Ok((p.target.source.clone(), texels))
            })
            .collect()
    }

    pub fn draws(&self) -> &[Draw] {
        &self.draws
    }
}
