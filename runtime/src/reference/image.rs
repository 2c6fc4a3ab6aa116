//! The reference's textures: as floats (sRGB texels decoded to linear) (base level only: minification is
//! integrated by the pixel's samples, not approximated by mip levels), read by bilinear
//! lookups with GL's wrap modes and cube-face selection.

use effectc_compiler::effect::WrapMode;
use glam::{DVec2, DVec3, DVec4, Vec4};

use crate::cube;
use crate::texture::{self, Texels};

/// A texture as floats (sRGB texels decoded), base level only.
pub(super) struct Image {
    pub(super) size: (usize, usize),
    /// Per layer, row-major RGBA, as the shader samples it.
    pub(super) layers: Vec<Vec<Vec4>>,
}

impl Image {
    pub(super) fn new(t: &Texels) -> Image {
        let layers = t
            .layers
            .iter()
            .filter_map(|l| l.first())
            .map(|level| {
                level
                    .rgba
                    .chunks_exact(4)
                    .map(|p| {
                        // sRGB texels are decoded as the sampler decodes them; others are read
                        // as stored, as OpenGL samples a GL_RGBA8 texture.
                        let c = |v: u8| texture::decode(f32::from(v) / 255.0, t.srgb);
                        Vec4::new(c(p[0]), c(p[1]), c(p[2]), f32::from(p[3]) / 255.0)
                    })
                    .collect()
            })
            .collect();
        Image {
            size: (t.width() as usize, t.height() as usize),
            layers,
        }
    }

    /// Bilinear lookup at (u, v) in layer `layer`, wrapping as the sampler says.
    pub(super) fn bilinear(&self, layer: usize, uv: DVec2, wrap: (WrapMode, WrapMode)) -> DVec4 {
        let (w, h) = self.size;
        let Some(texels) = self.layers.get(layer) else {
            return DVec4::ZERO;
        };
        if w == 0 || h == 0 || !uv.is_finite() {
            return DVec4::ZERO;
        }
        let x = uv.x * w as f64 - 0.5;
        let y = uv.y * h as f64 - 0.5;
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = (x - x0, y - y0);
        let index = |i: f64, n: usize, mode: WrapMode| -> usize {
            let n_i = n as i64;
            let i = i as i64;
            match mode {
                WrapMode::Repeat => i.rem_euclid(n_i) as usize,
                WrapMode::ClampToEdge => i.clamp(0, n_i - 1) as usize,
                WrapMode::MirroredRepeat => {
                    let period = 2 * n_i;
                    let m = i.rem_euclid(period);
                    (if m < n_i { m } else { period - 1 - m }) as usize
                }
            }
        };
        let at = |xi: f64, yi: f64| -> DVec4 {
            let (cx, cy) = (index(xi, w, wrap.0), index(yi, h, wrap.1));
            texels[cy * w + cx].as_dvec4()
        };
        let top = at(x0, y0).lerp(at(x0 + 1.0, y0), fx);
        let bottom = at(x0, y0 + 1.0).lerp(at(x0 + 1.0, y0 + 1.0), fx);
        top.lerp(bottom, fy)
    }

    /// A cube-map lookup along `d` (length irrelevant).
    pub(super) fn cube(&self, d: DVec3) -> DVec4 {
        match cube::face_coords(d) {
            Some((face, s, t)) => self.bilinear(
                face,
                DVec2::new(s, t),
                (WrapMode::ClampToEdge, WrapMode::ClampToEdge),
            ),
            None => DVec4::ZERO,
        }
    }
}
