//! `effectc render`: loads a scene (compiling only the effects it names), renders one frame
//! headlessly and writes it as a PNG — through wgpu, through OpenGL itself (`--via gl`, the
//! effects' original GLSL on Mesa's llvmpipe), or both with their difference (`--compare`).

use std::io::Write;
use std::path::PathBuf;

use effectc_runtime::{Backend, Gpu, Scene, Via, scene};

#[derive(clap::Args)]
pub struct RenderArgs {
    /// The scene file (.ron).
    scene: PathBuf,
    /// The PNG to write.
    #[arg(short, long)]
    output: PathBuf,
    /// Frame width (default: the scene's).
    #[arg(long)]
    width: Option<u32>,
    /// Frame height (default: the scene's).
    #[arg(long)]
    height: Option<u32>,
    /// Samples per pixel, 1 or 4 (default: the scene's).
    #[arg(long)]
    msaa: Option<u32>,
    /// Graphics API: vulkan, gl or auto.
    #[arg(long, default_value = "auto")]
    backend: Backend,
    /// What draws the frame: wgpu given effectc's WGSL (wgsl) or SPIR-V (spirv), or OpenGL
    /// given the effects' original GLSL (gl: Mesa's llvmpipe, 4.5 compatibility profile,
    /// headless through EGL).
    #[arg(long, value_enum, default_value = "wgsl")]
    via: DrawnVia,
    /// Draw the frame through wgpu and through OpenGL and compare them: writes OUTPUT (wgpu's),
    /// OUTPUT with `.gl.png` (OpenGL's) and `.diff.png` (the difference, ×8), and prints FLIP
    /// and PSNR. With --via spirv, wgpu is given SPIR-V.
    #[arg(long)]
    compare: bool,
    /// Render with the CPU reference renderer instead of wgpu (ground truth; slow).
    #[arg(long)]
    reference: bool,
    /// Fail when any object fails to load, instead of rendering the rest and warning.
    #[arg(long)]
    strict: bool,
    /// The reference's samples per pixel are N × N.
    #[arg(long, default_value_t = 8)]
    samples: u32,
    /// With --reference: intersect the built-in shapes' ideal surfaces (true sphere, torus,
    /// cylinder, exact normals) instead of the triangles the GPU draws.
    #[arg(long)]
    ideal_shapes: bool,
    /// Supersampling: render N times the size each way and average each N × N block in linear
    /// light (wgpu only; the reference has --samples).
    #[arg(long, default_value_t = 1)]
    supersample: u32,
    /// Frames to render, at times 0, T/N, 2T/N, … seconds: with N > 1 the PNG is a sprite
    /// sheet, the frames left to right.
    #[arg(long, default_value_t = 1)]
    frames: u32,
    /// Seconds the frames span (T).
    #[arg(long, default_value_t = 1.0)]
    time: f32,
}

/// What draws a frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum DrawnVia {
    Wgsl,
    Spirv,
    Gl,
}

/// The largest supersampling factor (a 256² frame at 16 is 4096²).
const MAX_SUPERSAMPLE: u32 = 16;

/// Most frames one sprite sheet takes.
const MAX_FRAMES: u32 = 64;

#[derive(clap::Args)]
pub struct WebArgs {
    /// The scene file (.ron).
    pub scene: PathBuf,
    /// Output folder: index.html, effectc-web.js, plan.json, data.bin, shaders/.
    #[arg(short, long)]
    pub output: PathBuf,
}

/// `effectc web`: the scene's draw plan and the page that replays it, written atomically.
pub fn run_web(
    args: &WebArgs,
    allow_outside: bool,
    json: bool,
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> u8 {
    let result = (|| {
        let file = scene::SceneFile::read(&args.scene)?;
        // Rendered textures are drawn by the runtime and read back: only they need a GPU.
        let mut options = effectc_runtime::web::Options {
            allow_outside,
            ..Default::default()
        };
        if file.has_rendered_textures() {
            let gpu = Gpu::new(Backend::Auto)?;
            let passes =
                effectc_runtime::web::render_passes(&gpu, &file, &args.scene, allow_outside)?;
            options.rendered = passes.rendered;
            options.light_world_to_clip = passes.light_world_to_clip;
        }
        let export = effectc_runtime::web::export_scene(file, &args.scene, &options)?;
        effectc_compiler::bundle::write_atomically(
            &args.output,
            &export.files,
            effectc_compiler::bundle::Durability::Atomic,
        )
        .map_err(|e| effectc_runtime::Error::Write {
            path: args.output.clone(),
            message: e.to_string(),
        })?;
        let summary = format!(
            "exported {} to {}: {} draws, {} pipelines, {} textures, {:.1} MiB of data\nview it: cd {} && python3 -m http.server, then open http://localhost:8000/",
            args.scene.display(),
            args.output.display(),
            export.draws,
            export.pipelines,
            export.textures,
            export.data_bytes as f64 / (1 << 20) as f64,
            args.output.display()
        );
        let json = serde_json::json!({
            "command": "web",
            "scene": args.scene.display().to_string(),
            "output": args.output.display().to_string(),
            "draws": export.draws,
            "pipelines": export.pipelines,
            "textures": export.textures,
            "data_bytes": export.data_bytes,
        });
        Ok(Outcome::done(summary, json))
    })();
    finish(result, json, out, err)
}

pub fn run(
    args: &RenderArgs,
    allow_outside: bool,
    json: bool,
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> u8 {
    finish(render(args, allow_outside), json, out, err)
}

/// What a scene command did: its summary for people, the objects a lenient load left out, and
/// both as one JSON object for tools (`--message-format json`).
struct Outcome {
    summary: String,
    left_out: Vec<scene::LeftOut>,
    json: serde_json::Value,
}

impl Outcome {
    fn done(summary: String, json: serde_json::Value) -> Outcome {
        Outcome {
            summary,
            left_out: Vec::new(),
            json,
        }
    }
}

/// Prints the outcome: the summary, and the objects left out (to `err`), or the error; with
/// `json`, one JSON object on `out` instead (the objects left out and an error's compile
/// diagnostics as `effectc check --message-format json` gives them). The exit code: 1 when
/// anything failed, even if a frame was written without it (so CI notices).
fn finish(
    result: effectc_runtime::Result<Outcome>,
    json: bool,
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> u8 {
    match result {
        Ok(o) if json => {
            let mut value = o.json;
            let left: Vec<serde_json::Value> = o
                .left_out
                .iter()
                .map(|l| {
                    serde_json::json!({
                        "object": l.object,
                        "message": l.message,
                        "diagnostics": l.diagnostics,
                    })
                })
                .collect();
            if let serde_json::Value::Object(map) = &mut value {
                map.insert("left_out".into(), serde_json::Value::Array(left));
            }
            let _ = writeln!(out, "{value}");
            u8::from(!o.left_out.is_empty())
        }
        Ok(o) => {
            let _ = writeln!(out, "{}", o.summary.trim_end());
            for l in &o.left_out {
                let _ = writeln!(
                    err,
                    "error: object `{}` left out: {} (the frame was written without it; with --strict no frame is written)",
                    l.object, l.message
                );
            }
            u8::from(!o.left_out.is_empty())
        }
        Err(e) if json => {
            let value = serde_json::json!({
                "error": e.to_string(),
                "diagnostics": e.diagnostics_json(),
            });
            let _ = writeln!(out, "{value}");
            1
        }
        Err(e) => {
            // The message already contains its causes (`object `ball`: effect …`).
            let _ = writeln!(err, "error: {e}");
            1
        }
    }
}

fn render(args: &RenderArgs, allow_outside: bool) -> effectc_runtime::Result<Outcome> {
    let file = scene::SceneFile::read(&args.scene)?;
    if args.reference {
        let options = effectc_runtime::reference::Options {
            samples: args.samples,
            width: args.width,
            height: args.height,
            allow_outside,
            ideal_shapes: args.ideal_shapes,
        };
        let frame = effectc_runtime::reference::render(&file, &args.scene, &options)?;
        frame.save_png(&args.output)?;
        let n = options.samples.clamp(1, 64);
        return Ok(Outcome::done(
            format!(
                "rendered {} to {} ({}×{}, CPU reference, {n}×{n} samples per pixel)",
                args.scene.display(),
                args.output.display(),
                frame.width,
                frame.height,
            ),
            serde_json::json!({
                "command": "render",
                "scene": args.scene.display().to_string(),
                "output": args.output.display().to_string(),
                "width": frame.width,
                "height": frame.height,
                "renderer": "reference",
                "samples_per_pixel": n * n,
                "ideal_shapes": args.ideal_shapes,
            }),
        ));
    }
    if args.via == DrawnVia::Gl && !args.compare {
        return render_gl(args, &file, allow_outside);
    }
    let k = args.supersample;
    if !(1..=MAX_SUPERSAMPLE).contains(&k) {
        return Err(effectc_runtime::Error::Invalid {
            message: format!("--supersample {k}: 1 to {MAX_SUPERSAMPLE}"),
        });
    }
    let (width, height) = if k > 1 {
        (
            Some(args.width.unwrap_or(file.output.width) * k),
            Some(args.height.unwrap_or(file.output.height) * k),
        )
    } else {
        (args.width, args.height)
    };
    let gpu = Gpu::new(args.backend)?;
    let options = scene::Options {
        via: if args.via == DrawnVia::Spirv {
            Via::Spirv
        } else {
            Via::Wgsl
        },
        width,
        height,
        msaa: args.msaa,
        lenient: !args.strict,
        allow_outside,
        ..Default::default()
    };
    if !(1..=MAX_FRAMES).contains(&args.frames) || !args.time.is_finite() {
        return Err(effectc_runtime::Error::Invalid {
            message: format!(
                "--frames {} --time {}: 1 to {MAX_FRAMES} frames over a finite time",
                args.frames, args.time
            ),
        });
    }
    let gl_file = args.compare.then(|| file.clone());
    let mut scene = Scene::from_file(&gpu, file, &args.scene, &options)?;
    let mut frames = Vec::new();
    let mut drawn = Vec::new();
    for i in 0..args.frames {
        scene.set_time(args.time * i as f32 / args.frames as f32);
        frames.push(scene.render(&gpu)?.reduce(k)?);
        drawn.push(scene.passes_drawn().len());
    }
    let frame = sprite_sheet(&frames);
    frame.save_png(&args.output)?;
    let r = &scene.report;
    // `2 passes: left cube map 6 × 128², right cube map 6 × 128² (4 drawn for this frame)`;
    // over several frames, how many each frame drew (a kept map draws none).
    let passes = if r.passes.is_empty() {
        String::new()
    } else {
        let per_frame = match drawn.as_slice() {
            [one] => format!("{one} drawn for this frame"),
            many => format!(
                "drawn per frame: {}",
                many.iter()
                    .map(|n| n.to_string())
                    .collect::<Vec<_>>()
                    .join(" ")
            ),
        };
        format!(
            "\n{} pass{}: {} ({per_frame})",
            r.passes.len(),
            if r.passes.len() == 1 { "" } else { "es" },
            r.passes.join(", "),
        )
    };
    let via = match args.via {
        DrawnVia::Spirv => "SPIR-V",
        DrawnVia::Wgsl | DrawnVia::Gl => "WGSL",
    };
    let compared = match &gl_file {
        Some(file) => Some(compare_with_gl(args, file, &frame, allow_outside)?),
        None => None,
    };
    let mut json = serde_json::json!({
        "command": "render",
        "scene": args.scene.display().to_string(),
        "output": args.output.display().to_string(),
        "width": frame.width,
        "height": frame.height,
        "renderer": gpu.describe(),
        "via": via,
        "supersample": k,
        "frames": args.frames,
        "effects": r.effects,
        "library": r.library,
        "variants": r.variants,
        "resources": r.resources(),
        "passes": r.passes,
        "passes_drawn": drawn,
    });
    let mut compare_line = String::new();
    if let (Some(c), serde_json::Value::Object(map)) = (&compared, &mut json) {
        map.insert("compare".into(), c.json.clone());
        compare_line = format!("\n{}", c.summary);
    }
    Ok(Outcome {
        summary: format!(
            "rendered {} to {} ({}×{}, {} via {})\n{} of {} effects loaded: {}\n{}{passes}{compare_line}",
            args.scene.display(),
            args.output.display(),
            frame.width,
            frame.height,
            gpu.describe(),
            via,
            r.effects.len(),
            r.library,
            r.variants.join(", "),
            r.resources()
        ),
        left_out: r.failed.clone(),
        json,
    })
}

/// Frames of one size side by side, left to right (one frame: itself).
fn sprite_sheet(frames: &[effectc_runtime::Frame]) -> effectc_runtime::Frame {
    let Some(first) = frames.first() else {
        return effectc_runtime::Frame {
            width: 0,
            height: 0,
            pixels: effectc_runtime::Pixels::Rgba8(Vec::new()),
            srgb: false,
            gpu_ms: None,
        };
    };
    if frames.len() == 1 {
        return first.clone();
    }
    let (w, h) = (first.width as usize, first.height as usize);
    let rows: Vec<Vec<u8>> = frames.iter().map(|f| f.to_rgba8()).collect();
    let mut pixels = Vec::with_capacity(w * h * 4 * frames.len());
    for y in 0..h {
        for f in &rows {
            pixels.extend_from_slice(&f[y * w * 4..(y + 1) * w * 4]);
        }
    }
    effectc_runtime::Frame {
        width: first.width * frames.len() as u32,
        height: first.height,
        pixels: effectc_runtime::Pixels::Rgba8(pixels),
        srgb: first.srgb,
        gpu_ms: None,
    }
}

/// An OpenGL oracle error as the runtime's: a compile error keeps its diagnostics.
fn from_gl(e: effectc_gl::Error) -> effectc_runtime::Error {
    match e {
        effectc_gl::Error::Runtime(e) => e,
        e => effectc_runtime::Error::Invalid {
            message: e.to_string(),
        },
    }
}

fn gl_options(args: &RenderArgs, allow_outside: bool) -> effectc_gl::Options {
    effectc_gl::Options {
        width: args.width,
        height: args.height,
        msaa: args.msaa,
        allow_outside,
    }
}

/// `--via gl`: the frame OpenGL draws from the effects' original GLSL.
fn render_gl(
    args: &RenderArgs,
    file: &scene::SceneFile,
    allow_outside: bool,
) -> effectc_runtime::Result<Outcome> {
    if args.frames != 1 || args.supersample != 1 {
        return Err(effectc_runtime::Error::Invalid {
            message: "--via gl draws one frame at time 0, without --supersample or --frames".into(),
        });
    }
    let drawn = effectc_gl::render_file(file, &args.scene, &gl_options(args, allow_outside))
        .map_err(from_gl)?;
    drawn.frame.save_png(&args.output)?;
    Ok(Outcome::done(
        format!(
            "rendered {} to {} ({}×{}, OpenGL {} on {}, the effects' original GLSL)",
            args.scene.display(),
            args.output.display(),
            drawn.frame.width,
            drawn.frame.height,
            drawn.version,
            drawn.renderer,
        ),
        serde_json::json!({
            "command": "render",
            "scene": args.scene.display().to_string(),
            "output": args.output.display().to_string(),
            "width": drawn.frame.width,
            "height": drawn.frame.height,
            "renderer": format!("OpenGL {} on {}", drawn.version, drawn.renderer),
            "via": "GL",
        }),
    ))
}

/// What `--compare` found.
struct Compared {
    summary: String,
    json: serde_json::Value,
}

/// `OUTPUT.gl.png` and `OUTPUT.diff.png` beside OUTPUT, and the figures of wgpu's frame
/// against OpenGL's.
fn compare_with_gl(
    args: &RenderArgs,
    file: &scene::SceneFile,
    frame: &effectc_runtime::Frame,
    allow_outside: bool,
) -> effectc_runtime::Result<Compared> {
    let mut options = gl_options(args, allow_outside);
    // The same size as wgpu's frame, whatever supersampling made it.
    options.width = Some(frame.width);
    options.height = Some(frame.height);
    let gl = effectc_gl::render_file(file, &args.scene, &options).map_err(from_gl)?;
    let beside = |suffix: &str| {
        let stem = args
            .output
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        args.output.with_file_name(format!("{stem}.{suffix}.png"))
    };
    let (gl_png, diff_png) = (beside("gl"), beside("diff"));
    gl.frame.save_png(&gl_png)?;
    let (a, b) = (frame.to_rgba8(), gl.frame.to_rgba8());
    let diff: Vec<u8> = a
        .chunks_exact(4)
        .zip(b.chunks_exact(4))
        .flat_map(|(p, q)| {
            let d = |i: usize| (u16::from(p[i].abs_diff(q[i])) * 8).min(255) as u8;
            [d(0), d(1), d(2), 255]
        })
        .collect();
    effectc_runtime::Frame {
        width: frame.width,
        height: frame.height,
        pixels: effectc_runtime::Pixels::Rgba8(diff),
        srgb: false,
        gpu_ms: None,
    }
    .save_png(&diff_png)?;
    let (flip, psnr, max) = effectc_runtime::accuracy::compare(&gl.frame, frame);
    let levels = (max * 255.0).round();
    Ok(Compared {
        summary: format!(
            "against OpenGL ({} on {}): FLIP mean {flip:.4}, PSNR {psnr:.1} dB, largest difference {levels} of 255; wrote {} and {}",
            gl.version,
            gl.renderer,
            gl_png.display(),
            diff_png.display()
        ),
        json: serde_json::json!({
            "gl_output": gl_png.display().to_string(),
            "diff_output": diff_png.display().to_string(),
            "renderer": format!("OpenGL {} on {}", gl.version, gl.renderer),
            "flip_mean": flip,
            "psnr_db": if psnr.is_finite() { serde_json::json!(psnr) } else { serde_json::json!("inf") },
            "max_difference": levels,
        }),
    })
}

#[derive(clap::Args)]
pub struct AccuracyArgs {
    /// The scene file (.ron); its effects must be ones the reference renderer models.
    scene: PathBuf,
    /// Output folder for accuracy.csv, accuracy.svg and the reference frame.
    #[arg(short, long)]
    output: PathBuf,
    /// Frames timed per setting (the median is reported).
    #[arg(long, default_value_t = 31)]
    frames: u32,
    /// The reference's samples per pixel are N × N.
    #[arg(long, default_value_t = 8)]
    samples: u32,
    /// Graphics API: vulkan, gl or auto.
    #[arg(long, default_value = "auto")]
    backend: Backend,
}

pub fn run_accuracy(
    args: &AccuracyArgs,
    allow_outside: bool,
    json: bool,
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> u8 {
    finish(accuracy(args, allow_outside), json, out, err)
}

fn accuracy(args: &AccuracyArgs, allow_outside: bool) -> effectc_runtime::Result<Outcome> {
    use effectc_runtime::accuracy;
    let gpu = Gpu::new(args.backend)?;
    let options = accuracy::Options {
        frames: args.frames,
        samples: args.samples,
        allow_outside,
    };
    // The ladder renders many settings: a bar on stderr while it runs (drawn only on a terminal).
    let bar = indicatif::ProgressBar::new(0);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:30} {pos}/{len} settings  {msg}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let result = accuracy::run_with_progress(&gpu, &args.scene, &options, &mut |p| {
        bar.set_length(p.total as u64);
        bar.set_position(p.done as u64);
        bar.set_message(p.next.to_string());
    });
    bar.finish_and_clear();
    let (rows, truth) = result?;
    let title = format!(
        "{}: error against time ({})",
        args.scene
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default(),
        gpu.describe()
    );
    let svg = accuracy::plot_svg(&rows, &title)?;
    let write_err = |e: std::io::Error| effectc_runtime::Error::Write {
        path: args.output.clone(),
        message: e.to_string(),
    };
    effectc_compiler::bundle::write_atomically(
        &args.output,
        &[
            ("accuracy.csv".into(), accuracy::csv(&rows).into_bytes()),
            ("accuracy.svg".into(), svg.into_bytes()),
            (
                "summary.txt".into(),
                accuracy::summary(&rows, &args.scene.display().to_string(), &gpu.describe())
                    .into_bytes(),
            ),
        ],
        effectc_compiler::bundle::Durability::Atomic,
    )
    .map_err(write_err)?;
    truth.save_png(&args.output.join("reference.png"))?;
    let file = effectc_runtime::scene::SceneFile::read(&args.scene)?;
    let timing = if accuracy::timed_by_wall_clock(&file) {
        "wall time of whole frames, every rendered texture drawn again each frame"
    } else if gpu
        .adapter
        .features()
        .contains(wgpu::Features::TIMESTAMP_QUERY)
    {
        "GPU timestamps around the render pass"
    } else {
        "wall time of render and readback"
    };
    let row_json: Vec<serde_json::Value> = rows
        .iter()
        .map(|r| {
            serde_json::json!({
                "setting": r.setting,
                "flip_mean": r.flip_mean,
                "psnr_db": r.psnr_db,
                "max_error": r.max_error,
                "frame_ms": r.frame_ms,
                "relative_time": r.relative_time,
                "same_as": r.same_as,
            })
        })
        .collect();
    let json = serde_json::json!({
        "command": "accuracy",
        "scene": args.scene.display().to_string(),
        "output": args.output.display().to_string(),
        "adapter": gpu.describe(),
        "frames": args.frames,
        "timing": timing,
        "reference_samples_per_pixel": options.samples * options.samples,
        "rows": row_json,
        "pareto": accuracy::pareto(&rows).iter().map(|i| rows[*i].setting.clone()).collect::<Vec<_>>(),
        "recommended": accuracy::recommend(&rows).map(|i| rows[i].setting.clone()),
        "recommendation": accuracy::recommendation(&rows).trim(),
        "files": ["accuracy.csv", "accuracy.svg", "summary.txt", "reference.png"],
    });
    Ok(Outcome::done(
        format!(
            "{}{}\nmeasured on {}; frame time: median of {} frames, {timing}; reference: {}×{} samples per pixel\nwrote {}/accuracy.csv, accuracy.svg, summary.txt, reference.png\n",
            accuracy::table(&rows),
            accuracy::recommendation(&rows),
            gpu.describe(),
            args.frames,
            options.samples,
            options.samples,
            args.output.display()
        ),
        json,
    ))
}
