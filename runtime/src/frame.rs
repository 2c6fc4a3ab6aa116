//! Frames read back from the GPU: RGBA8 (what a PNG holds) or RGBA32F (for exact numeric
//! checks), top row first; either holds what the fragment stages wrote, sRGB-encoded where the
//! frame is sRGB (a scene's `output.srgb`, GL's `GL_FRAMEBUFFER_SRGB`).

use std::path::Path;

use crate::error::{Error, Result};
use crate::texture::{decode, encode};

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
    /// Whether the values are sRGB-encoded colour (RGBA8 frames) or to be encoded when
    /// written as 8 bits (RGBA32F frames); otherwise they are the shaders' output as stored.
    pub srgb: bool,
    /// Time the GPU spent in the render pass, where timing was asked for ([`Scene::time_gpu`])
    /// and the adapter has timestamp queries.
    ///
    /// [`Scene::time_gpu`]: crate::Scene::time_gpu
    pub gpu_ms: Option<f64>,
}

impl Frame {
    /// The frame as RGBA8 (float frames clamped to [0, 1], and sRGB-encoded where the frame
    /// is sRGB).
    pub fn to_rgba8(&self) -> Vec<u8> {
        match &self.pixels {
            Pixels::Rgba8(p) => p.clone(),
            Pixels::Rgba32F(p) => p
                .chunks_exact(4)
                .flat_map(|c| {
                    [
                        encode(c[0], self.srgb),
                        encode(c[1], self.srgb),
                        encode(c[2], self.srgb),
                        c[3].clamp(0.0, 1.0),
                    ]
                })
                .map(|v| (v * 255.0 + 0.5) as u8)
                .collect(),
        }
    }

    /// The frame `k` times smaller each way, each pixel the mean of its k × k block (in linear
    /// light for an sRGB frame; a box filter, as the reference integrates a pixel): a frame
    /// rendered at k times the size, supersampled. Encoded as it came.
    ///
    /// # Errors
    /// `k` is 0, or does not divide both dimensions.
    pub fn reduce(&self, k: u32) -> Result<Frame> {
        if k == 0 || !self.width.is_multiple_of(k) || !self.height.is_multiple_of(k) {
            return Err(Error::Invalid {
                message: format!(
                    "a {}×{} frame cannot be reduced by {k}: the factor must divide both sides",
                    self.width, self.height
                ),
            });
        }
        let (w, h) = (self.width / k, self.height / k);
        let mut sums = vec![0f64; (w * h * 4) as usize];
        for y in 0..self.height {
            for x in 0..self.width {
                let Some(p) = self.linear(x, y) else { continue };
                let i = (((y / k) * w + x / k) * 4) as usize;
                for (s, v) in sums[i..i + 4].iter_mut().zip(p) {
                    *s += f64::from(v);
                }
            }
        }
        let n = f64::from(k * k);
        let mean = sums.iter().map(|s| (s / n) as f32);
        let pixels = match self.pixels {
            Pixels::Rgba32F(_) => Pixels::Rgba32F(mean.collect()),
            Pixels::Rgba8(_) => Pixels::Rgba8(
                mean.enumerate()
                    .map(|(i, v)| {
                        let v = if i % 4 == 3 {
                            v.clamp(0.0, 1.0)
                        } else {
                            encode(v, self.srgb)
                        };
                        (v * 255.0 + 0.5) as u8
                    })
                    .collect(),
            ),
        };
        Ok(Frame {
            width: w,
            height: h,
            pixels,
            srgb: self.srgb,
            gpu_ms: self.gpu_ms,
        })
    }

    /// The pixel at (x, y) as floats: decoded to linear light in an sRGB frame, as stored
    /// otherwise.
    pub fn linear(&self, x: u32, y: u32) -> Option<[f32; 4]> {
        if x >= self.width || y >= self.height {
            return None;
        }
        let i = ((y * self.width + x) * 4) as usize;
        Some(match &self.pixels {
            Pixels::Rgba8(p) => {
                let c = |v: u8| decode(f32::from(v) / 255.0, self.srgb);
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reduce_averages_blocks_in_the_frames_space() {
        let frame = |srgb| Frame {
            width: 2,
            height: 2,
            pixels: Pixels::Rgba8(vec![
                0, 0, 0, 255, 255, 255, 255, 255, 0, 0, 0, 255, 255, 255, 255, 255,
            ]),
            srgb,
            gpu_ms: None,
        };
        let one = |srgb| {
            frame(srgb)
                .reduce(2)
                .ok()
                .map(|f| (f.width, f.height, f.pixels))
        };
        // Black and white sRGB pixels average to linear 0.5, which is sRGB 188, not 128; stored
        // values average as they are.
        assert_eq!(
            one(true),
            Some((1, 1, Pixels::Rgba8(vec![188, 188, 188, 255])))
        );
        assert_eq!(
            one(false),
            Some((1, 1, Pixels::Rgba8(vec![128, 128, 128, 255])))
        );
        assert!(frame(false).reduce(3).is_err());
        assert!(frame(false).reduce(0).is_err());
        assert_eq!(frame(false).reduce(1).ok(), Some(frame(false)));
    }
}
