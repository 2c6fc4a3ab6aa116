//! Accuracy: GPU frames against the CPU reference renderer, and the hard cases
//! (`*_stability_*`) that must stay numerically stable.

use effectc_runtime::{ColorFormat, Frame, Scene, reference, scene};

use crate::common::at_root;
use crate::render::{flip_frames, gpu};

/// The scenes the reference models, with the FLIP bound of the GPU frame against it
/// (mean, 99th percentile): about 1.5 times what lavapipe measured (in the comment), so that a
/// real regression fails while another rasterizer passes. The GPU filters with mip levels where
/// the reference integrates the footprint (6 × 6 samples), and tessellates what the reference
/// intersects exactly; each line says what dominates.
const AGREEMENT: &[(&str, f32, f32, &str)] = &[
    // measured 0.0131, 0.055
    (
        "skybox",
        0.02,
        0.1,
        "bilinear against supersampled texels at the labels' edges",
    ),
    // measured 0.0261, 0.241
    (
        "texture",
        0.04,
        0.35,
        "trilinear blur of the grid lines on the receding faces",
    ),
    // measured 0.0218, 0.252
    (
        "texgen_planar",
        0.035,
        0.35,
        "trilinear blur of the grid lines",
    ),
    // measured 0.0239, 0.331
    (
        "texgen_cylindrical",
        0.035,
        0.45,
        "48 flat segments against the true cylinder",
    ),
    // measured 0.0216, 0.274
    (
        "texgen_spherical",
        0.035,
        0.4,
        "the pole, where the GPU's derivatives pick a coarse level",
    ),
    // measured 0.0285, 0.232
    (
        "cube_envmap",
        0.045,
        0.35,
        "per-vertex reflection on a 24 × 12 sphere, the effect's own approximation",
    ),
    // measured 0.0246, 0.213
    (
        "cube_envmap_perpixel",
        0.04,
        0.3,
        "interpolated normals of a 24 × 12 sphere",
    ),
    // measured 0.0193, 0.277
    (
        "sphere_envmap",
        0.03,
        0.4,
        "the torus's tessellation and the sphere map's rim",
    ),
];

pub fn reference_frame(name: &str, samples: u32) -> Frame {
    let path = at_root().join(format!("effects/scenes/{name}.ron"));
    let file = scene::SceneFile::read(&path).expect("scene");
    reference::render(
        &file,
        &path,
        &reference::Options {
            samples,
            ..Default::default()
        },
    )
    .unwrap_or_else(|e| panic!("{name}: {e}"))
}

#[test]
fn gpu_frames_agree_with_the_reference() {
    let Some(gpu) = gpu() else { return };
    let mut failures = Vec::new();
    for (name, max_mean, max_p99, why) in AGREEMENT {
        let path = at_root().join(format!("effects/scenes/{name}.ron"));
        let frame = Scene::load(gpu, &path, &Default::default())
            .and_then(|mut s| s.render(gpu))
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let truth = reference_frame(name, 6);
        let (mean, p99) = flip_frames(&truth, &frame);
        eprintln!("{name}: GPU against reference: FLIP mean {mean:.4}, p99 {p99:.4}");
        if mean > *max_mean || p99 > *max_p99 {
            failures.push(format!("{name}: FLIP mean {mean:.4} (bound {max_mean}), p99 {p99:.4} (bound {max_p99}); the bound allows for {why}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Every component finite.
pub fn assert_finite(frame: &Frame, what: &str) {
    if let effectc_runtime::frame::Pixels::Rgba32F(p) = &frame.pixels {
        let bad = p.iter().filter(|v| !v.is_finite()).count();
        assert_eq!(bad, 0, "{what}: {bad} NaN or infinite components");
    }
}

/// RGBA32F frames without MSAA. Scenes built in test code name their temporary files by
/// absolute path, so these may read outside the scene's root.
pub fn float_options(width: u32, height: u32) -> scene::Options {
    scene::Options {
        width: Some(width),
        height: Some(height),
        format: ColorFormat::Float32,
        msaa: Some(1),
        allow_outside: true,
        ..Default::default()
    }
}

#[test]
fn effectc_accuracy_writes_the_csv_and_the_plot() {
    // The ladder's figures are measured, not asserted (they belong to the machine); this
    // checks the command's output.
    if gpu().is_none() {
        return;
    }
    let dir = tempfile::tempdir().expect("temp dir");
    let out = dir.path().to_string_lossy().into_owned();
    let (code, stdout, err) = crate::common::effectc(&[
        "accuracy",
        "effects/scenes/checker_horizon.ron",
        "-o",
        &out,
        "--frames",
        "2",
        "--samples",
        "2",
    ]);
    assert_eq!(code, 0, "{err}");
    let csv = std::fs::read_to_string(dir.path().join("accuracy.csv")).expect("accuracy.csv");
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some("setting,flip_mean,psnr_db,max_error,frame_ms,relative_time")
    );
    let settings: Vec<&str> = lines.filter_map(|l| l.split(',').next()).collect();
    for s in [
        "nearest",
        "linear",
        "nearest_mipmap_nearest",
        "linear_mipmap_nearest",
        "nearest_mipmap_linear",
        "linear_mipmap_linear",
        "aniso2",
        "aniso4",
        "aniso8",
        "aniso16",
        "perspective",
        "affine",
        "msaa1",
        "msaa4",
        "texture64",
        "texture256",
        "texture1024",
    ] {
        assert!(settings.contains(&s), "{s} missing from {settings:?}");
    }
    let svg = std::fs::read_to_string(dir.path().join("accuracy.svg")).expect("accuracy.svg");
    assert!(svg.starts_with("<svg") && svg.contains("Pareto frontier") && svg.contains("aniso16"));
    assert!(stdout.contains("on the Pareto frontier"), "{stdout}");
    // A scene the reference does not model is a clear error.
    let (code, _, err) = crate::common::effectc(&[
        "accuracy",
        "effects/scenes/bump_map.ron",
        "-o",
        &out,
        "--frames",
        "1",
    ]);
    assert_eq!(code, 1);
    assert!(
        err.contains("object `cube`: the reference renderer does not model effect `bump_map`"),
        "{err}"
    );
}

#[test]
fn the_env_map_ladder_offers_vertex_fragment_cube_and_sphere() {
    let names = |scene: &str| -> Vec<String> {
        let file = scene::SceneFile::read(&at_root().join(format!("effects/scenes/{scene}.ron")))
            .expect("scene");
        effectc_runtime::accuracy::settings(&file)
            .into_iter()
            .map(|s| s.name)
            .collect()
    };
    let per_vertex = names("cube_envmap");
    let per_fragment = names("cube_envmap_perpixel");
    for s in ["per_vertex", "per_fragment"] {
        assert!(
            per_vertex.iter().any(|n| n == s),
            "{s} missing from {per_vertex:?}"
        );
        assert!(
            per_fragment.iter().any(|n| n == s),
            "{s} missing from {per_fragment:?}"
        );
    }
    for s in ["cube", "sphere", "msaa4"] {
        assert!(
            per_fragment.iter().any(|n| n == s),
            "{s} missing from {per_fragment:?}"
        );
    }
    // The checker plane has no environment map: no such settings.
    assert!(!names("checker_horizon").iter().any(|n| n == "sphere"));
}

#[test]
fn affine_interpolation_qualifies_float_varyings_only() {
    use effectc_compiler::Stage;
    let vert = "struct VertexOutput {\n    @location(0) uv: vec2<f32>,\n    @location(1) @interpolate(flat) id: u32,\n    @builtin(position) gl_Position: vec4<f32>,\n}\n@vertex \nfn main(@location(0) position: vec3<f32>) -> VertexOutput {\n";
    let out = effectc_runtime::accuracy::affine_wgsl(Stage::Vertex, vert);
    assert!(
        out.contains("@location(0) @interpolate(linear) uv: vec2<f32>"),
        "{out}"
    );
    assert!(
        out.contains("@location(1) @interpolate(flat) id: u32"),
        "{out}"
    );
    assert!(
        out.contains("fn main(@location(0) position: vec3<f32>)"),
        "vertex inputs stay: {out}"
    );
    let frag = "fn main(@location(0) uv: vec2<f32>) -> FragmentOutput {\n";
    let out = effectc_runtime::accuracy::affine_wgsl(Stage::Fragment, frag);
    assert!(
        out.contains("fn main(@location(0) @interpolate(linear) uv: vec2<f32>) -> FragmentOutput"),
        "{out}"
    );
}
