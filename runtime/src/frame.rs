//! Frames read back from the GPU: RGBA8 sRGB (what a PNG holds) or RGBA32F linear (for exact
//! numeric checks), top row first.

use std::path::Path;

use crate::error::{Error, Result};
use crate::texture::linear_to_srgb;

#[derive(Clone, Debug, PartialEq)]
pub enum Pixels {
    Rgba8(Vec<u8>),
    Rgba32F(Vec<f32>),
}

/// A rendered frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    pub width: u32,
    pub height: u32,
    pub pixels: Pixels,
    /// Time the GPU spent in the render pass, where the adapter has timestamp queries.
    pub gpu_ms: Option<f64>,
}

impl Frame {
    /// The frame as RGBA8 sRGB (float frames are encoded, clamped to [0, 1]).
    pub fn to_rgba8(&self) -> Vec<u8> {
        match &self.pixels {
            Pixels::Rgba8(p) => p.clone(),
            Pixels::Rgba32F(p) => p
                .chunks_exact(4)
                .flat_map(|c| {
                    [
                        linear_to_srgb(c[0]),
                        linear_to_srgb(c[1]),
                        linear_to_srgb(c[2]),
                        c[3].clamp(0.0, 1.0),
                    ]
                })
                .map(|v| (v * 255.0 + 0.5) as u8)
                .collect(),
        }
    }

    /// The pixel at (x, y) as linear-light floats.
    pub fn linear(&self, x: u32, y: u32) -> Option<[f32; 4]> {
        if x >= self.width || y >= self.height {
            return None;
        }
        let i = ((y * self.width + x) * 4) as usize;
        Some(match &self.pixels {
            Pixels::Rgba8(p) => {
                let c = |v: u8| crate::texture::srgb_to_linear(f32::from(v) / 255.0);
                [
                    c(p[i]),
                    c(p[i + 1]),
                    c(p[i + 2]),
                    f32::from(p[i + 3]) / 255.0,
                ]
            }
            Pixels::Rgba32F(p) => [p[i], p[i + 1], p[i + 2], p[i + 3]],
        })
    }

    /// Writes the frame as a PNG, atomically (a temporary file renamed over the target).
    ///
    /// # Errors
    /// The file cannot be encoded or written.
    pub fn save_png(&self, path: &Path) -> Result<()> {
        use image::ImageEncoder as _;
        let mut png = Vec::new();
        image::codecs::png::PngEncoder::new(&mut png)
            .write_image(
                &self.to_rgba8(),
                self.width,
                self.height,
                image::ExtendedColorType::Rgba8,
            )
            .map_err(|e| Error::Write {
                path: path.to_path_buf(),
                message: e.to_string(),
            })?;
        let dir = path
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "frame.png".into());
        effectc_compiler::bundle::write_atomically(
            dir,
            &[(name, png)],
            effectc_compiler::bundle::Durability::Atomic,
        )
        .map_err(|e| Error::Write {
            path: path.to_path_buf(),
            message: e.to_string(),
        })
    }
}
