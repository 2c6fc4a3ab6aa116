//! Textures on the CPU and their upload: 2D images from PNG/JPEG, cube maps from six faces or a
//! cross, procedural test patterns, and full mip chains made with an sRGB-correct box filter.
//!
//! Consumes image files or a [`Procedural`] description; produces [`Texels`] (every mip level
//! of every layer, RGBA8 sRGB) and, on the GPU, a [`Texture`] ready to bind to a unit.
//!
//! Orientation follows OpenGL: row 0 in memory is t = 0. Image files store their top row
//! first, and GL programs flip them on load so that v = 0 is the bottom of the picture; 2D
//! images are flipped here the same way. Cube faces are not flipped: GL's cube-map table
//! already expects each face's top row first (see [`crate::cube`]).

use std::path::Path;

use effectc_compiler::effect::TextureKind;
use glam::{DVec3, Vec3};
use serde::{Deserialize, Serialize};

use crate::cube;
use crate::error::{Error, Result};

/// Largest width or height accepted for a texture or an image file.
pub const MAX_TEXTURE_SIZE: u32 = 8192;
/// Largest image file, in bytes (read whole before its header is looked at).
pub const MAX_IMAGE_FILE_BYTES: u64 = 512 << 20;

/// One mip level of one layer: `width × height` RGBA8 texels as stored (sRGB-encoded colour
/// where its [`Texels`] are sRGB).
#[derive(Clone, Debug, PartialEq)]
pub struct Level {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
}

/// A texture's contents: one layer (2D) or six (cube, GL face order), each a mip chain.
#[derive(Clone, Debug, PartialEq)]
pub struct Texels {
    pub kind: TextureKind,
    /// `layers[layer][level]`.
    pub layers: Vec<Vec<Level>>,
    /// Whether the texels are sRGB-encoded colour, decoded when sampled and filtered in linear
    /// light (GL's `GL_SRGB8_ALPHA8`, WebGPU's `rgba8unorm-srgb`); otherwise they are sampled
    /// and filtered as stored (`GL_RGBA8`, `rgba8unorm`), OpenGL's default.
    pub srgb: bool,
}

impl Texels {
    /// A 2D texture with only its base level.
    pub fn new_2d(base: Level) -> Texels {
        Texels {
            kind: TextureKind::Tex2D,
            layers: vec![vec![base]],
            srgb: false,
        }
    }

    /// A cube map with only its base levels, faces in GL order.
    ///
    /// # Errors
    /// The faces are not square or not all the same size.
    pub fn new_cube(faces: [Level; 6], origin: &Path) -> Result<Texels> {
        let (w, h) = (faces[0].width, faces[0].height);
        for (i, f) in faces.iter().enumerate() {
            if f.width != f.height || f.width != w || f.height != h {
                return Err(Error::CubeMap {
                    path: origin.to_path_buf(),
                    message: format!(
                        "face {} is {}×{}; all six faces must be square and {w}×{h}",
                        cube::FACE_NAMES[i],
                        f.width,
                        f.height
                    ),
                });
            }
        }
        Ok(Texels {
            kind: TextureKind::Cube,
            layers: faces.into_iter().map(|f| vec![f]).collect(),
            srgb: false,
        })
    }

    pub fn width(&self) -> u32 {
        self.layers
            .first()
            .and_then(|l| l.first())
            .map_or(0, |l| l.width)
    }

    pub fn height(&self) -> u32 {
        self.layers
            .first()
            .and_then(|l| l.first())
            .map_or(0, |l| l.height)
    }

    pub fn mip_levels(&self) -> u32 {
        self.layers.first().map_or(0, |l| l.len() as u32)
    }

    /// Bytes of all levels of all layers: about 4/3 of the base level with a full chain.
    pub fn bytes(&self) -> usize {
        self.layers.iter().flatten().map(|l| l.rgba.len()).sum()
    }

    /// Bytes of the base level(s) alone.
    pub fn base_bytes(&self) -> usize {
        self.layers
            .iter()
            .filter_map(|l| l.first())
            .map(|l| l.rgba.len())
            .sum()
    }

    /// Replaces every layer's levels by a full chain down to 1×1, each level filtered from the
    /// one above it — in linear light for sRGB texels, as stored otherwise (what
    /// `glGenerateMipmap` does for `GL_SRGB8_ALPHA8` and `GL_RGBA8`). A depth texture keeps its
    /// base level only: depth is compared, not filtered.
    pub fn with_mipmaps(mut self) -> Texels {
        if self.kind.is_depth() {
            return self;
        }
        for layer in &mut self.layers {
            layer.truncate(1);
            while let Some(last) = layer.last() {
                if last.width == 1 && last.height == 1 {
                    break;
                }
                let next = downsample(last, self.srgb);
                layer.push(next);
            }
        }
        self
    }
}

/// The view of a texture of this kind.
#[cfg(feature = "gpu")]
pub fn view_dimension(kind: TextureKind) -> wgpu::TextureViewDimension {
    match kind {
        TextureKind::Tex2D | TextureKind::Depth2D => wgpu::TextureViewDimension::D2,
        TextureKind::Cube | TextureKind::DepthCube => wgpu::TextureViewDimension::Cube,
        TextureKind::Tex2DArray | TextureKind::Depth2DArray => wgpu::TextureViewDimension::D2Array,
    }
}

impl Texels {
    /// A 2D array from equally sized 2D textures, one layer each.
    ///
    /// # Errors
    /// No layers, a layer that is not 2D, or layers of different sizes.
    pub fn new_array(layers: Vec<Texels>, origin: &Path) -> Result<Texels> {
        let bad = |message: String| Error::Texture {
            path: origin.to_path_buf(),
            message,
        };
        let first = layers
            .first()
            .ok_or_else(|| bad("a 2D array needs at least one layer".into()))?;
        let (w, h) = (first.width(), first.height());
        let srgb = first.srgb;
        let mut out = Vec::with_capacity(layers.len());
        for (i, t) in layers.into_iter().enumerate() {
            if t.kind != TextureKind::Tex2D || t.layers.len() != 1 {
                return Err(bad(format!("layer {i} is not a 2D texture")));
            }
            if (t.width(), t.height()) != (w, h) {
                return Err(bad(format!(
                    "layer {i} is {}×{}, layer 0 is {w}×{h}",
                    t.width(),
                    t.height()
                )));
            }
            out.extend(t.layers.into_iter().map(|mut l| {
                l.truncate(1);
                l
            }));
        }
        Ok(Texels {
            kind: TextureKind::Tex2DArray,
            layers: out,
            srgb,
        })
    }

    /// Depth from the red channel (its stored value over 255, not decoded from sRGB), as 16-bit
    /// depth (two bytes a texel in [`Level::rgba`]): a depth texture of the same shape, for
    /// comparison sampling.
    pub fn into_depth(self) -> Texels {
        let kind = match self.kind {
            TextureKind::Cube | TextureKind::DepthCube => TextureKind::DepthCube,
            TextureKind::Tex2DArray | TextureKind::Depth2DArray => TextureKind::Depth2DArray,
            _ => TextureKind::Depth2D,
        };
        if self.kind.is_depth() {
            return self;
        }
        let layers = self
            .layers
            .into_iter()
            .map(|levels| {
                levels
                    .into_iter()
                    .take(1)
                    .map(|l| Level {
                        width: l.width,
                        height: l.height,
                        rgba: l
                            .rgba
                            .chunks_exact(4)
                            .flat_map(|p| (u16::from(p[0]) * 257).to_le_bytes())
                            .collect(),
                    })
                    .collect()
            })
            .collect();
        // Depth is a number, never a colour.
        Texels {
            kind,
            layers,
            srgb: false,
        }
    }
}

/// A stored channel value (0 to 1) as it is read: decoded to linear light for sRGB data, as
/// stored otherwise.
pub fn decode(v: f32, srgb: bool) -> f32 {
    if srgb { srgb_to_linear(v) } else { v }
}

/// A value as it is stored (0 to 1): sRGB-encoded for sRGB data, clamped otherwise.
pub fn encode(v: f32, srgb: bool) -> f32 {
    if srgb {
        linear_to_srgb(v)
    } else {
        v.clamp(0.0, 1.0)
    }
}

/// sRGB → linear, exact to the specification's piecewise curve.
pub fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

pub fn linear_to_srgb(c: f32) -> f32 {
    let c = c.clamp(0.0, 1.0);
    if c <= 0.003_130_8 {
        c * 12.92
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// Halves a level (each dimension down to at least 1) with a box filter, in linear light for
/// sRGB texels and on the stored values otherwise: each destination texel is the area-weighted
/// mean of the source texels it covers, which also handles odd sizes exactly. Alpha is
/// averaged as stored.
fn downsample(src: &Level, srgb: bool) -> Level {
    let (sw, sh) = (src.width as usize, src.height as usize);
    let (dw, dh) = ((sw / 2).max(1), (sh / 2).max(1));
    let mut lut = [0f32; 256];
    for (i, v) in lut.iter_mut().enumerate() {
        *v = decode(i as f32 / 255.0, srgb);
    }
    // Weights of the source texels each destination texel covers, along one axis.
    let footprints = |s: usize, d: usize| -> Vec<Vec<(usize, f32)>> {
        let scale = s as f64 / d as f64;
        (0..d)
            .map(|i| {
                let (a, b) = (i as f64 * scale, (i + 1) as f64 * scale);
                let mut taps = Vec::new();
                let mut x = a.floor() as usize;
                while (x as f64) < b && x < s {
                    let w = (b.min(x as f64 + 1.0) - a.max(x as f64)) / scale;
                    if w > 1e-9 {
                        taps.push((x, w as f32));
                    }
                    x += 1;
                }
                taps
            })
            .collect()
    };
    let fx = footprints(sw, dw);
    let fy = footprints(sh, dh);
    let mut rgba = vec![0u8; dw * dh * 4];
    for (y, ty) in fy.iter().enumerate() {
        for (x, tx) in fx.iter().enumerate() {
            let mut acc = [0f32; 4];
            for &(sy, wy) in ty {
                for &(sx, wx) in tx {
                    let w = wx * wy;
                    let p = (sy * sw + sx) * 4;
                    for c in 0..3 {
                        acc[c] += lut[src.rgba[p + c] as usize] * w;
                    }
                    acc[3] += src.rgba[p + 3] as f32 / 255.0 * w;
                }
            }
            let q = (y * dw + x) * 4;
            for c in 0..3 {
                rgba[q + c] = (encode(acc[c], srgb) * 255.0 + 0.5) as u8;
            }
            rgba[q + 3] = (acc[3].clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
        }
    }
    Level {
        width: dw as u32,
        height: dh as u32,
        rgba,
    }
}

/// Decodes a PNG or JPEG into a level with its top row first (as stored in the file).
///
/// # Errors
/// The file cannot be read or decoded, or is larger than [`MAX_TEXTURE_SIZE`] in either
/// dimension (checked from the header, before anything is decoded).
pub fn decode_image(path: &Path) -> Result<Level> {
    let image_err = |message: String| Error::Image {
        path: path.to_path_buf(),
        message,
    };
    let bytes = effectc_compiler::confine::read_file(path, MAX_IMAGE_FILE_BYTES)
        .map_err(|e| Error::read(path, e))?;
    let open = || {
        image::ImageReader::new(std::io::Cursor::new(bytes.as_slice()))
            .with_guessed_format()
            .map_err(|e| Error::read(path, e))
    };
    // The header first: a decompression bomb is refused before anything is decoded.
    let (w, h) = open()?
        .into_dimensions()
        .map_err(|e| image_err(e.to_string()))?;
    if w > MAX_TEXTURE_SIZE || h > MAX_TEXTURE_SIZE {
        return Err(image_err(format!(
            "{w}×{h} is larger than {MAX_TEXTURE_SIZE}×{MAX_TEXTURE_SIZE} (MAX_TEXTURE_SIZE)"
        )));
    }
    let reader = open()?;
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(MAX_TEXTURE_SIZE);
    limits.max_image_height = Some(MAX_TEXTURE_SIZE);
    limits.max_alloc = Some(u64::from(MAX_TEXTURE_SIZE) * u64::from(MAX_TEXTURE_SIZE) * 4 * 2);
    let mut reader = reader;
    reader.limits(limits);
    let img = reader.decode().map_err(|e| image_err(e.to_string()))?;
    let rgba = img.to_rgba8();
    Ok(Level {
        width: rgba.width(),
        height: rgba.height(),
        rgba: rgba.into_raw(),
    })
}

fn flip_rows(level: &mut Level) {
    let row = level.width as usize * 4;
    let h = level.height as usize;
    for y in 0..h / 2 {
        let (top, bottom) = level.rgba.split_at_mut((h - 1 - y) * row);
        top[y * row..(y + 1) * row].swap_with_slice(&mut bottom[..row]);
    }
}

/// A 2D texture from an image file, flipped so that t = 0 is the picture's bottom row.
///
/// # Errors
/// As [`decode_image`].
pub fn load_2d(path: &Path) -> Result<Texels> {
    let mut level = decode_image(path)?;
    flip_rows(&mut level);
    Ok(Texels::new_2d(level))
}

/// A cube map from six face images in GL order (+X −X +Y −Y +Z −Z).
///
/// # Errors
/// A face cannot be decoded, or the faces are not square and equal in size.
pub fn load_cube_faces(paths: &[&Path; 6]) -> Result<Texels> {
    let mut faces = Vec::with_capacity(6);
    for p in paths {
        faces.push(decode_image(p)?);
    }
    let faces: [Level; 6] = faces.try_into().map_err(|_| Error::Invalid {
        message: "a cube map needs six faces".into(),
    })?;
    Texels::new_cube(faces, paths[0])
}

/// A cube map from one image laid out as a horizontal cross, 4 × 3 faces:
/// ```text
///        +Y
///    -X  +Z  +X  -Z
///        -Y
/// ```
/// (the layout of most published sky-box crosses, seen from inside the box).
///
/// # Errors
/// The image cannot be decoded or is not 4:3.
pub fn load_cube_cross(path: &Path) -> Result<Texels> {
    let img = decode_image(path)?;
    let size = img.width / 4;
    if size == 0 || img.width != size * 4 || img.height != size * 3 {
        return Err(Error::CubeMap {
            path: path.to_path_buf(),
            message: format!(
                "a horizontal cross is 4 × 3 square faces; this image is {}×{}",
                img.width, img.height
            ),
        });
    }
    // (column, row) of each face in GL order.
    const CELLS: [(u32, u32); 6] = [(2, 1), (0, 1), (1, 0), (1, 2), (1, 1), (3, 1)];
    let faces = CELLS.map(|(cx, cy)| {
        let mut rgba = Vec::with_capacity((size * size * 4) as usize);
        for y in 0..size {
            let start = (((cy * size + y) * img.width + cx * size) * 4) as usize;
            rgba.extend_from_slice(&img.rgba[start..start + (size * 4) as usize]);
        }
        Level {
            width: size,
            height: size,
            rgba,
        }
    });
    Texels::new_cube(faces, path)
}

/// Generated test textures: no binary assets needed, and every one is made so that a wrong
/// orientation, a swapped face or a wrong filter is visible.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub enum Procedural {
    /// `squares × squares` checkerboard of two colours.
    Checker {
        size: u32,
        squares: u32,
        #[serde(default = "white")]
        a: (f32, f32, f32),
        #[serde(default = "dark")]
        b: (f32, f32, f32),
    },
    /// Thin lines on a background, with the cell at (0, 0) marked red so that flips show.
    Grid { size: u32, cells: u32 },
    /// Red grows with u and green with v, with a grid of `cells` cells: every texel says where
    /// it is.
    UvTest { size: u32, cells: u32 },
    /// Rounded bumps on a `count × count` lattice, as a grey height (or gloss) map.
    Bumps { size: u32, count: u32 },
    /// Cube map whose faces have distinct colours, a brightness gradient along s and t, and
    /// their name (`+X` …), which reads correctly from inside the cube.
    CubeTest { size: u32 },
    /// Cube map of a sky over a checkered ground with a sun: something to see in a reflection.
    Sky { size: u32 },
    /// The same sky as a sphere map (GL_SPHERE_MAP): what a mirror ball shows to a camera at
    /// the origin looking down −z with y up. Outside the unit disc: black.
    SkySphereMap { size: u32 },
}

fn white() -> (f32, f32, f32) {
    (0.9, 0.9, 0.9)
}
fn dark() -> (f32, f32, f32) {
    (0.15, 0.15, 0.2)
}

/// Base colour of each [`Procedural::CubeTest`] face, in linear light; at a face's centre the
/// gradient is at its middle value, so the texel there is `0.75 ×` this.
pub const CUBE_TEST_COLOURS: [(f32, f32, f32); 6] = [
    (1.0, 0.15, 0.1), // +X red
    (0.1, 0.9, 0.9),  // -X cyan
    (0.15, 1.0, 0.1), // +Y green
    (0.9, 0.1, 0.9),  // -Y magenta
    (0.15, 0.3, 1.0), // +Z blue
    (1.0, 0.9, 0.1),  // -Z yellow
];

impl Procedural {
    pub fn kind(&self) -> TextureKind {
        match self {
            Procedural::CubeTest { .. } | Procedural::Sky { .. } => TextureKind::Cube,
            _ => TextureKind::Tex2D,
        }
    }

    /// Changes the texture's size (for the accuracy ladder's texture-size settings).
    pub fn set_size(&mut self, new: u32) {
        match self {
            Procedural::Checker { size, .. }
            | Procedural::Grid { size, .. }
            | Procedural::UvTest { size, .. }
            | Procedural::Bumps { size, .. }
            | Procedural::CubeTest { size }
            | Procedural::Sky { size }
            | Procedural::SkySphereMap { size } => *size = new,
        }
    }

    fn size(&self) -> u32 {
        match self {
            Procedural::Checker { size, .. }
            | Procedural::Grid { size, .. }
            | Procedural::UvTest { size, .. }
            | Procedural::Bumps { size, .. }
            | Procedural::CubeTest { size }
            | Procedural::Sky { size }
            | Procedural::SkySphereMap { size } => *size,
        }
    }

    /// The base level(s).
    ///
    /// # Errors
    /// A size of 0 or over [`MAX_TEXTURE_SIZE`].
    pub fn generate(&self) -> Result<Texels> {
        self.generate_in(false)
    }

    /// As [`Procedural::generate`], in the given colour space: each texel holds the value the
    /// shader reads back, encoded as sRGB for sRGB texels (so sampling decodes it to the same
    /// value) and stored as it is otherwise.
    ///
    /// # Errors
    /// As [`Procedural::generate`].
    pub fn generate_in(&self, srgb: bool) -> Result<Texels> {
        let size = self.size();
        if size == 0 || size > MAX_TEXTURE_SIZE {
            return Err(Error::Invalid {
                message: format!(
                    "procedural texture size {size} is outside 1..={MAX_TEXTURE_SIZE} (MAX_TEXTURE_SIZE)"
                ),
            });
        }
        let level = |f: &dyn Fn(f32, f32) -> Vec3| {
            let mut rgba = Vec::with_capacity((size * size * 4) as usize);
            for y in 0..size {
                for x in 0..size {
                    let c = f(
                        (x as f32 + 0.5) / size as f32,
                        (y as f32 + 0.5) / size as f32,
                    );
                    rgba.extend(c.to_array().map(|v| (encode(v, srgb) * 255.0 + 0.5) as u8));
                    rgba.push(255);
                }
            }
            Level {
                width: size,
                height: size,
                rgba,
            }
        };
        let mut texels = match *self {
            Procedural::Checker { squares, a, b, .. } => {
                let n = squares.max(1) as f32;
                let (a, b) = (Vec3::from(a), Vec3::from(b));
                Texels::new_2d(level(&|u, v| {
                    if ((u * n).floor() + (v * n).floor()) as i64 % 2 == 0 {
                        a
                    } else {
                        b
                    }
                }))
            }
            Procedural::Grid { cells, .. } => {
                let n = cells.max(1) as f32;
                let line = 1.5 / size as f32 * n;
                Texels::new_2d(level(&|u, v| {
                    let (cu, cv) = (u * n, v * n);
                    let on_line = cu.fract() < line || cv.fract() < line;
                    if on_line {
                        Vec3::splat(0.9)
                    } else if cu < 1.0 && cv < 1.0 {
                        Vec3::new(0.8, 0.05, 0.05)
                    } else {
                        Vec3::new(0.05, 0.07, 0.12)
                    }
                }))
            }
            Procedural::UvTest { cells, .. } => {
                let n = cells.max(1) as f32;
                let line = 1.0 / size as f32 * n;
                Texels::new_2d(level(&|u, v| {
                    let on_line = (u * n).fract() < line || (v * n).fract() < line;
                    let c = Vec3::new(u, v, 0.25 + 0.5 * ((u * n).floor() as i32 % 2) as f32);
                    if on_line { Vec3::splat(1.0) } else { c * c }
                }))
            }
            Procedural::Bumps { count, .. } => {
                let n = count.max(1) as f32;
                Texels::new_2d(level(&|u, v| {
                    let (fu, fv) = ((u * n).fract() - 0.5, (v * n).fract() - 0.5);
                    let r = (fu * fu + fv * fv).sqrt() * 2.0;
                    let h = if r < 1.0 {
                        0.5 + 0.5 * (r * std::f32::consts::PI).cos()
                    } else {
                        0.0
                    };
                    // `level` stores what the shader reads back: exactly this height.
                    Vec3::splat(h)
                }))
            }
            Procedural::CubeTest { .. } => {
                let faces: Vec<Level> = (0..6)
                    .map(|face| {
                        let base = Vec3::from(CUBE_TEST_COLOURS[face]);
                        level(&|s, t| {
                            if glyph_at(cube::FACE_NAMES[face], s, t) {
                                return Vec3::splat(1.0);
                            }
                            // 0.5 at (0, 0) to 1.0 at (1, 1): 0.75 at the centre.
                            base * (0.5 + 0.25 * s + 0.25 * t)
                        })
                    })
                    .collect();
                Texels::new_cube(array6(faces)?, Path::new("CubeTest"))?
            }
            Procedural::Sky { .. } => {
                let faces: Vec<Level> = (0..6)
                    .map(|face| {
                        level(&|s, t| {
                            let d = cube::face_direction(face, f64::from(s), f64::from(t));
                            sky_colour(d.normalize())
                        })
                    })
                    .collect();
                Texels::new_cube(array6(faces)?, Path::new("Sky"))?
            }
            Procedural::SkySphereMap { .. } => {
                Texels::new_2d(level(
                    &|u, v| match sphere_map_direction(f64::from(u), f64::from(v)) {
                        Some(r) => sky_colour(r),
                        None => Vec3::ZERO,
                    },
                ))
            }
        };
        texels.srgb = srgb;
        Ok(texels)
    }
}

fn array6(faces: Vec<Level>) -> Result<[Level; 6]> {
    faces.try_into().map_err(|_| Error::Invalid {
        message: "a cube map needs six faces".into(),
    })
}

/// The eye-space reflection direction a sphere map stores at (u, v): the inverse of
/// `uv = r.xy / m + 0.5`, `m = 2 √(rx² + ry² + (rz + 1)²)`. The ball's normal there is
/// n = (2u − 1, 2v − 1, √(1 − x² − y²)), and the view ray (0, 0, −1) reflects to
/// r = (2 nz nx, 2 nz ny, 2 nz² − 1). `None` outside the unit disc.
pub fn sphere_map_direction(u: f64, v: f64) -> Option<DVec3> {
    let (x, y) = (2.0 * u - 1.0, 2.0 * v - 1.0);
    let zz = 1.0 - x * x - y * y;
    if zz < 0.0 {
        return None;
    }
    let z = zz.sqrt();
    Some(DVec3::new(2.0 * z * x, 2.0 * z * y, 2.0 * z * z - 1.0))
}

/// The [`Procedural::Sky`] colour seen along a unit direction (y up).
pub fn sky_colour(d: DVec3) -> Vec3 {
    let sun = DVec3::new(0.5, 0.55, -0.67).normalize();
    if d.y >= 0.0 {
        let h = d.y as f32;
        let horizon = Vec3::new(0.75, 0.85, 0.95);
        let zenith = Vec3::new(0.12, 0.3, 0.75);
        let mut c = horizon.lerp(zenith, h.sqrt());
        let cos_sun = d.dot(sun) as f32;
        if cos_sun > 0.995 {
            c = Vec3::new(1.0, 0.95, 0.8);
        } else {
            c += Vec3::new(0.6, 0.5, 0.3) * cos_sun.max(0.0).powi(64);
        }
        c.min(Vec3::ONE)
    } else {
        // Ground plane at y = -1 seen from the origin: checker of 1-unit squares.
        let k = -1.0 / d.y;
        let (x, z) = (d.x * k, d.z * k);
        let fade = (1.0 - (-d.y as f32)).powi(8);
        let checker = if (x.floor() + z.floor()) as i64 % 2 == 0 {
            Vec3::new(0.35, 0.3, 0.22)
        } else {
            Vec3::new(0.12, 0.2, 0.1)
        };
        checker.lerp(Vec3::new(0.6, 0.65, 0.7), fade)
    }
}

/// 3×5 bitmaps of the characters in face names, rows top to bottom.
fn glyph(c: char) -> [u8; 5] {
    match c {
        '+' => [0b000, 0b010, 0b111, 0b010, 0b000],
        '-' => [0b000, 0b000, 0b111, 0b000, 0b000],
        'X' => [0b101, 0b101, 0b010, 0b101, 0b101],
        'Y' => [0b101, 0b101, 0b010, 0b010, 0b010],
        'Z' => [0b111, 0b001, 0b010, 0b100, 0b111],
        _ => [0; 5],
    }
}

/// Whether (s, t) falls on a stroke of `text`, written near the face's (s, t) = (1, 0)
/// corner and mirrored in s. Seen from inside the cube — a sky box — s runs right to left
/// across the four side faces (GL's cube-map table is left-handed), so the label reads
/// upright and unmirrored there, in the top left corner; a face that is swapped, mirrored or
/// rotated shows a wrong, mirrored or turned label.
fn glyph_at(text: &str, s: f32, t: f32) -> bool {
    let cell = 0.05; // one glyph pixel, in face units
    let (x0, y0) = (0.1, 0.1);
    let (gx, gy) = ((1.0 - s - x0) / cell, (t - y0) / cell);
    if gx < 0.0 || !(0.0..5.0).contains(&gy) {
        return false;
    }
    let index = (gx / 4.0) as usize;
    let col = gx as usize % 4;
    let Some(c) = text.chars().nth(index) else {
        return false;
    };
    col < 3 && glyph(c)[gy as usize] & (0b100 >> col) != 0
}

/// A texture on the GPU, with what it was made from kept for reports and checks.
#[derive(Debug)]
#[cfg(feature = "gpu")]
pub struct Texture {
    pub kind: TextureKind,
    pub width: u32,
    pub height: u32,
    pub mip_levels: u32,
    /// Bytes of all levels, as uploaded.
    pub bytes: usize,
    pub texture: wgpu::Texture,
    pub view: wgpu::TextureView,
}

#[cfg(feature = "gpu")]
impl Texture {
    /// Uploads every level of every layer as `Rgba8UnormSrgb` (sRGB texels) or `Rgba8Unorm`
    /// (stored values), depth kinds as `Depth16Unorm`.
    ///
    /// # Errors
    /// wgpu rejected the texture (too large for the device, out of memory).
    pub fn upload(gpu: &crate::Gpu, texels: &Texels, label: &str) -> Result<Texture> {
        let layers = texels.layers.len() as u32;
        let size = wgpu::Extent3d {
            width: texels.width(),
            height: texels.height(),
            depth_or_array_layers: layers,
        };
        // Depth kinds hold a 16-bit depth per texel: WebGPU lets depth16unorm, not depth32float,
        // be written from the CPU.
        let (format, aspect, texel_bytes) = if texels.kind.is_depth() {
            (
                wgpu::TextureFormat::Depth16Unorm,
                wgpu::TextureAspect::DepthOnly,
                2,
            )
        } else {
            (
                if texels.srgb {
                    wgpu::TextureFormat::Rgba8UnormSrgb
                } else {
                    wgpu::TextureFormat::Rgba8Unorm
                },
                wgpu::TextureAspect::All,
                4,
            )
        };
        gpu.scoped(label, "a texture", || {
            let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size,
                mip_level_count: texels.mip_levels().max(1),
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
                view_formats: &[],
            });
            for (layer, levels) in texels.layers.iter().enumerate() {
                for (mip, level) in levels.iter().enumerate() {
                    gpu.queue.write_texture(
                        wgpu::TexelCopyTextureInfo {
                            texture: &texture,
                            mip_level: mip as u32,
                            origin: wgpu::Origin3d {
                                x: 0,
                                y: 0,
                                z: layer as u32,
                            },
                            aspect,
                        },
                        &level.rgba,
                        wgpu::TexelCopyBufferLayout {
                            offset: 0,
                            bytes_per_row: Some(level.width * texel_bytes),
                            rows_per_image: Some(level.height),
                        },
                        wgpu::Extent3d {
                            width: level.width,
                            height: level.height,
                            depth_or_array_layers: 1,
                        },
                    );
                }
            }
            let view = texture.create_view(&wgpu::TextureViewDescriptor {
                label: Some(label),
                dimension: Some(view_dimension(texels.kind)),
                ..Default::default()
            });
            Texture {
                kind: texels.kind,
                width: size.width,
                height: size.height,
                mip_levels: texels.mip_levels(),
                bytes: texels.bytes(),
                texture,
                view,
            }
        })
    }
}
