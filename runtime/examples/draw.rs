//! The runtime without a scene file: compile an effect, bind textures to units the way
//! glActiveTexture/glBindTexture did, set uniforms by name, draw one frame and save it.
//!
//! `cargo run -p effectc-runtime --example draw -- effects/gloss_map.ron out/gloss.png`

use std::path::PathBuf;
use std::sync::Arc;

use effectc_compiler::effect::Value;
use effectc_runtime::mesh::MeshSource;
use effectc_runtime::render::{self, Attachments, Draw, GpuMesh, Pipeline, Samplers};
use effectc_runtime::texture::{Procedural, Texture};
use effectc_runtime::uniforms::{self, Uniforms};
use effectc_runtime::{Backend, Effect, Gpu, Target, Units, Via};
use glam::{Mat4, Vec3};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let effect_path = PathBuf::from(
        args.next()
            .unwrap_or_else(|| "effects/gloss_map.ron".into()),
    );
    let out = PathBuf::from(args.next().unwrap_or_else(|| "out/gloss.png".into()));

    let gpu = Gpu::new(Backend::Auto)?;
    let target = Target::new(256, 256);
    let effect = Arc::new(Effect::compile(&effect_path, &[])?);
    let pipeline = Arc::new(Pipeline::new(&gpu, effect.clone(), Via::Wgsl, &target)?);

    // glActiveTexture(GL_TEXTURE0); glBindTexture(GL_TEXTURE_2D, checker);
    let checker = Procedural::Checker {
        size: 256,
        squares: 8,
        a: (0.8, 0.3, 0.1),
        b: (0.2, 0.1, 0.05),
    };
    let mut units = Units::new();
    units.bind(
        0,
        Arc::new(Texture::upload(
            &gpu,
            &checker.generate()?.with_mipmaps(),
            "checker",
        )?),
    )?;

    // glUniform1f(glGetUniformLocation(program, "shininess"), 64.0), checked against the
    // bundle's layout: a wrong name or type is an error, not a silent no-op.
    let mut values = Uniforms::new(effect.name(), effect.bundle.uniform_block.as_ref());
    if values.has("shininess") {
        values.set("shininess", &Value::Float(64.0))?;
    }

    let sphere = MeshSource::Sphere {
        radius: 1.0,
        segments: 48,
        rings: 24,
    }
    .build(".".as_ref())?;
    let mesh = Arc::new(GpuMesh::upload(&gpu, &sphere, "sphere")?);
    let samplers = Samplers::default();
    let draw = Draw::new(&gpu, &samplers, "sphere", pipeline, mesh, &units, values)?;

    // Matrices, camera and lights fill the uniforms declared with a semantic.
    let eye = Vec3::new(0.0, -3.0, 1.0);
    let state = uniforms::Frame {
        model_to_world: Mat4::IDENTITY,
        world_to_view: Mat4::look_at_rh(eye, Vec3::ZERO, Vec3::Z),
        view_to_clip: Mat4::perspective_rh(50f32.to_radians(), 1.0, 0.1, 20.0),
        camera_position: eye,
        lights: [
            (Vec3::new(-2.0, -3.0, 3.0), Vec3::ONE),
            (Vec3::ZERO, Vec3::ZERO),
        ],
        light_world_to_clip: [glam::Mat4::IDENTITY; 2],
        time: 0.0,
        material: Default::default(),
        viewport: (256.0, 256.0),
    };
    let attachments = Attachments::new(&gpu, target)?;
    let frame = render::render(
        &gpu,
        &attachments,
        [0.02, 0.02, 0.03, 1.0],
        &mut [draw],
        &state,
    )?;
    frame.save_png(&out)?;
    println!("wrote {} ({})", out.display(), gpu.describe());
    Ok(())
}
