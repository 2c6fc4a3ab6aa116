//! `effectc render`: loads a scene (compiling only the effects it names), renders one frame
//! headlessly and writes it as a PNG.

use std::io::Write;
use std::path::PathBuf;

use effectc_runtime::{Backend, Gpu, Scene, Via, scene};

#[derive(clap::Args)]
pub struct RenderArgs {
    /// The scene file (.ron).
    scene: PathBuf,
    /// The PNG to write.
    #[arg(short, long)]
    output: PathBuf,
    /// Frame width (default: the scene's).
    #[arg(long)]
    width: Option<u32>,
    /// Frame height (default: the scene's).
    #[arg(long)]
    height: Option<u32>,
    /// Samples per pixel, 1 or 4 (default: the scene's).
    #[arg(long)]
    msaa: Option<u32>,
    /// Graphics API: vulkan, gl or auto.
    #[arg(long, default_value = "auto")]
    backend: Backend,
    /// Which compiled shaders wgpu is given: wgsl or spirv.
    #[arg(long, default_value = "wgsl")]
    via: Via,
}

pub fn run(args: &RenderArgs, out: &mut dyn Write, err: &mut dyn Write) -> u8 {
    match render(args) {
        Ok(summary) => {
            let _ = writeln!(out, "{summary}");
            0
        }
        Err(e) => {
            // The message already contains its causes (`object `ball`: effect …`).
            let _ = writeln!(err, "error: {e}");
            1
        }
    }
}

fn render(args: &RenderArgs) -> effectc_runtime::Result<String> {
    let gpu = Gpu::new(args.backend)?;
    let options = scene::Options {
        via: args.via,
        width: args.width,
        height: args.height,
        msaa: args.msaa,
        ..Default::default()
    };
    let mut scene = Scene::load(&gpu, &args.scene, &options)?;
    let frame = scene.render(&gpu)?;
    frame.save_png(&args.output)?;
    let r = &scene.report;
    Ok(format!(
        "rendered {} to {} ({}×{}, {} via {})\n{} of {} effects loaded: {}\n{}",
        args.scene.display(),
        args.output.display(),
        frame.width,
        frame.height,
        gpu.describe(),
        match args.via {
            Via::Wgsl => "WGSL",
            Via::Spirv => "SPIR-V",
        },
        r.effects.len(),
        r.library,
        r.variants.join(", "),
        r.resources()
    ))
}
