//! Frame time and time to first frame on whatever adapter wgpu finds (lavapipe without a GPU).
//!
//! - `frame/SCENE`: one warm frame of each demo scene (render + readback).
//! - overhead: the texture scene through the runtime, and the same frame drawn by a wgpu
//!   program written by hand (`frame/hand_written.rs`: same WGSL, same texels, one interleaved
//!   vertex buffer), the frames checked to agree up to one level first; measured interleaved
//!   (printed) for one cube, a hundred cubes of one pipeline, and one cube with GPU timestamps
//!   on both sides, then by criterion (`overhead/runtime`, `overhead/hand-written`). The
//!   hand-written program also prices each piece of work beyond the frame itself (error
//!   scopes, views made per frame, pass timestamps) against itself without it.
//! - `first_frame/skybox`, `first_frame/showcase`: open a device, load the scene (compile its
//!   effects, build pipelines, make textures and meshes) and render its first frame, with
//!   Mesa's shader cache off; `first_frame/library` does the same for one scene holding every
//!   demo scene's objects — the whole library compiled, built and drawn, which is what a
//!   runtime that loads everything up front pays before its first frame.
//!
//! `cargo bench -p effectc-runtime --bench frame` (criterion; results in target/criterion).

#![allow(clippy::panic, clippy::unwrap_used, clippy::expect_used)] // a benchmark, not library code

use std::path::{Path, PathBuf};
use std::time::Duration;

use std::hint::black_box;
use std::time::Instant;

use criterion::{Criterion, criterion_group, criterion_main};
use effectc_runtime::{Backend, Gpu, Scene, scene};

#[path = "frame/hand_written.rs"]
mod hand_written;
use hand_written::{Extras, HandWritten, Setup};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn ron_files(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .collect();
    v.sort();
    v
}

fn frames(c: &mut Criterion) {
    let gpu = Gpu::new(Backend::Auto).unwrap();
    eprintln!("adapter: {}", gpu.describe());
    let mut group = c.benchmark_group("frame");
    group
        .sample_size(30)
        .measurement_time(Duration::from_secs(3));
    for path in ron_files(&root().join("effects/scenes")) {
        let name = path.file_stem().unwrap().to_string_lossy().into_owned();
        let mut s = Scene::load(&gpu, &path, &Default::default()).unwrap();
        s.render(&gpu).unwrap(); // the first frame compiles Mesa's shaders
        group.bench_function(&name, |b| b.iter(|| s.render(&gpu).unwrap()));
    }
    group.finish();
}

/// Runs `a` and `b` alternately, `n` times each, and returns their median times: A B A B …,
/// so that the machine's drift (larger here than the differences measured) falls on both.
fn interleaved(n: usize, mut a: impl FnMut(), mut b: impl FnMut()) -> (Duration, Duration) {
    let (mut ta, mut tb) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for _ in 0..n {
        let t = Instant::now();
        a();
        ta.push(t.elapsed());
        let t = Instant::now();
        b();
        tb.push(t.elapsed());
    }
    ta.sort();
    tb.sort();
    (ta[n / 2], tb[n / 2])
}

/// The texture scene with `count` cubes: one, as the demo scene has it, or a grid of them, all
/// of one pipeline.
fn texture_scene(count: usize) -> scene::SceneFile {
    let mut file = scene::SceneFile::read(&root().join("effects/scenes/texture.ron")).unwrap();
    if count > 1 {
        let cube = file.objects[0].clone();
        let side = (count as f32).sqrt().ceil() as usize;
        let spacing = 2.4 / side as f32;
        file.objects = (0..count)
            .map(|i| {
                let mut o = cube.clone();
                o.name = format!("cube {i}");
                let (x, z) = ((i % side) as f32, (i / side) as f32);
                let centre = (side as f32 - 1.0) / 2.0;
                o.transform.translation = ((x - centre) * spacing, 0.0, (z - centre) * spacing);
                let s = spacing * 0.4;
                o.transform.scale = (s, s, s);
                o.transform.rotation = (0.0, 17.0 * i as f32, 0.0);
                o
            })
            .collect();
    }
    file
}

/// How many bytes of two frames differ, and by how many levels at most.
fn difference(a: &[u8], b: &[u8]) -> (usize, u8) {
    assert_eq!(a.len(), b.len(), "the two frames differ in size");
    a.iter()
        .zip(b)
        .map(|(x, y)| x.abs_diff(*y))
        .filter(|d| *d > 0)
        .fold((0, 0), |(n, m), d| (n + 1, m.max(d)))
}

/// The runtime's scene and the hand-written program of the same frame.
fn pair(gpu: &Gpu, count: usize, extras: Extras) -> (Scene, HandWritten) {
    let file = texture_scene(count);
    let path = root().join("effects/scenes/texture.ron");
    let mut s = Scene::from_file(gpu, file.clone(), &path, &Default::default()).unwrap();
    if extras.timestamps {
        assert!(s.time_gpu(gpu));
    }
    let state = s.frame_state();
    let setup = Setup {
        effect: &root().join("effects/texture.ron"),
        size: (s.target().width, s.target().height),
        clear: [file.clear.0, file.clear.1, file.clear.2, file.clear.3].map(f64::from),
        view: state.world_to_view,
        projection: state.view_to_clip,
        models: s.draws().iter().map(|d| d.model_to_world).collect(),
    };
    let hand = HandWritten::new(gpu, &setup, extras);
    // Both draw the same frame: the same triangles through the same WGSL, up to one level of
    // rounding where the two vertex layouts (four floats a stream, or interleaved) meet the
    // driver's interpolation.
    let (ours, theirs) = (s.render(gpu).unwrap().to_rgba8(), hand.frame(gpu));
    let (bytes, levels) = difference(&ours, &theirs);
    eprintln!(
        "{count} object(s): the frames agree up to {levels} level(s) in {bytes} of {} bytes",
        ours.len()
    );
    assert!(
        levels <= 1,
        "the two programs must draw the same frame (up to one level); {bytes} bytes differ, by up to {levels}"
    );
    (s, hand)
}

/// Frames measured against each other, interleaved.
const N: usize = 400;

/// Measures `a` against `b` interleaved and prints their medians and ratio.
fn compare(what: &str, names: [&str; 2], a: impl FnMut(), b: impl FnMut()) {
    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    let (ta, tb) = interleaved(N, a, b);
    eprintln!(
        "{what}, interleaved medians of {N} frames: {} {:.3} ms, {} {:.3} ms, ratio {:.3}",
        names[0],
        ms(ta),
        names[1],
        ms(tb),
        ms(ta) / ms(tb)
    );
}

fn overhead(c: &mut Criterion) {
    let gpu = Gpu::new(Backend::Auto).unwrap();
    let timestamps = gpu
        .device
        .features()
        .contains(wgpu::Features::TIMESTAMP_QUERY);
    let plain = Extras::default();
    let timed = Extras {
        timestamps: true,
        ..plain
    };
    // The runtime against the hand-written program, the same work on both sides.
    let mut pairs = vec![(1, plain, "1 object"), (100, plain, "100 objects")];
    if timestamps {
        pairs.push((1, timed, "1 object, GPU-timed"));
    }
    for (count, extras, what) in pairs {
        let (mut s, hand) = pair(&gpu, count, extras);
        compare(
            &format!("overhead, {what}"),
            ["runtime", "hand-written"],
            || {
                black_box(s.render(&gpu).unwrap());
            },
            || {
                black_box(hand.frame(&gpu));
            },
        );
    }
    // What each piece of work beyond the frame itself costs, priced on the hand-written
    // program against itself without it.
    let (_, without) = pair(&gpu, 1, plain);
    let mut extras = vec![
        (
            "error scopes",
            Extras {
                error_scopes: true,
                ..plain
            },
        ),
        (
            "views made per frame",
            Extras {
                views_per_frame: true,
                ..plain
            },
        ),
    ];
    if timestamps {
        extras.push(("pass timestamps", timed));
    }
    for (what, extras) in extras {
        let (_, with) = pair(&gpu, 1, extras);
        compare(
            &format!("cost of {what}"),
            ["with", "without"],
            || {
                black_box(with.frame(&gpu));
            },
            || {
                black_box(without.frame(&gpu));
            },
        );
    }
    let (mut s, hand) = pair(&gpu, 1, Extras::default());
    let mut group = c.benchmark_group("overhead");
    group
        .sample_size(50)
        .measurement_time(Duration::from_secs(4));
    group.bench_function("runtime", |b| b.iter(|| s.render(&gpu).unwrap()));
    group.bench_function("hand-written", |b| b.iter(|| hand.frame(&gpu)));
    group.finish();
}

fn first_frame(c: &mut Criterion) {
    let mut group = c.benchmark_group("first_frame");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(10));
    for name in ["skybox", "showcase"] {
        let path = root().join(format!("effects/scenes/{name}.ron"));
        group.bench_function(name, |b| {
            b.iter(|| {
                let gpu = Gpu::new(Backend::Auto).unwrap();
                let mut s = Scene::load(&gpu, &path, &Default::default()).unwrap();
                s.render(&gpu).unwrap()
            })
        });
    }
    // Every demo scene's objects in one scene, under one sky: the whole library drawn.
    let scenes_dir = root().join("effects/scenes");
    let mut library = scene::SceneFile::read(&scenes_dir.join("skybox.ron")).unwrap();
    for path in ron_files(&scenes_dir) {
        let file = scene::SceneFile::read(&path).unwrap();
        library.objects.extend(file.objects);
        library.lights = file
            .lights
            .clone()
            .into_iter()
            .chain(library.lights)
            .take(2)
            .collect();
    }
    let library_path = scenes_dir.join("library.ron"); // locates relative paths; never read
    group.bench_function("library", |b| {
        b.iter(|| {
            let gpu = Gpu::new(Backend::Auto).unwrap();
            let mut s = Scene::from_file(&gpu, library.clone(), &library_path, &Default::default())
                .unwrap();
            s.render(&gpu).unwrap()
        })
    });
    let gpu = Gpu::new(Backend::Auto).unwrap();
    for (name, path) in [
        ("skybox", scenes_dir.join("skybox.ron")),
        ("showcase", scenes_dir.join("showcase.ron")),
    ] {
        let s = Scene::load(&gpu, &path, &Default::default()).unwrap();
        eprintln!(
            "{name}: {} variants compiled: {}",
            s.report.variants.len(),
            s.report.variants.join(", ")
        );
    }
    let s = Scene::from_file(&gpu, library.clone(), &library_path, &Default::default()).unwrap();
    eprintln!(
        "library: {} variants compiled: {}",
        s.report.variants.len(),
        s.report.variants.join(", ")
    );
    group.finish();
}

fn all(c: &mut Criterion) {
    // Mesa caches compiled shaders on disk; first frames must pay for the compile.
    // SAFETY: set before any thread is started.
    unsafe { std::env::set_var("MESA_SHADER_CACHE_DISABLE", "true") };
    if std::env::var_os("XDG_RUNTIME_DIR").is_none() {
        unsafe { std::env::set_var("XDG_RUNTIME_DIR", std::env::temp_dir()) };
    }
    frames(c);
    overhead(c);
    first_frame(c);
}

criterion_group!(benches, all);
criterion_main!(benches);
