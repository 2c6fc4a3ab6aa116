//! Render tests: every demo scene against its golden frame (NVIDIA FLIP), WGSL against SPIR-V,
//! Vulkan against GL, the skybox's faces by construction, and the runtime's errors.
//!
//! Without an adapter these tests skip with a message saying how to install one, except in
//! CI (`CI` or `EFFECTC_REQUIRE_ADAPTER` set), where a missing adapter fails them.
//! Regenerate golden frames with `EFFECTC_UPDATE_GOLDEN=1 cargo test --workspace render`.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use effectc_runtime::{Backend, ColorFormat, Frame, Gpu, Scene, Via, scene};

use crate::common::{adapter_required, at_root, effectc};

/// The shared device, or `None` (after saying why) where there is none and none is required.
fn gpu_for(backend: Backend) -> Option<&'static Gpu> {
    static VULKAN: OnceLock<Result<Gpu, String>> = OnceLock::new();
    static GL: OnceLock<Result<Gpu, String>> = OnceLock::new();
    static AUTO: OnceLock<Result<Gpu, String>> = OnceLock::new();
    static QUIET: std::sync::Once = std::sync::Once::new();
    QUIET.call_once(|| {
        // Mesa's drivers print an error when XDG_RUNTIME_DIR is unset (CI containers); any
        // folder quiets them. SAFETY: Rust's own readers take the environment lock, and no
        // driver thread runs before the first device is made, which happens after this.
        if std::env::var_os("XDG_RUNTIME_DIR").is_none() {
            unsafe { std::env::set_var("XDG_RUNTIME_DIR", std::env::temp_dir()) };
        }
    });
    let cell = match backend {
        Backend::Vulkan => &VULKAN,
        Backend::Gl => &GL,
        _ => &AUTO,
    };
    match cell.get_or_init(|| Gpu::new(backend).map_err(|e| e.to_string())) {
        Ok(g) => Some(g),
        Err(e) => {
            assert!(
                !adapter_required(),
                "render tests need an adapter in CI: {e}"
            );
            eprintln!("skipping a render test: {e}");
            None
        }
    }
}

pub fn gpu() -> Option<&'static Gpu> {
    gpu_for(Backend::Auto)
}

/// Every demo scene, by name: those of effects/scenes, and those with rendered textures in
/// effects/scenes/passes (named `passes/NAME`).
pub(crate) fn scenes() -> Vec<String> {
    let in_dir = |dir: &str, prefix: &str| -> Vec<String> {
        std::fs::read_dir(at_root().join(dir))
            .expect("a scenes folder")
            .filter_map(|e| e.ok())
            .filter_map(|e| {
                let n = e.file_name().to_string_lossy().into_owned();
                n.strip_suffix(".ron").map(|n| format!("{prefix}{n}"))
            })
            .collect()
    };
    let mut names = in_dir("effects/scenes", "");
    names.extend(in_dir("effects/scenes/passes", "passes/"));
    names.sort();
    names
}

fn render(gpu: &Gpu, scene: &str, options: &scene::Options) -> Frame {
    let path = at_root().join(format!("effects/scenes/{scene}.ron"));
    let mut s = Scene::load(gpu, &path, options).unwrap_or_else(|e| panic!("{scene}: {e}"));
    s.render(gpu).unwrap_or_else(|e| panic!("{scene}: {e}"))
}

/// FLIP bounds of a scene's frame against its golden frame: (mean, 99th percentile).
///
/// The golden frames were rendered on lavapipe (Mesa 22.3, LLVM 15), where CI renders too and
/// the measured error is 0. The bounds are there for other rasterizers, which differ in
/// texture-filter precision, in the 2×2-quad derivatives that pick mip levels, and in edge
/// coverage. wgpu's own example tests use FLIP means of 0.015 (skybox), 0.02 (mipmap) and
/// 0.04 (cube) across GPUs; ours follow the same reasoning, scene by scene.
fn bounds(scene: &str) -> (f32, f32) {
    match scene {
        // Large smooth faces; the error concentrates on the labels' hard edges.
        "skybox" => (0.015, 0.25),
        // Reflections amplify small differences of interpolated normals, and the sky's
        // checkered ground is minified hard near the horizon.
        "cube_envmap" | "cube_envmap_perpixel" | "sphere_envmap" | "showcase" => (0.02, 0.3),
        // Dynamic maps are drawn by the same rasterizer and then reflected: the reflection
        // carries the rasterizer's edge coverage of the objects in the map, once per bounce.
        s if s.starts_with("passes/") => (0.02, 0.3),
        // The broken sphere's seam streak is a sliver a pixel wide whose coverage differs
        // from rasterizer to rasterizer.
        "texgen_seam" => (0.03, 0.4),
        // Mipmapped, trilinearly filtered textures under minification: wgpu's mipmap bound.
        _ => (0.02, 0.3),
    }
}

fn rgb(frame_rgba: &[u8]) -> Vec<u8> {
    frame_rgba
        .chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect()
}

/// (FLIP mean, FLIP 99th percentile, FLIP error map) of `test` against `reference`.
fn flip(
    reference: &image::RgbaImage,
    test: &[u8],
    w: u32,
    h: u32,
) -> (f32, f32, nv_flip::FlipImageFloat) {
    let r = nv_flip::FlipImageRgb8::with_data(w, h, &rgb(reference.as_raw()));
    let t = nv_flip::FlipImageRgb8::with_data(w, h, &rgb(test));
    let map = nv_flip::flip(r, t, nv_flip::DEFAULT_PIXELS_PER_DEGREE);
    let mut pool = nv_flip::FlipPool::from_image(&map);
    (pool.mean(), pool.get_percentile(0.99, false), map)
}

/// FLIP (mean, 99th percentile) of a frame against a reference frame.
pub fn flip_frames(reference: &Frame, test: &Frame) -> (f32, f32) {
    let r = image::RgbaImage::from_raw(reference.width, reference.height, reference.to_rgba8())
        .expect("reference frame");
    let (mean, p99, _) = flip(&r, &test.to_rgba8(), test.width, test.height);
    (mean, p99)
}

fn failure_dir() -> PathBuf {
    let d = at_root().join("target/golden-failures");
    let _ = std::fs::create_dir_all(&d);
    d
}

fn save(path: &Path, rgba: &[u8], w: u32, h: u32) {
    image::save_buffer(path, rgba, w, h, image::ExtendedColorType::Rgba8)
        .unwrap_or_else(|e| panic!("writing {}: {e}", path.display()));
}

#[test]
fn every_demo_scene_matches_its_golden_frame() {
    let Some(gpu) = gpu() else { return };
    let update = std::env::var_os("EFFECTC_UPDATE_GOLDEN").is_some();
    let mut failures = Vec::new();
    for name in scenes() {
        let frame = render(gpu, &name, &Default::default());
        let rgba = frame.to_rgba8();
        let golden = at_root().join(format!("tests/golden/{name}.png"));
        if update {
            if let Some(dir) = golden.parent() {
                std::fs::create_dir_all(dir).expect("the golden folder");
            }
            save(&golden, &rgba, frame.width, frame.height);
            continue;
        }
        let Ok(reference) = image::open(&golden) else {
            failures.push(format!(
                "{name}: no golden frame at {} (write it with EFFECTC_UPDATE_GOLDEN=1)",
                golden.display()
            ));
            continue;
        };
        let reference = reference.to_rgba8();
        if reference.dimensions() != (frame.width, frame.height) {
            failures.push(format!(
                "{name}: golden frame is {:?}, the render {}×{}",
                reference.dimensions(),
                frame.width,
                frame.height
            ));
            continue;
        }
        let (mean, p99, map) = flip(&reference, &rgba, frame.width, frame.height);
        let (max_mean, max_p99) = bounds(&name);
        eprintln!("{name}: FLIP mean {mean:.5}, p99 {p99:.5} (bounds {max_mean}, {max_p99})");
        if mean > max_mean || p99 > max_p99 {
            let dir = failure_dir();
            save(
                &dir.join(format!("{}.actual.png", name.replace('/', "_"))),
                &rgba,
                frame.width,
                frame.height,
            );
            let diff = map.apply_color_lut(&nv_flip::magma_lut());
            let diff_rgba: Vec<u8> = diff
                .to_vec()
                .chunks_exact(3)
                .flat_map(|p| [p[0], p[1], p[2], 255])
                .collect();
            save(
                &dir.join(format!("{}.flip.png", name.replace('/', "_"))),
                &diff_rgba,
                frame.width,
                frame.height,
            );
            failures.push(format!(
                "{name}: FLIP mean {mean:.4} (bound {max_mean}), p99 {p99:.4} (bound {max_p99}); \
                 actual and FLIP map in {}",
                dir.display()
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn the_golden_check_catches_a_wrong_frame() {
    // The check must be able to fail: the texture scene with its texture's cells halved
    // (a plausible mistake, e.g. a wrong repeat) is far outside the bounds.
    let Some(gpu) = gpu() else { return };
    let mut file =
        scene::SceneFile::read(&at_root().join("effects/scenes/texture.ron")).expect("scene");
    file.objects[0].textures.insert(
        0,
        scene::TextureSource::Procedural(effectc_runtime::texture::Procedural::UvTest {
            size: 256,
            cells: 4,
        }),
    );
    let mut s = Scene::from_file(
        gpu,
        file,
        &at_root().join("effects/scenes/texture.ron"),
        &Default::default(),
    )
    .expect("scene loads");
    let frame = s.render(gpu).expect("renders");
    let reference = image::open(at_root().join("tests/golden/texture.png"))
        .expect("golden frame")
        .to_rgba8();
    let (mean, _, _) = flip(&reference, &frame.to_rgba8(), frame.width, frame.height);
    assert!(mean > bounds("texture").0, "FLIP mean {mean}");
}

#[test]
fn wgsl_and_spirv_frames_are_identical() {
    let Some(gpu) = gpu() else { return };
    for name in scenes() {
        let wgsl = render(
            gpu,
            &name,
            &scene::Options {
                via: Via::Wgsl,
                ..Default::default()
            },
        );
        let spirv = render(
            gpu,
            &name,
            &scene::Options {
                via: Via::Spirv,
                ..Default::default()
            },
        );
        let (a, b) = (wgsl.to_rgba8(), spirv.to_rgba8());
        let differing = a.iter().zip(&b).filter(|(x, y)| x != y).count();
        assert_eq!(
            differing, 0,
            "{name}: {differing} bytes differ between WGSL and SPIR-V"
        );
    }
}

#[test]
fn vulkan_and_gl_frames_agree() {
    // GL runs the same WGSL through naga's GLSL backend on Mesa's llvmpipe: another
    // rasterizer as far as the frames go, so the golden bounds apply. Measured: texture
    // 0.00003, showcase 0.0000, skybox 0.0053 (the labels' edges, filtered differently).
    let (Some(vk), Some(gl)) = (gpu_for(Backend::Vulkan), gpu_for(Backend::Gl)) else {
        return;
    };
    for name in ["texture", "skybox", "showcase"] {
        let a = render(vk, name, &Default::default());
        let b = render(gl, name, &Default::default());
        let reference = image::RgbaImage::from_raw(a.width, a.height, a.to_rgba8()).expect("frame");
        let (mean, p99, _) = flip(&reference, &b.to_rgba8(), a.width, a.height);
        eprintln!("{name}: Vulkan against GL: FLIP mean {mean:.5}, p99 {p99:.5}");
        let (max_mean, max_p99) = bounds(name);
        assert!(
            mean <= max_mean && p99 <= max_p99,
            "{name}: FLIP mean {mean}, p99 {p99} between Vulkan and GL"
        );
    }
}

#[test]
fn the_skybox_shows_the_face_it_looks_at() {
    // Right by construction: a camera looking down each axis sees that face's colour at the
    // centre of the frame, in an RGBA32F frame read back exactly.
    let Some(gpu) = gpu() else { return };
    use effectc_runtime::texture::CUBE_TEST_COLOURS;
    let path = at_root().join("effects/scenes/skybox.ron");
    let options = scene::Options {
        width: Some(33),
        height: Some(33),
        format: ColorFormat::Float32,
        ..Default::default()
    };
    let mut s = Scene::load(gpu, &path, &options).expect("skybox scene");
    type Xyz = (f32, f32, f32);
    let axes: [(Xyz, Xyz); 6] = [
        ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
        ((-1.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
        ((0.0, 1.0, 0.0), (0.0, 0.0, -1.0)),
        ((0.0, -1.0, 0.0), (0.0, 0.0, 1.0)),
        ((0.0, 0.0, 1.0), (0.0, 1.0, 0.0)),
        ((0.0, 0.0, -1.0), (0.0, 1.0, 0.0)),
    ];
    for (face, (dir, up)) in axes.iter().enumerate() {
        // Far from the origin: the rotation-only view must ignore where the camera is.
        let eye = (100.0, -50.0, 7.0);
        s.set_camera(scene::Camera {
            position: eye,
            target: (eye.0 + dir.0, eye.1 + dir.1, eye.2 + dir.2),
            direction: None,
            up: *up,
            fov_y: 60.0,
            near: 0.1,
            far: 10.0,
        });
        let frame = s.render(gpu).expect("renders");
        let c = frame.linear(16, 16).expect("centre pixel");
        // The texel at a face's centre is 0.75 × its colour (the gradient's middle), stored
        // as sRGB8: allow that quantisation.
        let expected: Vec<f32> = {
            let (r, g, b) = CUBE_TEST_COLOURS[face];
            [r, g, b].iter().map(|v| v * 0.75).collect()
        };
        let distance = |e: &[f32]| (0..3).map(|i| (c[i] - e[i]).abs()).fold(0f32, f32::max);
        assert!(
            distance(&expected) < 0.02,
            "looking down {}: centre {c:?}, expected {expected:?}",
            effectc_runtime::cube::FACE_NAMES[face]
        );
        for (other, (r, g, b)) in CUBE_TEST_COLOURS.iter().enumerate() {
            if other != face {
                assert!(
                    distance(&[r * 0.75, g * 0.75, b * 0.75]) > 0.1,
                    "face {other} looks alike"
                );
            }
        }
        assert!(c.iter().all(|v| v.is_finite()));
    }
}

#[test]
fn effectc_render_writes_the_showcase_png() {
    if gpu().is_none() {
        return;
    }
    let dir = tempfile::tempdir().expect("temp dir");
    let png = dir.path().join("showcase.png");
    let (code, out, err) = effectc(&[
        "render",
        "effects/scenes/showcase.ron",
        "-o",
        &png.to_string_lossy(),
        "--width",
        "160",
        "--height",
        "100",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("3 of 13 effects loaded: skybox, cube_envmap_perpixel, multitexture"),
        "{out}"
    );
    // The sky cube is made once for the skybox and the ball, which also share a sampler; the
    // ground's two units differ in anisotropy, so three samplers in all.
    assert!(
        out.contains("3 textures, 2731 KiB with mip chains (1.33× their base levels), 3 samplers"),
        "{out}"
    );
    let img = image::open(&png).expect("a PNG").to_rgba8();
    assert_eq!(img.dimensions(), (160, 100));
}

/// Writes a scene into a temporary folder beside a copy of the effect library (a scene reads
/// only below its own folder), its effects named as `EFFECTS/NAME.ron`.
fn scene_file(dir: &Path, body: &str) -> PathBuf {
    let effects = dir.join("effects");
    std::fs::create_dir_all(&effects).expect("effects folder");
    for e in std::fs::read_dir(at_root().join("effects"))
        .expect("effects")
        .flatten()
    {
        if e.path().is_file() {
            std::fs::copy(e.path(), effects.join(e.file_name())).expect("copy effect");
        }
    }
    let text = body.replace("EFFECTS", "effects");
    let path = dir.join("scene.ron");
    std::fs::write(&path, text).expect("write scene");
    path
}

fn render_error(body: &str) -> String {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = scene_file(dir.path(), body);
    let png = dir.path().join("frame.png");
    let (code, out, err) = effectc(&[
        "render",
        "--strict",
        &path.to_string_lossy(),
        "-o",
        &png.to_string_lossy(),
    ]);
    assert_eq!(code, 1, "expected a failure; stdout: {out}");
    assert!(!png.exists(), "no frame is written on failure");
    err
}

fn textured_cube(textures: &str, uniforms: &str) -> String {
    format!(
        r#"Scene(
    output: (width: 32, height: 32),
    camera: (position: (2.0, 2.0, 2.0), target: (0.0, 0.0, 0.0)),
    objects: [(
        name: "crate",
        mesh: Cube(size: 1.0),
        effect: "EFFECTS/texture.ron",
        textures: {{ {textures} }},
        uniforms: {{ {uniforms} }},
    )],
)"#
    )
}

#[test]
fn a_cube_map_on_a_2d_unit_names_effect_unit_and_uniform() {
    if gpu().is_none() {
        return;
    }
    let err = render_error(&textured_cube("0: Procedural(Sky(size: 8))", ""));
    assert!(
        err.contains("object `crate`: effect `texture`: unit 0 (`diffuseMap`) is a 2D unit, but a cube texture is bound to it"),
        "{err}"
    );
}

#[test]
fn an_empty_unit_is_an_error() {
    if gpu().is_none() {
        return;
    }
    let err = render_error(&textured_cube("", ""));
    assert!(
        err.contains("effect `texture`: nothing is bound to unit 0 (`diffuseMap`)"),
        "{err}"
    );
}

#[test]
fn a_unit_the_effect_lacks_is_an_error() {
    if gpu().is_none() {
        return;
    }
    let err = render_error(&textured_cube(
        "0: Procedural(Grid(size: 8, cells: 2)), 3: Procedural(Grid(size: 8, cells: 2))",
        "",
    ));
    assert!(
        err.contains("effect `texture` has no texture unit 3 (its units: 0 `diffuseMap`)"),
        "{err}"
    );
}

#[test]
fn a_unit_out_of_range_is_an_error() {
    if gpu().is_none() {
        return;
    }
    let err = render_error(&textured_cube(
        "0: Procedural(Grid(size: 8, cells: 2)), 16: Procedural(Grid(size: 8, cells: 2))",
        "",
    ));
    assert!(
        err.contains("unit 16 is out of range: there are 16 texture units"),
        "{err}"
    );
}

#[test]
fn unknown_and_mistyped_uniforms_are_errors() {
    if gpu().is_none() {
        return;
    }
    let grid = "0: Procedural(Grid(size: 8, cells: 2))";
    let err = render_error(&textured_cube(grid, r#""shininess": Float(3.0)"#));
    assert!(
        err.contains("effect `texture` has no uniform `shininess` (it has: modelToWorld, worldToView, viewToClip)"),
        "{err}"
    );
    let err = render_error(&textured_cube(
        grid,
        r#""modelToWorld": Vec3((1.0, 2.0, 3.0))"#,
    ));
    assert!(
        err.contains("uniform `modelToWorld` is a mat4, but a vec3 was given"),
        "{err}"
    );
}

#[test]
fn a_broken_effect_the_scene_does_not_use_does_not_stop_it() {
    if gpu().is_none() {
        return;
    }
    // A copy of the library with one effect broken: scenes that do not name it still render.
    let dir = tempfile::tempdir().expect("temp dir");
    let lib = dir.path().join("effects");
    std::fs::create_dir_all(lib.join("scenes")).expect("mkdir");
    for e in std::fs::read_dir(at_root().join("effects"))
        .expect("effects")
        .flatten()
    {
        if e.path().is_file() {
            std::fs::copy(e.path(), lib.join(e.file_name())).expect("copy");
        }
    }
    std::fs::write(
        lib.join("bump_map.frag"),
        "#version 150\nvoid main() { this is not GLSL }\n",
    )
    .expect("break bump_map");
    for s in ["texture", "bump_map"] {
        std::fs::copy(
            at_root().join(format!("effects/scenes/{s}.ron")),
            lib.join(format!("scenes/{s}.ron")),
        )
        .expect("copy scene");
    }
    let png = dir.path().join("frame.png");
    let (code, out, err) = effectc(&[
        "render",
        &lib.join("scenes/texture.ron").to_string_lossy(),
        "-o",
        &png.to_string_lossy(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("1 of 13 effects loaded: texture"), "{out}");
    let (code, _, err) = effectc(&[
        "render",
        "--strict",
        &lib.join("scenes/bump_map.ron").to_string_lossy(),
        "-o",
        &png.to_string_lossy(),
    ]);
    assert_eq!(code, 1);
    assert!(
        err.contains("object `cube`: effect") && err.contains("bump_map.ron` does not compile"),
        "{err}"
    );
    // Without --strict the object is left out and reported, the frame is still written, and
    // the exit code still says something failed.
    let (code, _, err) = effectc(&[
        "render",
        &lib.join("scenes/bump_map.ron").to_string_lossy(),
        "-o",
        &png.to_string_lossy(),
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(png.exists(), "the frame is written");
    assert!(
        err.contains("error: object `cube` left out: effect"),
        "{err}"
    );
}

#[test]
fn binding_a_gloss_map_selects_the_gloss_variant() {
    // No object of the gloss scene names a feature: the texture on unit 1 (declared with
    // feature GLOSS) selects that variant for the left sphere; the right one gets the other.
    if gpu().is_none() {
        return;
    }
    let dir = tempfile::tempdir().expect("temp dir");
    let png = dir.path().join("gloss.png");
    let (code, out, err) = effectc(&[
        "render",
        "effects/scenes/gloss_map.ron",
        "-o",
        &png.to_string_lossy(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("1 of 13 effects loaded: gloss_map[GLOSS], gloss_map"),
        "{out}"
    );
}

#[test]
fn a_broken_object_does_not_blank_the_scene() {
    if gpu().is_none() {
        return;
    }
    // Two crates; the second binds a cube map to a 2D unit. It is left out, the first is drawn.
    let body = textured_cube("0: Procedural(Grid(size: 8, cells: 2))", "").replace(
        "    )],\n)",
        "    ), (\n        name: \"broken\",\n        mesh: Cube(size: 1.0),\n        effect: \"EFFECTS/texture.ron\",\n        textures: { 0: Procedural(Sky(size: 8)) },\n        transform: (translation: (0.0, 1.5, 0.0)),\n    )],\n)",
    );
    let dir = tempfile::tempdir().expect("temp dir");
    let path = scene_file(dir.path(), &body);
    let png = dir.path().join("frame.png");
    let (code, _, err) = effectc(&[
        "render",
        &path.to_string_lossy(),
        "-o",
        &png.to_string_lossy(),
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("error: object `broken` left out: effect `texture`: unit 0"),
        "{err}"
    );
    let img = image::open(&png).expect("a frame").to_rgba8();
    let clear = img.get_pixel(0, 0);
    assert!(img.pixels().any(|p| p != clear), "the good crate is drawn");
}

#[test]
fn a_lost_device_is_a_typed_error_not_a_panic() {
    if gpu().is_none() {
        return;
    }
    // A device of its own, loaded with a scene, then destroyed (the one loss a test can cause):
    // rendering returns Error::DeviceLost, and loading another scene does too.
    let own = Gpu::new(Backend::Auto).expect("a second device");
    let path = at_root().join("effects/scenes/texture.ron");
    let mut scene =
        effectc_runtime::Scene::load(&own, &path, &scene::Options::default()).expect("scene");
    own.device.destroy();
    let e = scene
        .render(&own)
        .expect_err("rendering on a destroyed device fails");
    assert!(
        matches!(e, effectc_runtime::Error::DeviceLost { .. }),
        "{e}"
    );
    let e = effectc_runtime::Scene::load(&own, &path, &scene::Options::default())
        .err()
        .expect("loading on a destroyed device fails");
    assert!(
        matches!(e, effectc_runtime::Error::DeviceLost { .. }),
        "{e}"
    );
}
