//! `cargo run -p effectc-example-wgpu -- frame.png [SIZE]`: draws the `texture` effect with wgpu
//! alone (see the library) and writes the frame.

use std::process::ExitCode;

fn main() -> ExitCode {
    let mut args = std::env::args().skip(1);
    let out = args.next().unwrap_or_else(|| "frame.png".into());
    let size = args.next().and_then(|s| s.parse().ok()).unwrap_or(256);
    let frame = match effectc_example_wgpu::draw(size, size) {
        Ok(f) => f,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    };
    match image::save_buffer(
        &out,
        &frame.rgba,
        frame.width,
        frame.height,
        image::ColorType::Rgba8,
    ) {
        Ok(()) => {
            println!(
                "wrote {out} ({size}×{size}, effect `{}` drawn with wgpu alone)",
                effectc_example_wgpu::effects::texture::NAME
            );
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: cannot write {out}: {e}");
            ExitCode::FAILURE
        }
    }
}
