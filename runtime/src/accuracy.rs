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
use crate::scene::{self, SceneFile, TextureSource};
use crate::texture::Procedural;
use crate::{Gpu, Scene, reference};

/// One quality setting: a name and how it changes the scene and its options.
#[derive(Clone, Debug)]
pub struct Setting {
    pub name: String,
    pub file: SceneFile,
    pub options: scene::Options,
    /// Measured against the reference of the pattern itself (the procedural textures at the
    /// largest size), not of the scene as written: what a texture size buys.
    pub against_pattern: bool,
}

/// The largest texture size of the ladder; the pattern's reference uses it.
const PATTERN_SIZE: u32 = 1024;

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
/// interpolation, MSAA and texture sizes where the scene's effects and textures allow.
pub fn settings(file: &SceneFile) -> Vec<Setting> {
    let base = scene::Options::default();
    let mut out = Vec::new();
    let with = |name: &str, file: SceneFile, options: scene::Options| Setting {
        name: name.into(),
        file,
        options,
        against_pattern: false,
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
        out.push(with(
            "sphere",
            swap("cube_envmap_perpixel", "sphere_envmap", Some(&to_sphere)),
            base,
        ));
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
    if has_procedural_2d {
        for size in [64, 256, PATTERN_SIZE] {
            out.push(Setting {
                against_pattern: true,
                ..with(
                    &format!("texture{size}"),
                    with_texture_size(file, size),
                    base,
                )
            });
        }
    }
    out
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
    let file = SceneFile::read(path)?;
    let reference_options = reference::Options {
        samples: options.samples,
        allow_outside: options.allow_outside,
        ..Default::default()
    };
    let truth = reference::render(&file, path, &reference_options)?;
    let mut pattern_truth = None;
    let mut rows = Vec::new();
    for s in settings(&file) {
        let truth = if s.against_pattern {
            if pattern_truth.is_none() {
                let pattern = with_texture_size(&file, PATTERN_SIZE);
                pattern_truth = Some(reference::render(&pattern, path, &reference_options)?);
            }
            pattern_truth.as_ref().unwrap_or(&truth)
        } else {
            &truth
        };
        let setting_options = scene::Options {
            allow_outside: options.allow_outside,
            ..s.options
        };
        let mut scene = Scene::from_file(gpu, s.file.clone(), path, &setting_options)
            .map_err(|e| setting_error(&s.name, e))?;
        // The first frame compiles the driver's shaders; it is not timed.
        let frame = scene.render(gpu).map_err(|e| setting_error(&s.name, e))?;
        let mut times = Vec::new();
        for _ in 0..options.frames.max(1) {
            let t = Instant::now();
            let f = scene.render(gpu).map_err(|e| setting_error(&s.name, e))?;
            let wall = t.elapsed().as_secs_f64() * 1e3;
            times.push(f.gpu_ms.unwrap_or(wall));
        }
        times.sort_by(f64::total_cmp);
        let (flip_mean, psnr_db, max_error) = compare(truth, &frame);
        rows.push(Row {
            setting: s.name,
            flip_mean,
            psnr_db,
            max_error,
            frame_ms: times[times.len() / 2],
            relative_time: 0.0,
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

/// The table as printed by `effectc accuracy`, Pareto-optimal settings starred.
pub fn table(rows: &[Row]) -> String {
    let front = pareto(rows);
    let mut s = format!(
        "{:<24} {:>9} {:>8} {:>9} {:>9} {:>8}\n",
        "setting", "FLIP", "PSNR dB", "max err", "frame ms", "relative"
    );
    for (i, r) in rows.iter().enumerate() {
        s.push_str(&format!(
            "{:<24} {:>9.5} {:>8.2} {:>9.4} {:>9.4} {:>7.2}×{}\n",
            r.setting,
            r.flip_mean,
            r.psnr_db,
            r.max_error,
            r.frame_ms,
            r.relative_time,
            if front.contains(&i) { " *" } else { "" }
        ));
    }
    s.push_str("* on the Pareto frontier: no other setting is both faster and more accurate\n");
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
