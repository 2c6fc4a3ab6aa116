//! The reference renderer: ground truth on the CPU, without wgpu.
//!
//! Consumes a scene file; produces a linear RGBA32F [`Frame`] of the same size, made by ray
//! casting in f64 and evaluating each supported effect's mathematics exactly: texture
//! coordinates, texgen (the mesh layer's [`texgen_uv`], the one definition the GPU's meshes are
//! made with too), reflection vectors, sphere-map coordinates, cube-face selection.
//!
//! Rays meet the triangles the GPU draws (`triangles`: the object's own mesh, through a
//! bounding volume hierarchy), and what the scene gives or evaluates at vertices is
//! interpolated over them as the rasterizer does: normals, coordinates, tangents, GL's texgen
//! (per vertex, with or without the seam fix), `cube_envmap`'s per-vertex reflection. With
//! [`Options::ideal_shapes`] they meet the ideal surfaces instead (`shapes`: sphere, cube,
//! plane, cylinder, the six-sided barrel, and the torus by sphere tracing its distance
//! function) and every value is evaluated per pixel: the ideal the scene approximates, which
//! the accuracy ladder and the stability tests judge against.
//!
//! Textures are filtered by area-weighted supersampling of the pixel footprint: N × N jittered
//! stratified samples per pixel (a fixed hash, so the same bytes every run), each a bilinear
//! lookup in the base level (`image`), so minification is integrated rather than approximated
//! by mip levels. Rows of pixels are rendered in parallel on all cores (rayon).
//!
//! Supported effects (by effect name): `skybox`, `texture`, `texgen_planar`,
//! `texgen_cylindrical`, `texgen_spherical`, `cube_envmap`, `cube_envmap_perpixel`,
//! `sphere_envmap`, `gloss_map` (both features), `light_map`, `multitexture`,
//! `multitexture_light`, `bump_map` (with the mesh's tangents; with ideal shapes on the
//! flat-faced cube and plane only, whose tangents are exact), and the shadow scenes'
//! `shadowed`. Meshes are the built-in shapes and OBJ files.
//!
//! Rendered textures are traced, not rendered: a dynamic environment map
//! (`Rendered(CubeFrom)`) by reflection rays from the surface point itself, recursively, with as
//! many mirror hits as the map's bounces (`depth + 1`; a mirror reached with none left shows the
//! clear colour, as a map of bounce 0 shows another mirror); a shadow map by a shadow ray to the
//! light; a light map by the bake's lighting evaluated at the point (ambient plus each light's
//! N·L, clamped to 1 as the map stores it); a view (`Rendered(View)`) by rendering the view's
//! camera with the reference itself, without the objects that sample it.

mod image;
mod shapes;
mod triangles;

use image::Image;

use std::collections::HashMap;
use std::path::Path;

use effectc_compiler::confine::{Access, Folder};
use effectc_compiler::effect::{FramebufferSrgb, SamplerState, Value, WrapMode};
use glam::{DMat3, DMat4, DVec2, DVec3, DVec4, Vec4};
use rayon::prelude::*;

use crate::error::{Error, Result};
use crate::frame::{Frame, Pixels};
use crate::mesh::{MeshSource, TexGen, texgen_uv};
use crate::scene::{Object, Rendered, SceneFile, TextureSource};

/// How the reference renders.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    /// N: samples per pixel are N × N.
    pub samples: u32,
    pub width: Option<u32>,
    pub height: Option<u32>,
    /// As [`crate::scene::Options::allow_outside`].
    pub allow_outside: bool,
    /// Renders the ideal the scene approximates: the built-in shapes' true surfaces (sphere,
    /// torus, cylinder) with their exact normals, and every value the scene gives or
    /// evaluates at vertices (texgen, a per-vertex reflection) evaluated exactly per pixel
    /// instead. Off, rays meet the triangles the GPU draws and those values are interpolated
    /// over them. OBJ meshes are their triangles either way. The accuracy ladder measures
    /// against the ideal: what tessellation, per-vertex evaluation and the seam cost.
    pub ideal_shapes: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            samples: 8,
            width: None,
            height: None,
            allow_outside: false,
            ideal_shapes: false,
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
    /// Reflection from a cube map: exact per pixel, or (`cube_envmap`) computed per vertex
    /// and interpolated over the mesh's triangles.
    CubeReflection,
    SphereMapReflection,
    /// A cube-map reflection whose map is rendered from the object: the reflection ray traced
    /// into the scene, `bounces` mirror hits in all (the map's `depth + 1`).
    Mirror {
        bounces: u32,
        exclude_self: bool,
    },
    /// `gloss_map`: ambient 0.05 plus light 0's Blinn-Phong diffuse and specular terms, the
    /// specular strength from the gloss map's red channel or a constant, shadowed by a shadow
    /// ray where a shadow map is bound.
    BlinnPhong {
        shininess: f64,
        strength: Strength,
        shadowed: bool,
    },
    /// The shadow scenes' `shadowed`: base × (0.25 + 0.75 × light 0's N·L × lit).
    ShadowedDiffuse,
    /// `light_map`: base × the baked light, min(ambient + Σ lights' N·L × colour, 1).
    LightMapped {
        ambient: DVec3,
    },
    /// `multitexture`: mix(base(uv), detail(uv × scale), 0.5 + 0.5 sin(model z × frequency)).
    Blend {
        second: Second,
        frequency: f64,
        detail_scale: f64,
    },
    /// `multitexture_light`: mix(night, day × E, smoothstep(0, width, luminance(E))), E the
    /// diffuse light of the scene's two lights.
    DayNight {
        second: Second,
        width: f64,
    },
    /// `bump_map`: Lambert from light 0 with the normal tilted in tangent space by the central
    /// differences of the height map one texel apart, as the effect computes them.
    Bump {
        second: Second,
        scale: f64,
    },
}

/// The texture on unit 1 and its wrap modes.
#[derive(Clone, Copy, Debug)]
struct Second {
    image: usize,
    wrap: (WrapMode, WrapMode),
}

/// Where `gloss_map`'s specular strength comes from.
#[derive(Clone, Copy, Debug)]
enum Strength {
    Constant(f64),
    /// The red channel of an image, at the mesh's coordinates.
    Map(usize),
}

struct Prepared {
    shape: MeshSource,
    model: DMat4,
    model_inv: DMat4,
    normal: DMat3,
    shading: Shading,
    texgen: Option<TexGen>,
    /// The texture on the effect's first unit; none for a traced map.
    image: Option<usize>,
    wrap: (WrapMode, WrapMode),
    /// The mesh's triangles, which rays meet instead of the ideal shape (always, unless the
    /// reference renders the ideal shapes; OBJ meshes always).
    triangles: Option<triangles::Triangles>,
    /// The effect's `GL_FRAMEBUFFER_SRGB`.
    framebuffer_srgb: FramebufferSrgb,
}

impl Prepared {
    /// The nearest hit of a model-space ray: the traced triangles, or the ideal shape.
    fn intersect(&self, o: DVec3, d: DVec3) -> Option<Hit> {
        match &self.triangles {
            Some(t) => t.intersect(o, d),
            None => shapes::intersect(&self.shape, o, d),
        }
    }
}

/// What every ray of a frame reads: the prepared objects, their images, the sky, the lights.
struct World<'a> {
    objects: &'a [Prepared],
    images: &'a [Image],
    sky: Option<usize>,
    clear: DVec4,
    view: DMat4,
    /// (world position, colour) of each scene light.
    lights: Vec<(DVec3, DVec3)>,
}

struct Hit {
    t: f64,
    /// Model-space position and normal (unit), and the mesh's texture coordinate there.
    p: DVec3,
    n: DVec3,
    uv: DVec2,
    /// The mesh's tangent along +u (the shapes whose faces are flat: cube and plane; their
    /// handedness is +1, u × v = n); on traced triangles, the mesh's, interpolated.
    tangent: Option<DVec3>,
    /// On traced triangles, the value the effect computes at vertices, interpolated.
    per_vertex: Option<DVec3>,
}

/// Renders a scene file on the CPU.
///
/// # Errors
/// An object uses an effect or a mesh the reference does not model, or a texture cannot be
/// made.
pub fn render(file: &SceneFile, path: &Path, options: &Options) -> Result<Frame> {
    render_within(file, path, options, MAX_VIEW_NESTING)
}

/// Views inside views the reference follows (a monitor showing a monitor): past it, refused.
const MAX_VIEW_NESTING: u32 = 4;

/// [`render`], with `views_left` levels of views (`Rendered(View)`) still to render.
fn render_within(
    file: &SceneFile,
    path: &Path,
    options: &Options,
    views_left: u32,
) -> Result<Frame> {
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
        let image = match source {
            TextureSource::Rendered(Rendered::View { camera, size }) => {
                view_image(file, path, options, source, *camera, *size, views_left)?
            }
            _ => Image::new(&source.load(dir)?),
        };
        images.push(image);
        image_index.insert(key, images.len() - 1);
        Ok(images.len() - 1)
    };

    let mut sky = None;
    if let Some(s) = &file.skybox {
        sky = Some(image_for(&s.texture)?);
    }
    let lights: Vec<(DVec3, DVec3)> = file
        .lights
        .iter()
        .map(|l| (dvec3(l.position), dvec3(l.color)))
        .collect();
    let eye = dvec3(file.camera.position);
    let mut objects = Vec::new();
    for o in &file.objects {
        objects.push(
            prepare(o, dir, eye, options.ideal_shapes, &access, &mut image_for)
                .and_then(|p| {
                    if p.switches_srgb(file.output.srgb) {
                        return Err(Error::Invalid {
                            message: "its effect switches GL_FRAMEBUFFER_SRGB for its draws \
                                      (`render: (framebuffer_srgb: …)`); the reference encodes \
                                      the whole frame one way, as the scene's output says"
                                .into(),
                        });
                    }
                    Ok(p)
                })
                .map_err(|e| e.in_object(&o.name))?,
        );
    }

    let cam = &file.camera;
    let aspect = f64::from(width) / f64::from(height);
    let view = cam.world_to_view_f64();
    let view_inv = view.inverse();
    let tan_half = (f64::from(cam.fov_y).to_radians() * 0.5).tan();
    let clear = DVec4::new(
        f64::from(file.clear.0),
        f64::from(file.clear.1),
        f64::from(file.clear.2),
        f64::from(file.clear.3),
    );

    let sky = sky.or_else(|| {
        objects
            .iter()
            .find(|o| matches!(o.shading, Shading::Skybox))
            .and_then(|o| o.image)
    });
    let world = World {
        objects: &objects,
        images: &images,
        sky,
        clear,
        view,
        lights,
    };
    // Mirror hits a primary ray may make: the most bounces of any dynamic map.
    let bounces = objects
        .iter()
        .filter_map(|o| match o.shading {
            Shading::Mirror { bounces, .. } => Some(bounces),
            _ => None,
        })
        .max()
        .unwrap_or(0);
    let rows: Vec<Vec<f32>> = (0..height)
        .into_par_iter()
        .map(|y| {
            let mut row = Vec::with_capacity(width as usize * 4);
            for x in 0..width {
                let mut acc = DVec4::ZERO;
                for sy in 0..n {
                    for sx in 0..n {
                        let (jx, jy) = jitter(x, y, sx + sy * n);
                        let px = f64::from(x) + (f64::from(sx) + jx) / f64::from(n);
                        let py = f64::from(y) + (f64::from(sy) + jy) / f64::from(n);
                        let ndc = DVec2::new(
                            2.0 * px / f64::from(width) - 1.0,
                            1.0 - 2.0 * py / f64::from(height),
                        );
                        let dir_view =
                            DVec3::new(ndc.x * tan_half * aspect, ndc.y * tan_half, -1.0);
                        let d = view_inv.transform_vector3(dir_view).normalize();
                        acc += shade(&world, eye, d, bounces, None);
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
        srgb: file.output.srgb,
        gpu_ms: None,
    })
}

/// A view's texture, rendered by the reference itself: the scene as `camera` sees it, `size`
/// texels, without the objects that sample it; its rows bottom first, as the GPU draws a view
/// (upside down, so it maps like a 2D image).
fn view_image(
    file: &SceneFile,
    path: &Path,
    options: &Options,
    source: &TextureSource,
    camera: crate::scene::Camera,
    size: (u32, u32),
    views_left: u32,
) -> Result<Image> {
    if views_left == 0 {
        return Err(Error::Invalid {
            message: format!(
                "views inside views nest deeper than {MAX_VIEW_NESTING}; the reference stops there"
            ),
        });
    }
    let mut seen = file.clone();
    seen.camera = camera;
    seen.objects
        .retain(|o| !o.textures.values().any(|t| t == source));
    let sub = Options {
        width: Some(size.0),
        height: Some(size.1),
        ..*options
    };
    let frame = render_within(&seen, path, &sub, views_left - 1)?;
    let Pixels::Rgba32F(values) = &frame.pixels else {
        return Err(Error::Invalid {
            message: "the reference renders linear float frames".into(),
        });
    };
    let (w, h) = (frame.width as usize, frame.height as usize);
    let texels: Vec<Vec4> = (0..h)
        .rev()
        .flat_map(|row| values[row * w * 4..(row + 1) * w * 4].chunks_exact(4))
        .map(|p| Vec4::new(p[0], p[1], p[2], p[3]))
        .collect();
    Ok(Image {
        size: (w, h),
        layers: vec![texels],
    })
}

/// Where in its stratum sample `k` of pixel (x, y) falls, each coordinate in [0, 1): a hash of
/// the three, so frames are the same bytes on every run, and a regular texture pattern meets no
/// regular sample grid to alias with (jittered stratified sampling; Cook 1986).
fn jitter(x: u32, y: u32, k: u32) -> (f64, f64) {
    // SplitMix64's finalizer over the packed indices; the two halves of the result.
    let mut z = (u64::from(x) << 42 ^ u64::from(y) << 21 ^ u64::from(k))
        .wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    let unit = |bits: u64| (bits & 0xFFFF_FFFF) as f64 / 4_294_967_296.0;
    (unit(z), unit(z >> 32))
}

fn dvec3(v: (f32, f32, f32)) -> DVec3 {
    DVec3::new(f64::from(v.0), f64::from(v.1), f64::from(v.2))
}

fn prepare(
    o: &Object,
    dir: &Path,
    eye: DVec3,
    ideal_shapes: bool,
    access: &Access,
    image_for: &mut dyn FnMut(&TextureSource) -> Result<usize>,
) -> Result<Prepared> {
    let effect_path = dir.join(&o.effect);
    // The variant the loader draws: the object's features and those its bound units imply.
    let features = o.variant_features(dir);
    let effect = crate::Effect::open_with(&effect_path, &features, access)?;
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
    // The texture on unit 1, with its sampler's wrap modes.
    let second = |image_for: &mut dyn FnMut(&TextureSource) -> Result<usize>| -> Result<Second> {
        let binding = effect.bundle.textures.iter().find(|b| b.unit == 1);
        let (Some(b), Some(source)) = (binding, o.textures.get(&1)) else {
            return Err(Error::Invalid {
                message: "nothing is bound to unit 1".into(),
            });
        };
        Ok(Second {
            image: image_for(source)?,
            wrap: (b.sampler_state.wrap.s, b.sampler_state.wrap.t),
        })
    };
    let float = |v: &Option<Value>, d: f64| match v {
        Some(Value::Float(x)) => f64::from(*x),
        _ => d,
    };
    let mut shading = match name.as_str() {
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
        "gloss_map" => {
            let has = |f: &str| features.iter().any(|x| x == f);
            let strength = if has("GLOSS") {
                let Some(source) = o.textures.get(&1) else {
                    return Err(Error::Invalid {
                        message: "GLOSS without a gloss map on unit 1".into(),
                    });
                };
                Strength::Map(image_for(source)?)
            } else {
                Strength::Constant(float(&uniform("specularStrength"), 0.5))
            };
            Shading::BlinnPhong {
                shininess: float(&uniform("shininess"), 32.0),
                strength,
                shadowed: has("SHADOW"),
            }
        }
        "shadowed" => Shading::ShadowedDiffuse,
        "multitexture" => Shading::Blend {
            second: second(image_for)?,
            frequency: float(&uniform("frequency"), 4.0),
            detail_scale: float(&uniform("detailScale"), 4.0),
        },
        "bump_map"
            if ideal_shapes
                && !matches!(
                    o.mesh,
                    MeshSource::Cube { .. } | MeshSource::Plane { .. } | MeshSource::Obj(_)
                ) =>
        {
            return Err(Error::Invalid {
                message: "with ideal shapes the reference models `bump_map` on cubes and planes only (the shapes whose tangents it has exactly); without, it uses the mesh's tangents".into(),
            });
        }
        "bump_map" => Shading::Bump {
            second: second(image_for)?,
            scale: float(&uniform("bumpScale"), 8.0),
        },
        "multitexture_light" => Shading::DayNight {
            second: second(image_for)?,
            width: float(&uniform("transitionWidth"), 0.2),
        },
        "light_map" => match o.textures.get(&1) {
            Some(TextureSource::Rendered(Rendered::LightMap { ambient, .. })) => {
                Shading::LightMapped {
                    ambient: dvec3(*ambient),
                }
            }
            _ => {
                return Err(Error::Invalid {
                    message: "the reference models light_map with a baked light map (Rendered(LightMap)) on unit 1".into(),
                });
            }
        },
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
        Some(TextureSource::Rendered(Rendered::CubeFrom {
            depth,
            exclude_self,
            ..
        })) if matches!(shading, Shading::CubeReflection) => {
            shading = Shading::Mirror {
                bounces: depth + 1,
                exclude_self: *exclude_self,
            };
            None
        }
        Some(source @ TextureSource::Rendered(Rendered::View { .. })) => Some(image_for(source)?),
        Some(TextureSource::Rendered(_)) => {
            return Err(Error::Invalid {
                message: format!(
                    "the reference renderer does not model this rendered texture on unit {unit}"
                ),
            });
        }
        Some(source) => Some(image_for(source)?),
        None => {
            return Err(Error::Invalid {
                message: format!("nothing is bound to unit {unit}"),
            });
        }
    };
    let model = o.transform.matrix().as_dmat4();
    let normal = DMat3::from_mat4(model).inverse().transpose();
    // Rays meet the mesh's triangles, and what the scene gives or evaluates at vertices is
    // interpolated over them as the GPU does: normals, coordinates, tangents, GL's texgen (the
    // object's `texgen`, per vertex, with or without the seam fix), and `cube_envmap`'s
    // reflection vector, computed per vertex from the eye.
    let traced = !ideal_shapes || matches!(o.mesh, MeshSource::Obj(_));
    let per_vertex_reflection =
        traced && name == "cube_envmap" && matches!(shading, Shading::CubeReflection);
    let triangles = if traced {
        let mesh = o.build_mesh(dir)?;
        let reflection = |p: DVec3, n: DVec3| {
            let world_p = model.transform_point3(p);
            let world_n = (normal * n).normalize_or_zero();
            reflect((world_p - eye).normalize_or_zero(), world_n)
        };
        Some(triangles::Triangles::new(
            &mesh,
            per_vertex_reflection.then_some(&reflection as &dyn Fn(DVec3, DVec3) -> DVec3),
        ))
    } else {
        None
    };
    Ok(Prepared {
        shape: o.mesh.clone(),
        model,
        model_inv: model.inverse(),
        normal,
        shading,
        texgen: o.texgen,
        image,
        wrap: (sampler.wrap.s, sampler.wrap.t),
        triangles,
        framebuffer_srgb: effect.bundle.render.framebuffer_srgb,
    })
}

impl Prepared {
    /// Whether its effect encodes otherwise than the frame, where the frame encodes when
    /// `frame`.
    fn switches_srgb(&self, frame: bool) -> bool {
        self.framebuffer_srgb.encodes(frame) != frame
    }
}

/// The nearest object a ray from `origin` along `d` hits, leaving out the sky box and `skip`.
fn nearest<'w>(
    world: &World<'w>,
    origin: DVec3,
    d: DVec3,
    skip: Option<usize>,
) -> Option<(Hit, usize, &'w Prepared)> {
    let mut best: Option<(Hit, usize, &Prepared)> = None;
    for (i, o) in world.objects.iter().enumerate() {
        if matches!(o.shading, Shading::Skybox) || skip == Some(i) {
            continue;
        }
        let from = o.model_inv.transform_point3(origin);
        let dir = o.model_inv.transform_vector3(d);
        if let Some(hit) = o.intersect(from, dir)
            && best.as_ref().is_none_or(|(b, _, _)| hit.t < b.t)
        {
            best = Some((hit, i, o));
        }
    }
    best
}

/// Whether light at `light` reaches world point `p` (surface normal `n`): a shadow ray, cast
/// from just off the surface, that no object but the sky box stops before the light. Shadow
/// maps are drawn with both faces of every caster, so every shape stops it from either side.
fn reaches(world: &World, p: DVec3, n: DVec3, light: DVec3) -> bool {
    let scale = p.abs().max_element().max(1.0);
    let from = p + n * (1e-7 * scale);
    let to_light = light - from;
    !world.objects.iter().any(|o| {
        if matches!(o.shading, Shading::Skybox) {
            return false;
        }
        let origin = o.model_inv.transform_point3(from);
        let dir = o.model_inv.transform_vector3(to_light);
        // `t` is in units of the whole segment: a hit before 1 is before the light.
        let hit = |origin: DVec3, dir: DVec3| o.intersect(origin, dir).is_some_and(|h| h.t < 1.0);
        // One-sided shapes (the plane) stop light from their back too.
        hit(origin, dir)
            || (matches!(o.shape, MeshSource::Plane { .. }) && {
                let mirror = DVec3::new(1.0, 1.0, -1.0);
                hit(origin * mirror, dir * mirror)
            })
    })
}

/// The colour a ray from `origin` along `d` (unit) brings back; `bounces` mirror hits left, the
/// object `skip` (a mirror's own, when its map leaves it out) not hit.
fn shade(world: &World, origin: DVec3, d: DVec3, bounces: u32, skip: Option<usize>) -> DVec4 {
    let Some((hit, index, o)) = nearest(world, origin, d, skip) else {
        return match world.sky.and_then(|i| world.images.get(i)) {
            Some(img) => with_alpha(img.cube(d)),
            None => world.clear,
        };
    };
    let world_p = o.model.transform_point3(hit.p);
    let world_n = (o.normal * hit.n).normalize();
    let image = o.image.and_then(|i| world.images.get(i));
    let texel = |uv: DVec2| image.map_or(DVec4::ZERO, |img| img.bilinear(0, uv, o.wrap));
    // Traced triangles carry the mesh's coordinates, the CPU texgen's included.
    let uv = match o.texgen {
        Some(g) if o.triangles.is_none() => texgen_uv(g, hit.p),
        _ => hit.uv,
    };
    let light0 = world.lights.first().copied();
    let c = match o.shading {
        Shading::Skybox => image.map_or(DVec4::ZERO, |img| img.cube(d)),
        Shading::Texture => texel(uv),
        Shading::Planar { s, t } => {
            let p4 = hit.p.extend(1.0);
            texel(DVec2::new(p4.dot(s), p4.dot(t)))
        }
        Shading::Cylindrical { height } => texel(texgen_uv(
            TexGen::Cylindrical {
                height: height as f32,
            },
            hit.p,
        )),
        Shading::Spherical => texel(texgen_uv(TexGen::Spherical, hit.p)),
        Shading::CubeReflection => {
            let r = hit.per_vertex.unwrap_or_else(|| reflect(d, world_n));
            image.map_or(DVec4::ZERO, |img| img.cube(r))
        }
        Shading::Mirror { exclude_self, .. } => {
            if bounces == 0 {
                return world.clear;
            }
            let r = reflect(d, world_n).normalize();
            let scale = world_p.abs().max_element().max(1.0);
            let from = world_p + world_n * (1e-7 * scale);
            shade(world, from, r, bounces - 1, exclude_self.then_some(index))
        }
        Shading::SphereMapReflection => {
            let r = view_reflection(&world.view, world_p, world_n);
            image.map_or(DVec4::ZERO, |img| {
                img.bilinear(
                    0,
                    sphere_map_uv(r),
                    (WrapMode::ClampToEdge, WrapMode::ClampToEdge),
                )
            })
        }
        Shading::BlinnPhong {
            shininess,
            strength,
            shadowed,
        } => {
            let albedo = texel(uv).truncate();
            let Some((lp, lc)) = light0 else {
                return with_alpha((albedo * 0.05).extend(1.0));
            };
            let l = (lp - world_p).normalize();
            let v = -d;
            // L + V = 0 (the light straight behind the point): no half vector, no highlight.
            let h = (l + v).normalize_or_zero();
            let k = match strength {
                Strength::Constant(k) => k,
                Strength::Map(i) => world
                    .images
                    .get(i)
                    .map_or(0.0, |img| img.bilinear(0, uv, o.wrap).x),
            };
            let n_dot_l = world_n.dot(l).max(0.0);
            let spec = if n_dot_l > 0.0 {
                world_n.dot(h).max(0.0).powf(shininess)
            } else {
                0.0
            };
            let lit = if shadowed && !reaches(world, world_p, world_n, lp) {
                0.0
            } else {
                1.0
            };
            (albedo * 0.05 + (albedo * lc * n_dot_l + k * lc * spec) * lit).extend(1.0)
        }
        Shading::ShadowedDiffuse => {
            let base = texel(uv).truncate();
            let Some((lp, _)) = light0 else {
                return with_alpha((base * 0.25).extend(1.0));
            };
            let diffuse = world_n.dot((lp - world_p).normalize()).max(0.0);
            let lit = if reaches(world, world_p, world_n, lp) {
                1.0
            } else {
                0.0
            };
            (base * (0.25 + 0.75 * diffuse * lit)).extend(1.0)
        }
        Shading::Blend {
            second,
            frequency,
            detail_scale,
        } => {
            let a = texel(uv);
            let b = world.images.get(second.image).map_or(DVec4::ZERO, |img| {
                img.bilinear(0, uv * detail_scale, second.wrap)
            });
            let w = 0.5 + 0.5 * (hit.p.z * frequency).sin();
            a.lerp(b, w)
        }
        Shading::Bump { second, scale } => {
            let (Some(height), Some(t)) = (world.images.get(second.image), hit.tangent) else {
                return world.clear;
            };
            let h = |d: DVec2| height.bilinear(0, uv + d, second.wrap).x;
            let step = DVec2::new(1.0 / height.size.0 as f64, 1.0 / height.size.1 as f64);
            let dhdu = 0.5 * (h(DVec2::new(step.x, 0.0)) - h(DVec2::new(-step.x, 0.0)));
            let dhdv = 0.5 * (h(DVec2::new(0.0, step.y)) - h(DVec2::new(0.0, -step.y)));
            let n_tangent = DVec3::new(-scale * dhdu, -scale * dhdv, 1.0).normalize();
            let t_world = o.model.transform_vector3(t);
            let n = world_n;
            let t_ortho = (t_world - n * n.dot(t_world)).normalize();
            let b = n.cross(t_ortho);
            let bumped = (t_ortho * n_tangent.x + b * n_tangent.y + n * n_tangent.z).normalize();
            let albedo = texel(uv).truncate();
            let Some((lp, lc)) = light0 else {
                return with_alpha((albedo * 0.05).extend(1.0));
            };
            let l = (lp - world_p).normalize();
            (albedo * 0.05 + albedo * lc * bumped.dot(l).max(0.0)).extend(1.0)
        }
        Shading::DayNight { second, width } => {
            let mut e = DVec3::ZERO;
            for (lp, lc) in world.lights.iter().take(2) {
                e += world_n.dot((*lp - world_p).normalize()).max(0.0) * *lc;
            }
            let lit = e.dot(DVec3::new(0.2126, 0.7152, 0.0722));
            let edge = width.max(1e-4);
            let t = (lit / edge).clamp(0.0, 1.0);
            let w = t * t * (3.0 - 2.0 * t);
            let day = texel(uv).truncate() * e;
            let night = world.images.get(second.image).map_or(DVec3::ZERO, |img| {
                img.bilinear(0, uv, second.wrap).truncate()
            });
            night.lerp(day, w).extend(1.0)
        }
        Shading::LightMapped { ambient } => {
            let base = texel(uv);
            let mut e = ambient;
            for (lp, lc) in &world.lights {
                e += world_n.dot((*lp - world_p).normalize()).max(0.0) * *lc;
            }
            let e = e.clamp(DVec3::ZERO, DVec3::ONE);
            (base.truncate() * e).extend(base.w)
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
