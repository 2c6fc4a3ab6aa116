//! Scenes exported as WebGPU pages (`effectc web`) render in headless Chromium as the runtime
//! renders them with wgpu: every demo scene's export is opened by `tests/browser/scenes.mjs`,
//! its frame read back from the page and compared with the wgpu frame of the same scene with
//! FLIP; then the page's camera is orbited (which fills the view-dependent uniforms again, in
//! JavaScript) and compared with the runtime's frame from the same orbited camera.
//!
//! Without node, Chromium or an adapter the test skips (fails in CI), as the browser test does.

use std::path::Path;

use effectc_runtime::scene::{self, Camera};
use effectc_runtime::{Frame, Pixels, Scene};
use glam::Vec3;

use crate::browser::{missing_tool, unavailable};
use crate::common::{at_root, effectc};

const SCRIPT: &str = "tests/browser/scenes.mjs";
/// The orbit the page is given (radians about the camera's up vector, then about its right).
const ORBIT: (f32, f32) = (-0.25, 0.1);

/// The scenes exported, by name, with their files: every demo scene (those with rendered
/// textures as `passes/NAME`: the runtime draws their textures and the export carries them), and
/// the scenes of tests/web, which read every view-dependent semantic the page fills again.
fn scenes() -> Vec<(String, String)> {
    let in_dir = |dir: &str, prefix: &str| -> Vec<(String, String)> {
        let mut found: Vec<(String, String)> = std::fs::read_dir(at_root().join(dir))
            .expect("a scenes folder")
            .filter_map(|e| e.ok())
            .filter_map(|e| {
                let n = e.file_name().to_string_lossy().into_owned();
                let scene = n.strip_suffix(".ron")?;
                (dir != "tests/web" || scene.ends_with("_scene"))
                    .then(|| (format!("{prefix}{scene}"), format!("{dir}/{n}")))
            })
            .collect();
        found.sort();
        found
    };
    let mut all = in_dir("effects/scenes", "");
    all.extend(in_dir("effects/scenes/passes", "passes/"));
    all.extend(in_dir("tests/web", ""));
    all
}

/// FLIP bounds (mean, 99th percentile) of a page's frame against the wgpu frame, about 1.5 times
/// what was measured (SwiftShader in Chromium 156 against lavapipe, Mesa 22.3; both frames, the
/// first and the orbited, in parentheses). Both rasterize by the same rules; they differ in
/// texture-filter precision and in the mip levels their 2×2-quad derivatives pick, so the
/// error sits where textures are minified hard and along edges.
fn bounds(scene: &str) -> (f32, f32) {
    match scene {
        // (0.102 / 0.907, 0.014 / 0.168) The ground's texture coordinates run to 200:
        // SwiftShader filters them with too few fractional bits, so the near squares' edges
        // come out sharp where lavapipe blends them over three pixels (with the object's
        // `reduce_texcoords: true` the page blurs them as wgpu does). The p99 bound is no
        // bound here; the mean still catches a wrong texture or a wrong view.
        "checker_horizon" => (0.15, 1.0),
        // (0.020 / 0.055, 0.019 / 0.051) A reflection of the sky's minified checkered ground.
        "showcase" => (0.03, 0.08),
        // (0.013 / 0.049, 0.013 / 0.050) Cube maps: the faces' minified checkers and labels.
        "skybox" | "cube_envmap" | "cube_envmap_perpixel" => (0.02, 0.075),
        // (0.010 / 0.033, 0.016 / 0.059) A wall at a grazing angle: every level of the chain.
        "steep_wall" => (0.025, 0.09),
        // (0.0116 / 0.206, 0.0100 / 0.170 since frames store the shaders' output: the dark
        // ground's fine lines are further apart in stored values than they were encoded as
        // sRGB) The tiled detail map's fine lines, minified.
        "multitexture" => (0.015, 0.25),
        // (0.011–0.016 / 0.031–0.130; the shadowed scenes 0.006 / 0.031) Rendered textures: drawn
        // by the runtime (lavapipe) for the page, then sampled by SwiftShader; a dynamic map's
        // reflection and a view's minified screen carry both rasterizers' edges.
        s if s.starts_with("passes/") => (0.025, 0.2),
        // (at most 0.0076 / 0.051) Textured objects under ordinary minification; lighting.
        _ => (0.012, 0.075),
    }
}

/// `camera` turned as the page's `Player.orbit(yaw, pitch)` turns it.
fn orbited(camera: &Camera, yaw: f32, pitch: f32) -> Camera {
    let rotate = |v: Vec3, axis: Vec3, angle: f32| {
        let (s, c) = angle.sin_cos();
        v * c + axis.cross(v) * s + axis * axis.dot(v) * (1.0 - c)
    };
    let position = Vec3::from(camera.position);
    let target = match camera.direction {
        Some(d) => position + Vec3::from(d).normalize_or(Vec3::NEG_Z) * 5.0,
        None => Vec3::from(camera.target),
    };
    let up = Vec3::from(camera.up).normalize_or(Vec3::Y);
    let mut offset = rotate(position - target, up, -yaw);
    let right = offset.cross(up).normalize_or(Vec3::X);
    let pitched = rotate(offset, right, pitch);
    if pitched.normalize_or_zero().dot(up).abs() < 0.99 {
        offset = pitched;
    }
    Camera {
        position: (target + offset).into(),
        target: target.into(),
        direction: None,
        ..*camera
    }
}

fn page_frame(path: &Path, width: u32, height: u32) -> Option<Frame> {
    let rgba = std::fs::read(path).ok()?;
    (rgba.len() == (width * height * 4) as usize).then_some(Frame {
        width,
        height,
        pixels: Pixels::Rgba8(rgba),
        srgb: false,
        gpu_ms: None,
    })
}

#[test]
fn every_demo_scene_renders_in_chromium_as_with_wgpu() {
    at_root();
    if let Some(what) = missing_tool() {
        unavailable(&what);
        return;
    }
    let Some(gpu) = crate::render::gpu() else {
        return;
    };
    let dir = tempfile::tempdir().expect("temp dir");
    let scenes = scenes();
    let names: Vec<&String> = scenes.iter().map(|(n, _)| n).collect();
    for (name, scene) in &scenes {
        let out = dir.path().join(name).to_string_lossy().into_owned();
        let (code, stdout, stderr) = effectc(&["web", scene, "-o", &out]);
        assert_eq!(code, 0, "effectc web {scene}: {stderr}");
        assert!(stdout.contains("draws"), "{stdout}");
        let wrong = crate::common::not_self_contained(Path::new(&out));
        assert!(wrong.is_empty(), "{}", wrong.join("\n"));
    }
    let orbit = format!("{},{}", ORBIT.0, ORBIT.1);
    let mut args: Vec<&std::ffi::OsStr> =
        vec!["--orbit".as_ref(), orbit.as_ref(), dir.path().as_os_str()];
    args.extend(names.iter().map(|n| std::ffi::OsStr::new(n.as_str())));
    let Some(result) = crate::browser::run_script(SCRIPT, &args) else {
        return;
    };
    let pages = result["scenes"].as_array().cloned().unwrap_or_default();
    assert_eq!(pages.len(), names.len(), "{result}");

    let mut failures = Vec::new();
    let bare = &result["withoutWebgpu"];
    if bare["state"] != "error"
        || !bare["message"]
            .as_str()
            .is_some_and(|m| m.contains("no WebGPU"))
    {
        failures.push(format!("a page without WebGPU says: {bare}"));
    }
    let mut measured = Vec::new();
    for ((name, scene), page) in scenes.iter().zip(&pages) {
        if page["state"] != "ready" {
            failures.push(format!(
                "{name}: the page says {}: {}",
                page["state"], page["message"]
            ));
            continue;
        }
        let path = at_root().join(scene);
        let mut native = Scene::load(gpu, &path, &scene::Options::default())
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let first = native.render(gpu).unwrap_or_else(|e| panic!("{name}: {e}"));
        let camera = orbited(&native.file.camera, ORBIT.0, ORBIT.1);
        native.set_camera(camera);
        let turned = native.render(gpu).unwrap_or_else(|e| panic!("{name}: {e}"));
        // The orbit must show the scene from elsewhere, not the clear colour nor the same view.
        let moved = first
            .to_rgba8()
            .chunks_exact(4)
            .zip(turned.to_rgba8().chunks_exact(4))
            .filter(|(a, b)| a != b)
            .count();
        let total = (first.width * first.height) as usize;
        let c = native.file.clear;
        let encode = |v: f32| {
            if native.file.output.srgb {
                effectc_runtime::texture::linear_to_srgb(v)
            } else {
                v
            }
        };
        let clear = [c.0, c.1, c.2].map(|v| (encode(v) * 255.0).round() as u8);
        let scene_pixels = turned
            .to_rgba8()
            .chunks_exact(4)
            .filter(|p| p[..3].iter().zip(clear).any(|(a, b)| a.abs_diff(b) > 2))
            .count();
        if moved * 20 < total || scene_pixels * 20 < total {
            failures.push(format!(
                "{name}: the orbit changes {moved} of {total} pixels and shows the scene in {scene_pixels}"
            ));
        }
        let (max_mean, max_p99) = bounds(name);
        for (what, file, wgpu) in [
            ("frame", "frame.rgba", &first),
            ("orbited", "orbited.rgba", &turned),
        ] {
            let Some(browser) =
                page_frame(&dir.path().join(name).join(file), wgpu.width, wgpu.height)
            else {
                failures.push(format!(
                    "{name}: no {what} of {}×{} from the page",
                    wgpu.width, wgpu.height
                ));
                continue;
            };
            let (mean, p99) = crate::render::flip_frames(wgpu, &browser);
            measured.push(format!(
                "{name} {what}: FLIP mean {mean:.4}, p99 {p99:.3}, load {} ms",
                page["loadMs"]
            ));
            if mean > max_mean || p99 > max_p99 {
                failures.push(format!(
                    "{name} {what}: FLIP mean {mean:.4} (bound {max_mean}), p99 {p99:.3} (bound {max_p99})"
                ));
            }
        }
    }
    eprintln!(
        "web: Chromium ({} {}) against wgpu:\n  {}",
        result["adapter"]["vendor"],
        result["adapter"]["architecture"],
        measured.join("\n  ")
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Without its rendered textures (what a GPU draws for `effectc web`, and what the playground in
/// a browser has not), a scene with passes is refused with a message that says why.
#[test]
fn a_scene_with_passes_needs_its_rendered_textures() {
    at_root();
    let path = Path::new("effects/scenes/passes/mirror_balls.ron");
    let e = effectc_runtime::web::export(path, &Default::default())
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(e.contains("only a GPU draws"), "{e}");
}
