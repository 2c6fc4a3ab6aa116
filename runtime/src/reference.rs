//! The reference renderer: ground truth on the CPU, without wgpu.
//!
//! Consumes a scene file; produces a linear RGBA32F [`Frame`] of the same size, made by ray
//! casting the scene's analytic shapes in f64 (sphere, cube, plane, cylinder, the six-sided
//! barrel, and the torus by sphere tracing its distance function) and evaluating each
//! supported effect's mathematics exactly: texture coordinates, texgen (the mesh layer's
//! [`texgen_uv`], the one definition the GPU's meshes are made with too), reflection vectors,
//! sphere-map coordinates, cube-face selection. Textures are filtered by area-weighted
//! supersampling of the pixel footprint: N × N stratified samples per pixel, each a bilinear
//! lookup in the base level, so minification is integrated rather than approximated by mip
//! levels. Rows of pixels are rendered in parallel on all cores (rayon).
//!
//! Supported effects (by effect name): `skybox`, `texture`, `texgen_planar`,
//! `texgen_cylindrical`, `texgen_spherical`, `cube_envmap`, `cube_envmap_perpixel`,
//! `sphere_envmap`.

use std::collections::HashMap;
use std::path::Path;

use effectc_compiler::confine::{Access, Folder};
use effectc_compiler::effect::{SamplerState, Value, WrapMode};
use glam::{DMat3, DMat4, DVec2, DVec3, DVec4, Vec4};
use rayon::prelude::*;

use crate::cube;
use crate::error::{Error, Result};
use crate::frame::{Frame, Pixels};
use crate::mesh::{MeshSource, TexGen, texgen_uv};
use crate::scene::{Object, SceneFile, TextureSource};
use crate::texture::{self, Texels};

/// How the reference renders.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    /// N: samples per pixel are N × N.
    pub samples: u32,
    pub width: Option<u32>,
    pub height: Option<u32>,
    /// As [`crate::scene::Options::allow_outside`].
    pub allow_outside: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            samples: 8,
            width: None,
            height: None,
            allow_outside: false,
        }
    }
}

/// A texture decoded to linear floats, base level only.
struct Image {
    size: (usize, usize),
    /// Per layer, row-major RGBA, linear.
    layers: Vec<Vec<Vec4>>,
}

impl Image {
    fn new(t: &Texels) -> Image {
        let layers = t
            .layers
            .iter()
            .filter_map(|l| l.first())
            .map(|level| {
                level
                    .rgba
                    .chunks_exact(4)
                    .map(|p| {
                        let c = |v: u8| texture::srgb_to_linear(f32::from(v) / 255.0);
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
    fn bilinear(&self, layer: usize, uv: DVec2, wrap: (WrapMode, WrapMode)) -> DVec4 {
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
    fn cube(&self, d: DVec3) -> DVec4 {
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

/// What an object's effect computes, with the uniforms it needs.
#[derive(Clone, Copy, Debug)]
enum Shading {
    Skybox,
    /// The mesh's texture coordinates (or the object's CPU texgen).
    Texture,
    Planar {
        s: DVec4,
        t: DVec4,
    },
    Cylindrical {
        height: f64,
    },
    Spherical,
    /// Reflection from a cube map, exact per pixel (the per-vertex effect's ideal).
    CubeReflection,
    SphereMapReflection,
}

struct Prepared {
    shape: MeshSource,
    model: DMat4,
    model_inv: DMat4,
    normal: DMat3,
    shading: Shading,
    texgen: Option<TexGen>,
    image: usize,
    wrap: (WrapMode, WrapMode),
}

struct Hit {
    t: f64,
    /// Model-space position and normal (unit), and the mesh's texture coordinate there.
    p: DVec3,
    n: DVec3,
    uv: DVec2,
}

/// Renders a scene file on the CPU.
///
/// # Errors
/// An object uses an effect or a mesh the reference does not model, or a texture cannot be
/// made.
pub fn render(file: &SceneFile, path: &Path, options: &Options) -> Result<Frame> {
    let access = Access::allowing_outside(options.allow_outside);
    let folder = Folder::of_file(path, &access);
    let dir = folder.dir.as_path();
    if let Some(s) = &file.skybox {
        crate::scene::confine_files(&folder, s.files())?;
    }
    for o in &file.objects {
        crate::scene::confine_object(&folder, o).map_err(|e| e.in_object(&o.name))?;
    }
    let width = options.width.unwrap_or(file.output.width);
    let height = options.height.unwrap_or(file.output.height);
    if width == 0 || height == 0 || width > 8192 || height > 8192 {
        return Err(Error::Invalid {
            message: format!("a reference frame of {width}×{height} is outside 1..=8192"),
        });
    }
    let n = options.samples.clamp(1, 64);

    let mut images: Vec<Image> = Vec::new();
    let mut image_index: HashMap<String, usize> = HashMap::new();
    let mut image_for = |source: &TextureSource| -> Result<usize> {
        let key = format!("{source:?}");
        if let Some(i) = image_index.get(&key) {
            return Ok(*i);
        }
        let texels = source.load(dir)?;
        images.push(Image::new(&texels));
        image_index.insert(key, images.len() - 1);
        Ok(images.len() - 1)
    };

    let mut sky = None;
    if let Some(s) = &file.skybox {
        sky = Some(image_for(&s.texture)?);
    }
    let mut objects = Vec::new();
    for o in &file.objects {
        objects.push(prepare(o, dir, &access, &mut image_for).map_err(|e| e.in_object(&o.name))?);
    }

    let cam = &file.camera;
    let aspect = f64::from(width) / f64::from(height);
    let view = cam.world_to_view_f64();
    let eye = dvec3(cam.position);
    let view_inv = view.inverse();
    let tan_half = (f64::from(cam.fov_y).to_radians() * 0.5).tan();
    let clear = DVec4::new(
        f64::from(file.clear.0),
        f64::from(file.clear.1),
        f64::from(file.clear.2),
        f64::from(file.clear.3),
    );

    let rows: Vec<Vec<f32>> = (0..height)
        .into_par_iter()
        .map(|y| {
            let mut row = Vec::with_capacity(width as usize * 4);
            for x in 0..width {
                let mut acc = DVec4::ZERO;
                for sy in 0..n {
                    for sx in 0..n {
                        let px = f64::from(x) + (f64::from(sx) + 0.5) / f64::from(n);
                        let py = f64::from(y) + (f64::from(sy) + 0.5) / f64::from(n);
                        let ndc = DVec2::new(
                            2.0 * px / f64::from(width) - 1.0,
                            1.0 - 2.0 * py / f64::from(height),
                        );
                        let dir_view =
                            DVec3::new(ndc.x * tan_half * aspect, ndc.y * tan_half, -1.0);
                        let d = view_inv.transform_vector3(dir_view).normalize();
                        acc += shade(eye, d, &view, &objects, &images, sky, clear);
                    }
                }
                let c = acc / f64::from(n * n);
                row.extend([c.x as f32, c.y as f32, c.z as f32, c.w as f32]);
            }
            row
        })
        .collect();
    Ok(Frame {
        width,
        height,
        pixels: Pixels::Rgba32F(rows.concat()),
        gpu_ms: None,
    })
}

fn dvec3(v: (f32, f32, f32)) -> DVec3 {
    DVec3::new(f64::from(v.0), f64::from(v.1), f64::from(v.2))
}

fn prepare(
    o: &Object,
    dir: &Path,
    access: &Access,
    image_for: &mut dyn FnMut(&TextureSource) -> Result<usize>,
) -> Result<Prepared> {
    let effect_path = dir.join(&o.effect);
    let effect = crate::Effect::open_with(&effect_path, &o.features, access)?;
    let name = effect.name().to_string();
    let uniform = |n: &str| -> Option<Value> {
        o.uniforms.get(n).cloned().or_else(|| {
            effect
                .bundle
                .uniform_block
                .as_ref()
                .and_then(|b| b.members.iter().find(|m| m.name == n))
                .and_then(|m| m.default.clone())
        })
    };
    let vec4 = |n: &str, d: DVec4| match uniform(n) {
        Some(Value::Vec4((a, b, c, e))) => {
            DVec4::new(f64::from(a), f64::from(b), f64::from(c), f64::from(e))
        }
        _ => d,
    };
    let shading = match name.as_str() {
        "skybox" => Shading::Skybox,
        "texture" => Shading::Texture,
        "texgen_planar" => Shading::Planar {
            s: vec4("planeS", DVec4::X),
            t: vec4("planeT", DVec4::Y),
        },
        "texgen_cylindrical" => Shading::Cylindrical {
            height: match uniform("height") {
                Some(Value::Float(h)) => f64::from(h),
                _ => 2.0,
            },
        },
        "texgen_spherical" => Shading::Spherical,
        "cube_envmap" | "cube_envmap_perpixel" => Shading::CubeReflection,
        "sphere_envmap" => Shading::SphereMapReflection,
        other => {
            return Err(Error::Invalid {
                message: format!("the reference renderer does not model effect `{other}`"),
            });
        }
    };
    let binding = effect.bundle.textures.first();
    let sampler: SamplerState = binding.map(|b| b.sampler_state.clone()).unwrap_or_default();
    let unit = binding.map_or(0, |b| b.unit);
    let image = match o.textures.get(&unit) {
        Some(source) => image_for(source)?,
        None => {
            return Err(Error::Invalid {
                message: format!("nothing is bound to unit {unit}"),
            });
        }
    };
    if matches!(o.mesh, MeshSource::Obj(_)) {
        return Err(Error::Invalid {
            message: "the reference renderer models the built-in shapes only, not OBJ files".into(),
        });
    }
    let model = o.transform.matrix().as_dmat4();
    Ok(Prepared {
        shape: o.mesh.clone(),
        model,
        model_inv: model.inverse(),
        normal: DMat3::from_mat4(model).inverse().transpose(),
        shading,
        texgen: o.texgen,
        image,
        wrap: (sampler.wrap.s, sampler.wrap.t),
    })
}

fn shade(
    eye: DVec3,
    d: DVec3,
    view: &DMat4,
    objects: &[Prepared],
    images: &[Image],
    sky: Option<usize>,
    clear: DVec4,
) -> DVec4 {
    let mut best: Option<(Hit, &Prepared)> = None;
    for o in objects {
        if matches!(o.shading, Shading::Skybox) {
            continue;
        }
        let origin = o.model_inv.transform_point3(eye);
        let dir = o.model_inv.transform_vector3(d);
        if let Some(hit) = intersect(&o.shape, origin, dir)
            && best.as_ref().is_none_or(|(b, _)| hit.t < b.t)
        {
            best = Some((hit, o));
        }
    }
    let sky_image = sky.or_else(|| {
        objects
            .iter()
            .find(|o| matches!(o.shading, Shading::Skybox))
            .map(|o| o.image)
    });
    let Some((hit, o)) = best else {
        return match sky_image.and_then(|i| images.get(i)) {
            Some(img) => with_alpha(img.cube(d)),
            None => clear,
        };
    };
    let Some(img) = images.get(o.image) else {
        return clear;
    };
    let world_p = o.model.transform_point3(hit.p);
    let world_n = (o.normal * hit.n).normalize();
    let c = match o.shading {
        Shading::Skybox => img.cube(d),
        Shading::Texture => {
            let uv = match o.texgen {
                Some(g) => texgen_uv(g, hit.p),
                None => hit.uv,
            };
            img.bilinear(0, uv, o.wrap)
        }
        Shading::Planar { s, t } => {
            let p4 = hit.p.extend(1.0);
            img.bilinear(0, DVec2::new(p4.dot(s), p4.dot(t)), o.wrap)
        }
        Shading::Cylindrical { height } => img.bilinear(
            0,
            texgen_uv(
                TexGen::Cylindrical {
                    height: height as f32,
                },
                hit.p,
            ),
            o.wrap,
        ),
        Shading::Spherical => img.bilinear(0, texgen_uv(TexGen::Spherical, hit.p), o.wrap),
        Shading::CubeReflection => {
            let i = (world_p - eye).normalize();
            img.cube(reflect(i, world_n))
        }
        Shading::SphereMapReflection => {
            let r = view_reflection(view, world_p, world_n);
            img.bilinear(
                0,
                sphere_map_uv(r),
                (WrapMode::ClampToEdge, WrapMode::ClampToEdge),
            )
        }
    };
    with_alpha(c)
}

fn with_alpha(c: DVec4) -> DVec4 {
    DVec4::new(c.x, c.y, c.z, 1.0)
}

/// I − 2 (N·I) N.
pub fn reflect(i: DVec3, n: DVec3) -> DVec3 {
    i - 2.0 * n.dot(i) * n
}

/// The eye-space reflection of the view ray off a surface point.
fn view_reflection(view: &DMat4, world_p: DVec3, world_n: DVec3) -> DVec3 {
    let p = view.transform_point3(world_p);
    let n = view.transform_vector3(world_n).normalize();
    reflect(p.normalize(), n)
}

/// GL_SPHERE_MAP: uv = r.xy / m + 0.5 with m = 2 √(rx² + ry² + (rz + 1)²); at the singular
/// direction r = (0, 0, −1) m is 0 and the whole rim is the answer: (0.5, 1.0) is returned,
/// a point of the rim, rather than 0/0.
pub fn sphere_map_uv(r: DVec3) -> DVec2 {
    let m = 2.0 * (r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0)).sqrt();
    if m < 1e-12 {
        return DVec2::new(0.5, 1.0);
    }
    DVec2::new(r.x / m + 0.5, r.y / m + 0.5)
}

/// The nearest hit of a ray (model space, `d` not necessarily unit) with a built-in shape.
fn intersect(shape: &MeshSource, o: DVec3, d: DVec3) -> Option<Hit> {
    match *shape {
        MeshSource::Sphere { radius, .. } => sphere(o, d, f64::from(radius)),
        MeshSource::Cube { size } => cube_hit(o, d, f64::from(size) * 0.5),
        MeshSource::Plane { size, repeat, .. } => {
            let h = f64::from(size) * 0.5;
            // One-sided, as the culled mesh is: seen from +z only.
            if d.z >= 0.0 || o.z <= 0.0 {
                return None;
            }
            let t = -o.z / d.z;
            let p = o + d * t;
            if p.x.abs() > h || p.y.abs() > h {
                return None;
            }
            let uv = DVec2::new((p.x / h + 1.0) * 0.5, (p.y / h + 1.0) * 0.5) * f64::from(repeat);
            Some(Hit {
                t,
                p,
                n: DVec3::Z,
                uv,
            })
        }
        MeshSource::Cylinder {
            radius,
            height,
            caps,
            ..
        } => cylinder(o, d, f64::from(radius), f64::from(height), caps),
        MeshSource::Barrel { radius, height } => barrel(o, d, f64::from(radius), f64::from(height)),
        MeshSource::Torus { major, minor, .. } => torus(o, d, f64::from(major), f64::from(minor)),
        MeshSource::Obj(_) => None,
    }
}

fn sphere(o: DVec3, d: DVec3, r: f64) -> Option<Hit> {
    let a = d.dot(d);
    let b = o.dot(d);
    let c = o.dot(o) - r * r;
    let disc = b * b - a * c;
    if disc < 0.0 {
        return None;
    }
    let t = (-b - disc.sqrt()) / a;
    if t <= 0.0 {
        return None;
    }
    let p = o + d * t;
    let n = p / r;
    use std::f64::consts::{PI, TAU};
    let uv = DVec2::new(
        n.y.atan2(n.x) / TAU + 0.5,
        n.z.clamp(-1.0, 1.0).asin() / PI + 0.5,
    );
    Some(Hit { t, p, n, uv })
}

/// Entry into a convex solid bounded by planes n·p ≤ k (outward normals).
fn convex(o: DVec3, d: DVec3, planes: &[(DVec3, f64)]) -> Option<(f64, DVec3)> {
    let (mut t0, mut t1) = (0.0f64, f64::INFINITY);
    let mut normal = DVec3::ZERO;
    for &(n, k) in planes {
        let denom = n.dot(d);
        let dist = k - n.dot(o);
        if denom.abs() < 1e-300 {
            if dist < 0.0 {
                return None;
            }
            continue;
        }
        let t = dist / denom;
        if denom < 0.0 {
            if t > t0 {
                t0 = t;
                normal = n;
            }
        } else if t < t1 {
            t1 = t;
        }
        if t0 > t1 {
            return None;
        }
    }
    (t0 > 0.0 && normal != DVec3::ZERO).then_some((t0, normal))
}

fn cube_hit(o: DVec3, d: DVec3, h: f64) -> Option<Hit> {
    let planes = [
        (DVec3::X, h),
        (DVec3::NEG_X, h),
        (DVec3::Y, h),
        (DVec3::NEG_Y, h),
        (DVec3::Z, h),
        (DVec3::NEG_Z, h),
    ];
    let (t, n) = convex(o, d, &planes)?;
    let p = o + d * t;
    // The mesh's (u axis, v axis) per face normal.
    let (u, v) = if n == DVec3::X {
        (DVec3::NEG_Z, DVec3::Y)
    } else if n == DVec3::NEG_X {
        (DVec3::Z, DVec3::Y)
    } else if n == DVec3::Y {
        (DVec3::X, DVec3::NEG_Z)
    } else if n == DVec3::NEG_Y {
        (DVec3::X, DVec3::Z)
    } else if n == DVec3::Z {
        (DVec3::X, DVec3::Y)
    } else {
        (DVec3::NEG_X, DVec3::Y)
    };
    let uv = DVec2::new((p.dot(u) / h + 1.0) * 0.5, (p.dot(v) / h + 1.0) * 0.5);
    Some(Hit { t, p, n, uv })
}

fn cylinder(o: DVec3, d: DVec3, r: f64, height: f64, caps: bool) -> Option<Hit> {
    use std::f64::consts::TAU;
    let half = height * 0.5;
    let mut best: Option<Hit> = None;
    let a = d.x * d.x + d.y * d.y;
    if a > 0.0 {
        let b = o.x * d.x + o.y * d.y;
        let c = o.x * o.x + o.y * o.y - r * r;
        let disc = b * b - a * c;
        if disc >= 0.0 {
            for t in [(-b - disc.sqrt()) / a, (-b + disc.sqrt()) / a] {
                let p = o + d * t;
                // The outside of the tube only (back faces are culled on the GPU too).
                let n = DVec3::new(p.x, p.y, 0.0) / r;
                if t > 0.0 && p.z.abs() <= half && n.dot(d) < 0.0 {
                    let uv = DVec2::new(p.y.atan2(p.x) / TAU + 0.5, p.z / height + 0.5);
                    best = Some(Hit { t, p, n, uv });
                    break;
                }
            }
        }
    }
    if caps {
        for (z, n) in [(-half, DVec3::NEG_Z), (half, DVec3::Z)] {
            if d.z.abs() > 0.0 && n.dot(d) < 0.0 {
                let t = (z - o.z) / d.z;
                let p = o + d * t;
                if t > 0.0
                    && p.x * p.x + p.y * p.y <= r * r
                    && best.as_ref().is_none_or(|b| t < b.t)
                {
                    let uv = DVec2::new(0.5 + 0.5 * p.x / r, 0.5 + 0.5 * p.y / r);
                    best = Some(Hit { t, p, n, uv });
                }
            }
        }
    }
    best
}

fn barrel(o: DVec3, d: DVec3, r: f64, height: f64) -> Option<Hit> {
    use std::f64::consts::{PI, TAU};
    let apothem = r * (PI / 6.0).cos();
    let mut planes: Vec<(DVec3, f64)> = (0..6)
        .map(|i| {
            // Side i spans u in [i/6, (i+1)/6], angle u·2π − π.
            let mid = (f64::from(i) + 0.5) / 6.0 * TAU - PI;
            (DVec3::new(mid.cos(), mid.sin(), 0.0), apothem)
        })
        .collect();
    planes.push((DVec3::Z, height * 0.5));
    planes.push((DVec3::NEG_Z, height * 0.5));
    let (t, n) = convex(o, d, &planes)?;
    let p = o + d * t;
    let uv = if n.z.abs() > 0.5 {
        DVec2::new(0.5 + 0.5 * p.x / r, 0.5 + 0.5 * p.y / r)
    } else {
        DVec2::new(p.y.atan2(p.x) / TAU + 0.5, p.z / height + 0.5)
    };
    Some(Hit { t, p, n, uv })
}

/// Sphere tracing of the torus's distance function, refined until the step is below 1e-12.
fn torus(o: DVec3, d: DVec3, major: f64, minor: f64) -> Option<Hit> {
    use std::f64::consts::TAU;
    let len = d.length();
    let dn = d / len;
    let sdf = |p: DVec3| DVec2::new(p.x.hypot(p.y) - major, p.z).length() - minor;
    // Start where the ray enters the bounding sphere.
    let bound = major + minor;
    let b = o.dot(dn);
    let c = o.dot(o) - bound * bound;
    let disc = b * b - c;
    if disc < 0.0 {
        return None;
    }
    let mut t = (-b - disc.sqrt()).max(0.0);
    let t_end = -b + disc.sqrt();
    for _ in 0..512 {
        let p = o + dn * t;
        let dist = sdf(p);
        if dist.abs() < 1e-12 {
            let ring = DVec3::new(p.x, p.y, 0.0).normalize_or_zero() * major;
            let n = (p - ring).normalize_or(DVec3::Z);
            let theta = (p.z).atan2(p.x.hypot(p.y) - major);
            let uv = DVec2::new(
                p.y.atan2(p.x) / TAU + 0.5,
                (-theta + std::f64::consts::PI) / TAU,
            );
            return Some(Hit {
                t: t / len,
                p,
                n,
                uv,
            });
        }
        t += dist;
        if t > t_end {
            return None;
        }
    }
    None
}
