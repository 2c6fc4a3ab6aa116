//! Renders every scene of a folder at 256×256 and lays the frames out in one PNG, four to a
//! row, in file-name order: the contact sheet in the README.
//!
//! `cargo run --release -p effectc-runtime --example contact_sheet -- effects/scenes docs/contact-sheet.png`

use std::path::PathBuf;

use effectc_runtime::{Backend, Gpu, Scene, scene};

const CELL: u32 = 256;
const COLUMNS: u32 = 4;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let dir = PathBuf::from(args.next().unwrap_or_else(|| "effects/scenes".into()));
    let out = PathBuf::from(
        args.next()
            .unwrap_or_else(|| "docs/contact-sheet.png".into()),
    );
    let mut scenes: Vec<PathBuf> = std::fs::read_dir(&dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .collect();
    scenes.sort();
    if std::env::var_os("XDG_RUNTIME_DIR").is_none() {
        // Quiets Mesa's Wayland probe. SAFETY: no other thread has been started yet.
        unsafe { std::env::set_var("XDG_RUNTIME_DIR", std::env::temp_dir()) };
    }
    let gpu = Gpu::new(Backend::Auto)?;
    let rows = (scenes.len() as u32).div_ceil(COLUMNS);
    let mut sheet = image::RgbaImage::new(CELL * COLUMNS, CELL * rows);
    let options = scene::Options {
        width: Some(CELL),
        height: Some(CELL),
        ..Default::default()
    };
    for (i, path) in scenes.iter().enumerate() {
        let frame = Scene::load(&gpu, path, &options)?.render(&gpu)?;
        let img = image::RgbaImage::from_raw(frame.width, frame.height, frame.to_rgba8())
            .ok_or("frame size")?;
        let (x, y) = ((i as u32 % COLUMNS) * CELL, (i as u32 / COLUMNS) * CELL);
        image::imageops::overlay(&mut sheet, &img, i64::from(x), i64::from(y));
        println!("{}", path.display());
    }
    sheet.save(&out)?;
    println!("wrote {}", out.display());
    Ok(())
}
