//! The accuracy ladder: one scene rendered under each quality setting, each frame measured
//! against the CPU reference (FLIP mean, PSNR, largest error) and timed, so that what a setting
//! costs and what it buys are read off one table.
//!
//! Consumes a scene file; produces [`Row`]s, written as `accuracy.csv` and plotted (error
//! against relative time, the Pareto frontier marked) as `accuracy.svg`.

use std::path::Path;
use std::time::Instant;

use effectc_compiler::effect::{MagFilter, MinFilter};

use crate::error::{Error, Result};
use crate::frame::Frame;
use crate::scene::{self, Rendered, SceneFile, TextureSource};
use crate::texture::Procedural;
use crate::{Gpu, Scene, reference};

/// One quality setting: a name and how it changes the scene and its options.
#[derive(Clone, Debug)]
pub struct Setting {
    pub name: String,
    pub file: SceneFile,
    pub options: scene::Options,
    /// What its frame is measured against.
    pub against: Against,
}

/// The reference a setting's frame is compared with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Against {
    /// The scene as written.
    Scene,
    /// The pattern itself (the procedural textures at the largest size), not the scene as
    /// written, with the camera `distance` times as far from its target: what a texture size
    /// buys, near and far.
    Pattern { distance: u32 },
    /// Reflections traced to [`DEEP_BOUNCES`] mirror hits, as near the ideal of endless
    /// bounces as the frame shows: what a dynamic map's recursion depth buys.
    DeepReflections,
}

/// Mirror hits of the [`Against::DeepReflections`] reference: depth 7, past which two facing
/// mirrors' images are smaller than a pixel in the demo scenes.
pub const DEEP_BOUNCES: u32 = 8;

/// The largest texture size of the ladder; the pattern's reference uses it.
const PATTERN_SIZE: u32 = 1024;

/// The scene with its camera `k` times as far from its target (near and far planes too).
fn at_distance(file: &SceneFile, k: u32) -> SceneFile {
    let mut f = file.clone();
    let c = &mut f.camera;
    let (p, t) = (glam::Vec3::from(c.position), glam::Vec3::from(c.target));
    c.position = (t + (p - t) * k as f32).into();
    c.near *= k as f32;
    c.far *= k as f32;
    f
}

fn with_texture_size(file: &SceneFile, size: u32) -> SceneFile {
    let mut f = file.clone();
    for o in &mut f.objects {
        for t in o.textures.values_mut() {
            if let TextureSource::Procedural(p) = t
                && p.kind() == effectc_compiler::effect::TextureKind::Tex2D
            {
                p.set_size(size);
            }
        }
    }
    f
}

/// One line of the ladder.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    pub setting: String,
    pub flip_mean: f64,
    pub psnr_db: f64,
    /// Largest absolute difference of any channel, 0..1.
    pub max_error: f64,
    pub frame_ms: f64,
    /// `frame_ms` over the cheapest setting's.
    pub relative_time: f64,
    /// An earlier setting whose frame is byte for byte this one's: on this adapter the two do
    /// not differ (lavapipe draws every anisotropy level alike).
    pub same_as: Option<String>,
}

/// How the ladder is measured.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    /// Frames timed per setting (the median is reported).
    pub frames: u32,
    /// The reference's N (N × N samples per pixel).
    pub samples: u32,
    /// As [`scene::Options::allow_outside`].
    pub allow_outside: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            frames: 31,
            samples: 8,
            allow_outside: false,
        }
    }
}

/// Every setting that applies to the scene: the ten filtering settings always; per-vertex
/// against per-fragment reflection, cube against sphere map, perspective against affine
/// interpolation, MSAA, texture sizes and the texgen seam fix on and off where the scene's
/// effects, textures and meshes allow.
pub fn settings(file: &SceneFile) -> Vec<Setting> {
    let base = scene::Options::default();
    let mut out = Vec::new();
    let with = |name: &str, file: SceneFile, options: scene::Options| Setting {
        name: name.into(),
        file,
        options,
        against: Against::Scene,
    };
    use MagFilter as Mag;
    use MinFilter as Min;
    for (name, min, mag, aniso) in [
        ("nearest", Min::Nearest, Mag::Nearest, 1),
        ("linear", Min::Linear, Mag::Linear, 1),
        (
            "nearest_mipmap_nearest",
            Min::NearestMipmapNearest,
            Mag::Nearest,
            1,
        ),
        (
            "linear_mipmap_nearest",
            Min::LinearMipmapNearest,
            Mag::Linear,
            1,
        ),
        (
            "nearest_mipmap_linear",
            Min::NearestMipmapLinear,
            Mag::Nearest,
            1,
        ),
        (
            "linear_mipmap_linear",
            Min::LinearMipmapLinear,
            Mag::Linear,
            1,
        ),
        ("aniso2", Min::LinearMipmapLinear, Mag::Linear, 2),
        ("aniso4", Min::LinearMipmapLinear, Mag::Linear, 4),
        ("aniso8", Min::LinearMipmapLinear, Mag::Linear, 8),
        ("aniso16", Min::LinearMipmapLinear, Mag::Linear, 16),
        // Elliptical weighted average in the shader, above what the hardware filters.
        ("ewa4", Min::Ewa { samples: 4 }, Mag::Linear, 1),
        ("ewa8", Min::Ewa { samples: 8 }, Mag::Linear, 1),
        ("ewa16", Min::Ewa { samples: 16 }, Mag::Linear, 1),
    ] {
        out.push(with(
            name,
            file.clone(),
            scene::Options {
                filter: Some((min, mag, aniso)),
                ..base
            },
        ));
    }
    let effects: Vec<String> = file
        .objects
        .iter()
        .map(|o| effect_stem(&o.effect))
        .collect();
    let swap = |from: &str, to: &str, texture: Option<&dyn Fn(&TextureSource) -> TextureSource>| {
        let mut f = file.clone();
        for o in &mut f.objects {
            if effect_stem(&o.effect) == from {
                o.effect = o
                    .effect
                    .replace(&format!("{from}.ron"), &format!("{to}.ron"));
                if let Some(t) = texture {
                    for source in o.textures.values_mut() {
                        *source = t(source);
                    }
                }
            }
        }
        f
    };
    if effects
        .iter()
        .any(|e| e == "cube_envmap" || e == "cube_envmap_perpixel")
    {
        out.push(with(
            "per_vertex",
            swap("cube_envmap_perpixel", "cube_envmap", None),
            base,
        ));
        out.push(with(
            "per_fragment",
            swap("cube_envmap", "cube_envmap_perpixel", None),
            base,
        ));
    }
    // Texgen per vertex (the effects' own: the mapping at the vertices, interpolated) against
    // per fragment (their PER_FRAGMENT feature: the mapping from the interpolated position),
    // where the mapping is not linear: cylindrical and spherical.
    let curved_texgen = |e: &str| e == "texgen_cylindrical" || e == "texgen_spherical";
    if effects.iter().any(|e| curved_texgen(e)) {
        out.push(with("texgen_per_vertex", file.clone(), base));
        let mut f = file.clone();
        for o in &mut f.objects {
            if curved_texgen(&effect_stem(&o.effect))
                && !o.features.iter().any(|x| x == "PER_FRAGMENT")
            {
                o.features.push("PER_FRAGMENT".into());
            }
        }
        out.push(with("texgen_per_fragment", f, base));
    }
    let to_sphere = |s: &TextureSource| match s {
        TextureSource::Procedural(Procedural::Sky { size }) => {
            TextureSource::Procedural(Procedural::SkySphereMap { size: *size })
        }
        other => other.clone(),
    };
    let to_cube = |s: &TextureSource| match s {
        TextureSource::Procedural(Procedural::SkySphereMap { size }) => {
            TextureSource::Procedural(Procedural::Sky { size: *size })
        }
        other => other.clone(),
    };
    if effects
        .iter()
        .any(|e| e == "cube_envmap_perpixel" || e == "sphere_envmap")
    {
        out.push(with(
            "cube",
            swap("sphere_envmap", "cube_envmap_perpixel", Some(&to_cube)),
            base,
        ));
        // A dynamic cube map has no sphere-map form: objects that sample one keep their effect.
        let mut sphere = swap("cube_envmap_perpixel", "sphere_envmap", Some(&to_sphere));
        for (o, was) in sphere.objects.iter_mut().zip(&file.objects) {
            if was
                .textures
                .values()
                .any(|t| matches!(t, TextureSource::Rendered(_)))
            {
                *o = was.clone();
            }
        }
        if sphere != *file || effects.iter().any(|e| e == "sphere_envmap") {
            out.push(with("sphere", sphere, base));
        }
    }
    out.push(with("perspective", file.clone(), base));
    out.push(with(
        "affine",
        file.clone(),
        scene::Options {
            affine: true,
            ..base
        },
    ));
    out.push(with(
        "msaa1",
        file.clone(),
        scene::Options {
            msaa: Some(1),
            ..base
        },
    ));
    out.push(with(
        "msaa4",
        file.clone(),
        scene::Options {
            msaa: Some(4),
            ..base
        },
    ));
    let has_procedural_2d = file.objects.iter().any(|o| {
        o.textures
            .values()
            .any(|t| matches!(t, TextureSource::Procedural(p) if p.kind() == effectc_compiler::effect::TextureKind::Tex2D))
    });
    // Texture size against distance: each size near (as written) and with the camera 2 and 4
    // times as far, each against the pattern seen from there. Far enough, a smaller texture
    // loses nothing: the screen no longer resolves what the larger one adds.
    if has_procedural_2d {
        // A camera given by a direction has no target to move away from.
        let distances: &[u32] = if file.camera.direction.is_some() {
            &[1]
        } else {
            &[1, 2, 4]
        };
        for &distance in distances {
            for size in [64, 256, PATTERN_SIZE] {
                let name = match distance {
                    1 => format!("texture{size}"),
                    d => format!("texture{size}_far{d}"),
                };
                out.push(Setting {
                    against: Against::Pattern { distance },
                    ..with(
                        &name,
                        with_texture_size(&at_distance(file, distance), size),
                        base,
                    )
                });
            }
        }
    }
    // The level-of-detail clamp on trilinear filtering: the base level only (what a texture
    // without mipmaps looks like, aliasing), the finest level skipped (blurrier, cheaper to
    // fetch), and no level past the third (the far field keeps more detail than it should).
    for (name, min, max) in [
        ("lod_max0", 0.0, 0.0),
        ("lod_min1", 1.0, 32.0),
        ("lod_max2", 0.0, 2.0),
    ] {
        out.push(with(
            name,
            file.clone(),
            scene::Options {
                filter: Some((MinFilter::LinearMipmapLinear, MagFilter::Linear, 1)),
                lod: Some(effectc_compiler::effect::LodClamp { min, max }),
                ..base
            },
        ));
    }
    // The texgen seam fix (the lecture's: a triangle whose texture coordinates wrap round the
    // seam gets its own vertices, so it does not interpolate across the whole texture), on
    // against off, where an object generates its coordinates.
    if file.objects.iter().any(|o| o.texgen.is_some()) {
        for (name, fix) in [("seam_fix", true), ("no_seam_fix", false)] {
            let mut f = file.clone();
            for o in f.objects.iter_mut().filter(|o| o.texgen.is_some()) {
                o.seam_fix = fix;
            }
            out.push(with(name, f, base));
        }
    }
    out.extend(rendered_settings(file));
    out
}

/// Every `Rendered` source of the scene's objects, changed by `edit`.
fn edit_rendered(file: &SceneFile, edit: impl Fn(&mut Rendered)) -> SceneFile {
    let mut f = file.clone();
    for o in &mut f.objects {
        for t in o.textures.values_mut() {
            if let TextureSource::Rendered(r) = t {
                edit(r);
            }
        }
    }
    f
}

/// The settings of rendered textures, where the scene has them: a dynamic environment map
/// against a static one, its face size and its recursion depth; a shadow map's size and depth
/// bias; a light map's size.
fn rendered_settings(file: &SceneFile) -> Vec<Setting> {
    let base = scene::Options::default();
    let setting = |name: String, file: SceneFile, against: Against| Setting {
        name,
        file,
        options: base,
        against,
    };
    let sources: Vec<&Rendered> = file
        .objects
        .iter()
        .flat_map(|o| o.textures.values())
        .filter_map(|t| match t {
            TextureSource::Rendered(r) => Some(r),
            _ => None,
        })
        .collect();
    let mut out = Vec::new();
    if sources
        .iter()
        .any(|r| matches!(r, Rendered::CubeFrom { .. }))
    {
        // Static: the sky box's own cube map (a sky when there is none) where the maps were.
        let sky = file
            .skybox
            .as_ref()
            .map(|s| s.texture.clone())
            .unwrap_or(TextureSource::Procedural(Procedural::Sky { size: 256 }));
        let mut still = file.clone();
        for o in &mut still.objects {
            for t in o.textures.values_mut() {
                if matches!(t, TextureSource::Rendered(Rendered::CubeFrom { .. })) {
                    *t = sky.clone();
                }
            }
        }
        out.push(setting("static".into(), still, Against::Scene));
        out.push(setting("dynamic".into(), file.clone(), Against::Scene));
        for size in [64, 128, 256, 512, 1024] {
            let f = edit_rendered(file, |r| {
                if let Rendered::CubeFrom { size: s, .. } = r {
                    *s = size;
                }
            });
            out.push(setting(format!("cube{size}"), f, Against::Scene));
        }
        for depth in 0..=3 {
            let f = edit_rendered(file, |r| {
                if let Rendered::CubeFrom { depth: d, .. } = r {
                    *d = depth;
                }
            });
            out.push(setting(
                format!("depth{depth}"),
                f,
                Against::DeepReflections,
            ));
        }
    }
    if sources
        .iter()
        .any(|r| matches!(r, Rendered::DepthFrom { .. }))
    {
        for size in [256, 512, 1024, 2048] {
            let f = edit_rendered(file, |r| {
                if let Rendered::DepthFrom { size: s, .. } = r {
                    *s = size;
                }
            });
            out.push(setting(format!("shadow{size}"), f, Against::Scene));
        }
        // Acne at no bias, the shadow leaving its caster (peter-panning) at a large one.
        for bias in [0.0f32, 0.0005, 0.0015, 0.005, 0.02] {
            let mut f = file.clone();
            for o in &mut f.objects {
                let shadowed = o
                    .textures
                    .values()
                    .any(|t| matches!(t, TextureSource::Rendered(Rendered::DepthFrom { .. })));
                if shadowed {
                    o.uniforms.insert(
                        "shadowBias".into(),
                        effectc_compiler::effect::Value::Float(bias),
                    );
                }
            }
            out.push(setting(format!("bias{bias}"), f, Against::Scene));
        }
    }
    if sources
        .iter()
        .any(|r| matches!(r, Rendered::LightMap { .. }))
    {
        for size in [16, 32, 64, 128, 256] {
            let f = edit_rendered(file, |r| {
                if let Rendered::LightMap { size: s, .. } = r {
                    *s = size;
                }
            });
            out.push(setting(format!("lightmap{size}"), f, Against::Scene));
        }
    }
    out
}

/// Whether the ladder times the scene by the wall clock around whole frames, its passes drawn
/// again each frame: a scene with rendered textures (GPU timestamps cover the frame's own pass,
/// not the passes before it).
pub fn timed_by_wall_clock(file: &SceneFile) -> bool {
    file.has_rendered_textures()
}

fn effect_stem(effect: &str) -> String {
    Path::new(effect)
        .file_name()
        .map(|n| n.to_string_lossy().trim_end_matches(".ron").to_string())
        .unwrap_or_default()
}

/// Renders every setting, measures it against the reference and times it.
///
/// # Errors
/// The scene or a setting's variant cannot be loaded or rendered, or the reference does not
/// model the scene.
pub fn run(gpu: &Gpu, path: &Path, options: &Options) -> Result<(Vec<Row>, Frame)> {
    run_with_progress(gpu, path, options, &mut |_| {})
}

/// How far the ladder is: settings measured of all, and the one measured next.
#[derive(Clone, Debug)]
pub struct Progress<'a> {
    pub done: usize,
    pub total: usize,
    /// The setting about to be measured (`"reference"` while the reference renders).
    pub next: &'a str,
}

/// As [`run`], telling `progress` before the reference and before each setting.
///
/// # Errors
/// As [`run`].
pub fn run_with_progress(
    gpu: &Gpu,
    path: &Path,
    options: &Options,
    progress: &mut dyn FnMut(Progress),
) -> Result<(Vec<Row>, Frame)> {
    let file = SceneFile::read(path)?;
    let settings = settings(&file);
    let total = settings.len();
    progress(Progress {
        done: 0,
        total,
        next: "reference",
    });
    // Against the ideal, so that tessellation, per-vertex evaluation and the seam have a cost.
    let reference_options = reference::Options {
        samples: options.samples,
        allow_outside: options.allow_outside,
        ideal_shapes: true,
        ..Default::default()
    };
    let truth = reference::render(&file, path, &reference_options)?;
    let mut pattern_truth: Vec<(u32, Frame)> = Vec::new();
    let mut deep_truth = None;
    let mut rows = Vec::new();
    let has_passes = timed_by_wall_clock(&file);
    // Each frame's size and hash, with its setting, to tell which settings draw the same frame.
    let mut seen: Vec<((u32, u32, u64), String)> = Vec::new();
    for (done, s) in settings.into_iter().enumerate() {
        progress(Progress {
            done,
            total,
            next: &s.name,
        });
        let truth = match s.against {
            Against::Scene => &truth,
            Against::Pattern { distance } => {
                if !pattern_truth.iter().any(|(d, _)| *d == distance) {
                    let pattern = with_texture_size(&at_distance(&file, distance), PATTERN_SIZE);
                    let frame = reference::render(&pattern, path, &reference_options)?;
                    pattern_truth.push((distance, frame));
                }
                pattern_truth
                    .iter()
                    .find(|(d, _)| *d == distance)
                    .map_or(&truth, |(_, f)| f)
            }
            Against::DeepReflections => {
                if deep_truth.is_none() {
                    let deep = edit_rendered(&file, |r| {
                        if let Rendered::CubeFrom { depth, .. } = r {
                            *depth = DEEP_BOUNCES - 1;
                        }
                    });
                    deep_truth = Some(reference::render(&deep, path, &reference_options)?);
                }
                deep_truth.as_ref().unwrap_or(&truth)
            }
        };
        let setting_options = scene::Options {
            allow_outside: options.allow_outside,
            ..s.options
        };
        let mut scene = Scene::from_file(gpu, s.file.clone(), path, &setting_options)
            .map_err(|e| setting_error(&s.name, e))?;
        if !has_passes {
            scene.time_gpu(gpu);
        }
        // The first frame compiles the driver's shaders; it is not timed.
        let frame = scene.render(gpu).map_err(|e| setting_error(&s.name, e))?;
        let mut times = Vec::new();
        for _ in 0..options.frames.max(1) {
            if has_passes {
                scene.forget_passes();
            }
            let t = Instant::now();
            let f = scene.render(gpu).map_err(|e| setting_error(&s.name, e))?;
            let wall = t.elapsed().as_secs_f64() * 1e3;
            times.push(if has_passes {
                wall
            } else {
                f.gpu_ms.unwrap_or(wall)
            });
        }
        times.sort_by(f64::total_cmp);
        let (flip_mean, psnr_db, max_error) = compare(truth, &frame);
        let bytes = frame.to_rgba8();
        let key = (frame.width, frame.height, {
            use std::hash::{Hash, Hasher};
            let mut h = std::collections::hash_map::DefaultHasher::new();
            bytes.hash(&mut h);
            h.finish()
        });
        let same_as = seen
            .iter()
            .find(|(k, _)| *k == key)
            .map(|(_, name): &(_, String)| name.clone());
        seen.push((key, s.name.clone()));
        rows.push(Row {
            setting: s.name,
            flip_mean,
            psnr_db,
            max_error,
            frame_ms: times[times.len() / 2],
            relative_time: 0.0,
            same_as,
        });
    }
    let cheapest = rows
        .iter()
        .map(|r| r.frame_ms)
        .fold(f64::INFINITY, f64::min)
        .max(1e-9);
    for r in &mut rows {
        r.relative_time = r.frame_ms / cheapest;
    }
    Ok((rows, truth))
}

fn setting_error(setting: &str, e: Error) -> Error {
    Error::Invalid {
        message: format!("setting `{setting}`: {e}"),
    }
}

/// (FLIP mean, PSNR in dB, largest channel error) of `test` against `truth`, on the 8-bit sRGB
/// values a viewer sees.
pub fn compare(truth: &Frame, test: &Frame) -> (f64, f64, f64) {
    let (a, b) = (truth.to_rgba8(), test.to_rgba8());
    let rgb =
        |v: &[u8]| -> Vec<u8> { v.chunks_exact(4).flat_map(|p| [p[0], p[1], p[2]]).collect() };
    let (ra, rb) = (rgb(&a), rgb(&b));
    let mut sq = 0f64;
    let mut max = 0u8;
    for (x, y) in ra.iter().zip(&rb) {
        let d = x.abs_diff(*y);
        max = max.max(d);
        sq += f64::from(d) * f64::from(d);
    }
    let mse = sq / ra.len().max(1) as f64;
    let psnr = if mse == 0.0 {
        f64::INFINITY
    } else {
        10.0 * (255.0f64 * 255.0 / mse).log10()
    };
    let flip = if truth.width == test.width && truth.height == test.height {
        let r = nv_flip::FlipImageRgb8::with_data(truth.width, truth.height, &ra);
        let t = nv_flip::FlipImageRgb8::with_data(test.width, test.height, &rb);
        let map = nv_flip::flip(r, t, nv_flip::DEFAULT_PIXELS_PER_DEGREE);
        f64::from(nv_flip::FlipPool::from_image(&map).mean())
    } else {
        f64::NAN
    };
    (flip, psnr, f64::from(max) / 255.0)
}

/// The CSV: `setting,flip_mean,psnr_db,max_error,frame_ms,relative_time`.
pub fn csv(rows: &[Row]) -> String {
    let mut s = String::from("setting,flip_mean,psnr_db,max_error,frame_ms,relative_time\n");
    for r in rows {
        s.push_str(&format!(
            "{},{:.5},{:.2},{:.4},{:.4},{:.3}\n",
            r.setting, r.flip_mean, r.psnr_db, r.max_error, r.frame_ms, r.relative_time
        ));
    }
    s
}

/// The settings no other setting beats in both error (FLIP mean) and time.
pub fn pareto(rows: &[Row]) -> Vec<usize> {
    (0..rows.len())
        .filter(|&i| {
            !rows.iter().enumerate().any(|(j, o)| {
                j != i
                    && o.flip_mean <= rows[i].flip_mean
                    && o.frame_ms <= rows[i].frame_ms
                    && (o.flip_mean < rows[i].flip_mean || o.frame_ms < rows[i].frame_ms)
            })
        })
        .collect()
}

/// The smallest finite FLIP mean of the ladder.
fn best_error(rows: &[Row]) -> f64 {
    rows.iter()
        .map(|r| r.flip_mean)
        .filter(|f| f.is_finite())
        .fold(f64::INFINITY, f64::min)
}

/// The setting to pick: the cheapest of those within 10 % of the best error (FLIP mean).
pub fn recommend(rows: &[Row]) -> Option<usize> {
    let best = best_error(rows);
    (0..rows.len())
        .filter(|&i| rows[i].flip_mean <= best * 1.1)
        .min_by(|&a, &b| rows[a].frame_ms.total_cmp(&rows[b].frame_ms))
}

/// Which settings this adapter draws alike (`(= other)` in the table): one line per group, or
/// one saying every setting's frame is its own. The anisotropy levels are named apart, since an
/// adapter whose levels all look the same says nothing about what more filtering costs.
pub fn same_frames(rows: &[Row]) -> String {
    let mut groups: Vec<(String, Vec<String>)> = Vec::new();
    for r in rows {
        if let Some(first) = &r.same_as {
            match groups.iter_mut().find(|(f, _)| f == first) {
                Some((_, others)) => others.push(r.setting.clone()),
                None => groups.push((first.clone(), vec![r.setting.clone()])),
            }
        }
    }
    let aniso: Vec<&Row> = rows
        .iter()
        .filter(|r| r.setting.starts_with("aniso"))
        .collect();
    let distinct = aniso.iter().filter(|r| r.same_as.is_none()).count();
    let mut s = String::new();
    if !aniso.is_empty() {
        s.push_str(&format!(
            "anisotropy: {} levels, {distinct} distinct frame{} on this adapter\n",
            aniso.len(),
            if distinct == 1 { "" } else { "s" }
        ));
    }
    for (first, others) in groups {
        s.push_str(&format!("same frame as {first}: {}\n", others.join(", ")));
    }
    s
}

/// The one-line recommendation `effectc accuracy` prints.
pub fn recommendation(rows: &[Row]) -> String {
    let best = best_error(rows);
    match recommend(rows) {
        Some(i) => format!(
            "recommended: {} (FLIP {:.5}, within 10 % of the best {best:.5}; {:.2}× the cheapest setting's time)",
            rows[i].setting, rows[i].flip_mean, rows[i].relative_time
        ),
        None => "recommended: nothing (no setting was measured)".into(),
    }
}

/// The CSV's companion summary (`summary.txt`): the Pareto frontier, cheapest first, and the
/// recommendation, with what measured them.
pub fn summary(rows: &[Row], scene: &str, measured_on: &str) -> String {
    let mut front = pareto(rows);
    front.sort_by(|&a, &b| rows[a].frame_ms.total_cmp(&rows[b].frame_ms));
    let mut s = format!(
        "scene: {scene}
measured on: {measured_on}

Pareto frontier (no other setting is both faster and more accurate), cheapest first:
"
    );
    for i in front {
        let r = &rows[i];
        s.push_str(&format!(
            "  {:<24} FLIP {:.5}  {:.4} ms  {:.2}×\n",
            r.setting, r.flip_mean, r.frame_ms, r.relative_time
        ));
    }
    s.push('\n');
    s.push_str(&same_frames(rows));
    s.push_str(&recommendation(rows));
    s.push('\n');
    s
}

/// The table as printed by `effectc accuracy`, Pareto-optimal settings starred.
pub fn table(rows: &[Row]) -> String {
    let front = pareto(rows);
    let mut s = format!(
        "{:<24} {:>9} {:>8} {:>9} {:>9} {:>8}\n",
        "setting", "FLIP", "PSNR dB", "max err", "frame ms", "relative"
    );
    for (i, r) in rows.iter().enumerate() {
        s.push_str(&format!(
            "{:<24} {:>9.5} {:>8.2} {:>9.4} {:>9.4} {:>7.2}×{}{}\n",
            r.setting,
            r.flip_mean,
            r.psnr_db,
            r.max_error,
            r.frame_ms,
            r.relative_time,
            if front.contains(&i) { " *" } else { "" },
            r.same_as
                .as_ref()
                .map(|o| format!("  (= {o})"))
                .unwrap_or_default()
        ));
    }
    s.push_str("* on the Pareto frontier: no other setting is both faster and more accurate\n");
    s.push_str(&same_frames(rows));
    s
}

/// The plot: FLIP mean against relative time, each setting labelled, the frontier joined.
///
/// # Errors
/// The SVG cannot be drawn.
pub fn plot_svg(rows: &[Row], title: &str) -> Result<String> {
    use plotters::prelude::*;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 600)).into_drawing_area();
        let err = |e: &dyn std::fmt::Display| Error::Invalid {
            message: format!("drawing the plot: {e}"),
        };
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let max_t = rows.iter().map(|r| r.relative_time).fold(1.0, f64::max) * 1.1;
        let max_e = rows
            .iter()
            .map(|r| r.flip_mean)
            .filter(|v| v.is_finite())
            .fold(0.0, f64::max)
            * 1.15
            + 1e-6;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
            .margin(20)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(0.9f64..max_t, 0.0f64..max_e)
            .map_err(|e| err(&e))?;
        chart
            .configure_mesh()
            .x_desc("frame time relative to the cheapest setting")
            .y_desc("FLIP mean against the reference")
            .draw()
            .map_err(|e| err(&e))?;
        let mut front: Vec<(f64, f64)> = pareto(rows)
            .into_iter()
            .map(|i| (rows[i].relative_time, rows[i].flip_mean))
            .collect();
        front.sort_by(|a, b| a.0.total_cmp(&b.0));
        chart
            .draw_series(LineSeries::new(front, RED.stroke_width(2)))
            .map_err(|e| err(&e))?
            .label("Pareto frontier")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
        chart
            .draw_series(rows.iter().map(|r| {
                EmptyElement::at((r.relative_time, r.flip_mean))
                    + Circle::new((0, 0), 4, BLUE.filled())
                    + Text::new(r.setting.clone(), (6, -6), ("sans-serif", 12))
            }))
            .map_err(|e| err(&e))?;
        chart
            .configure_series_labels()
            .border_style(BLACK)
            .draw()
            .map_err(|e| err(&e))?;
        root.present().map_err(|e| err(&e))?;
    }
    Ok(svg)
}
