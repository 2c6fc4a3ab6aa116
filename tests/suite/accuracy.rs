//! Accuracy: GPU frames against the CPU reference renderer, and the hard cases
//! (`*_stability_*`) that must stay numerically stable.

use effectc_runtime::{ColorFormat, Frame, Scene, Via, reference, scene};

use crate::common::at_root;
use crate::render::{flip_frames, gpu};

/// Every demo scene (the rendered textures' too: mirrors, shadow maps and light maps traced),
/// with the FLIP bound of its GPU frame, one sample per pixel, against the reference
/// (mean, 99th percentile): about 1.5 times what lavapipe measured (in the comment), so that a
/// real regression fails while another rasterizer passes. Both trace the same triangles; at one
/// sample per pixel what is left is the scene's own filtering, mip levels chosen isotropically
/// where the reference integrates the footprint (8 × 8 jittered samples), so each line says
/// what dominates. Supersampled, every frame must agree within [`SUPERSAMPLED_MEAN`].
const AGREEMENT: &[(&str, f32, f32, &str)] = &[
    // measured 0.0068, 0.084
    (
        "skybox",
        0.02,
        0.1,
        "bilinear against supersampled texels at the labels' edges",
    ),
    // measured 0.0259, 0.236
    (
        "texture",
        0.04,
        0.35,
        "trilinear blur of the grid lines on the receding faces",
    ),
    // measured 0.0216, 0.253
    (
        "texgen_planar",
        0.035,
        0.35,
        "trilinear blur of the grid lines",
    ),
    // measured 0.0231, 0.372
    (
        "texgen_cylindrical",
        0.035,
        0.45,
        "48 flat segments: the cylinder's texture minified towards its silhouette",
    ),
    // measured 0.0188, 0.263
    (
        "texgen_spherical",
        0.03,
        0.35,
        "the pole, where the GPU's derivatives pick a coarse level",
    ),
    // measured 0.0097, 0.126
    (
        "cube_envmap",
        0.025,
        0.2,
        "the sky's horizon band, minified in the ball's reflection",
    ),
    // measured 0.0098, 0.126
    (
        "cube_envmap_perpixel",
        0.025,
        0.2,
        "the sky's horizon band, minified in the ball's reflection",
    ),
    // measured 0.0184, 0.320
    (
        "sphere_envmap",
        0.03,
        0.4,
        "the torus's tessellation and the sphere map's rim",
    ),
    // measured 0.0066, 0.109
    (
        "bump_map",
        0.015,
        0.2,
        "the height map's central differences read at the mip level the GPU picks, against the base level",
    ),
    // measured 0.0127, 0.173
    (
        "multitexture",
        0.02,
        0.2,
        "the tiled detail map, trilinear with 4× anisotropy on the GPU, against supersampling",
    ),
    // measured 0.0107, 0.185
    (
        "multitexture_light",
        0.022,
        0.28,
        "the twilight band's smoothstep of the lighting on the sphere's interpolated normals",
    ),
    // measured 0.0019, 0.025
    (
        "gloss_map",
        0.01,
        0.08,
        "Blinn-Phong on the spheres' interpolated normals, and the gloss map's bumps under the highlight",
    ),
    // measured 0.0198, 0.097
    (
        "showcase",
        0.04,
        0.15,
        "every effect at once and small on screen: trilinear blur and the tessellated shapes' silhouettes",
    ),
    // measured 0.0245, 0.367
    (
        "checker_horizon",
        0.03,
        0.45,
        "isotropic trilinear filtering of the checker towards the horizon (the ladder's minification case)",
    ),
    // measured 0.0805, 0.629
    (
        "steep_wall",
        0.11,
        0.75,
        "isotropic trilinear blur of the grid at a grazing angle (the ladder's anisotropy case: aniso16 halves it)",
    ),
    // measured 0.0327, 0.328
    (
        "texgen_seam",
        0.05,
        0.45,
        "trilinear blur of the grid on both spheres; the broken sphere's seam streak is in the reference too (texgen is per vertex)",
    ),
    // measured 0.0151, 0.254
    (
        "passes/mirror_balls",
        0.035,
        0.35,
        "the maps seen from each ball's centre where the reference reflects from the surface point (the neighbour's parallax), and 48 × 24 spheres",
    ),
    // measured 0.0178, 0.253
    (
        "passes/mirror_balls_moving",
        0.035,
        0.35,
        "the same parallax, with the cube between the balls",
    ),
    // measured 0.0235, 0.268
    (
        "passes/unseen_map",
        0.045,
        0.35,
        "the ground's checker minified to the horizon, and the map's parallax",
    ),
    // measured 0.0153, 0.177
    (
        "passes/shadowed_plane",
        0.02,
        0.25,
        "the shadow map's PCF edge, a texel wide, against the shadow ray's hard one",
    ),
    // measured 0.0237, 0.347
    (
        "passes/shadowed_gloss",
        0.03,
        0.4,
        "PCF edges, and the gloss map's bumps under the highlight",
    ),
    // measured 0.0109, 0.180
    (
        "passes/monitor",
        0.03,
        0.25,
        "the view's 128² texture, mipmapped on the GPU, against the reference's own render of the view",
    ),
    // measured 0.0765, 0.348
    (
        "passes/light_room",
        0.115,
        0.45,
        "the walls' and the floor's repeated grid and checker lines at grazing angles, trilinear against supersampled (the baked light itself agrees within 6 levels in every 16 × 16 block: light_maps_and_shadows_hold_the_references_light)",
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

/// The scenes whose ground truth needs more than the defaults: (scene, supersampling of the GPU
/// frame, the reference's N). At a grazing angle one pixel covers hundreds of texels along the
/// wall, so both need more samples to converge.
const DENSER: &[(&str, u32, u32)] = &[("steep_wall", 8, 16), ("passes/light_room", 8, 12)];

#[test]
fn gpu_frames_agree_with_the_reference() {
    let Some(gpu) = gpu() else { return };
    let mut failures = Vec::new();
    for (name, max_mean, max_p99, why) in AGREEMENT {
        let (k, n) = DENSER
            .iter()
            .find(|d| d.0 == *name)
            .map_or((4, 8), |d| (d.1, d.2));
        let path = at_root().join(format!("effects/scenes/{name}.ron"));
        let file = scene::SceneFile::read(&path).expect("scene");
        let render = |k: u32| {
            let options = scene::Options {
                width: Some(file.output.width * k),
                height: Some(file.output.height * k),
                ..Default::default()
            };
            Scene::load(gpu, &path, &options)
                .and_then(|mut s| s.render(gpu))
                .and_then(|f| f.reduce(k))
                .unwrap_or_else(|e| panic!("{name}: {e}"))
        };
        let truth = reference_frame(name, n);
        // One sample per pixel, the scene's own samplers: what the ladder's figures start from.
        let (mean, p99) = flip_frames(&truth, &render(1));
        // Supersampled, the filters' own error is gone: what is left is the effect's mathematics.
        let (ss_mean, ss_p99) = flip_frames(&truth, &render(k));
        eprintln!(
            "{name}: GPU against reference: FLIP mean {mean:.4}, p99 {p99:.4}; {k}×{k} supersampled: mean {ss_mean:.4}, p99 {ss_p99:.4}"
        );
        if mean > *max_mean || p99 > *max_p99 {
            failures.push(format!("{name}: FLIP mean {mean:.4} (bound {max_mean}), p99 {p99:.4} (bound {max_p99}); the bound allows for {why}"));
        }
        if ss_mean > SUPERSAMPLED_MEAN {
            failures.push(format!(
                "{name}: {k}×{k} supersampled, FLIP mean {ss_mean:.4} (bound {SUPERSAMPLED_MEAN})"
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Every GPU frame, supersampled, agrees with the reference at least this well.
const SUPERSAMPLED_MEAN: f32 = 0.02;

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
        "lod_max0",
        "lod_min1",
        "lod_max2",
    ] {
        assert!(settings.contains(&s), "{s} missing from {settings:?}");
    }
    let svg = std::fs::read_to_string(dir.path().join("accuracy.svg")).expect("accuracy.svg");
    assert!(svg.starts_with("<svg") && svg.contains("Pareto frontier") && svg.contains("aniso16"));
    assert!(stdout.contains("on the Pareto frontier"), "{stdout}");
    // Whether this adapter separates the anisotropy levels is reported (lavapipe: one frame).
    let aniso = stdout
        .lines()
        .find(|l| l.starts_with("anisotropy: 4 levels, "))
        .unwrap_or_else(|| panic!("no anisotropy report in:\n{stdout}"));
    let distinct: usize = aniso
        .trim_start_matches("anisotropy: 4 levels, ")
        .split(' ')
        .next()
        .and_then(|n| n.parse().ok())
        .unwrap_or(0);
    assert!((1..=4).contains(&distinct), "{aniso}");
    // The recommendation, printed and in the summary beside the CSV.
    let recommended = stdout
        .lines()
        .find(|l| l.starts_with("recommended: "))
        .unwrap_or_else(|| panic!("no recommendation in:\n{stdout}"));
    let summary = std::fs::read_to_string(dir.path().join("summary.txt")).expect("summary.txt");
    assert!(
        summary.contains("Pareto frontier") && summary.contains(recommended),
        "{summary}"
    );
    // A scene the ladder's reference does not model is a clear error: bump mapping on the
    // ideal sphere, whose tangents the reference does not have exactly (`render --reference`
    // draws it on the mesh's triangles, with the mesh's tangents).
    let scene = dir.path().join("bumpy_ball.ron");
    let text = std::fs::read_to_string(at_root().join("effects/scenes/bump_map.ron"))
        .expect("scene")
        .replace(
            "Cube(size: 1.6)",
            "Sphere(radius: 0.8, segments: 32, rings: 16)",
        )
        .replace(
            "\"../bump_map.ron\"",
            &format!(
                "{:?}",
                at_root().join("effects/bump_map.ron").display().to_string()
            ),
        );
    std::fs::write(&scene, text).expect("write");
    let (code, _, err) = crate::common::effectc(&[
        "accuracy",
        &scene.display().to_string(),
        "-o",
        &out,
        "--frames",
        "1",
        "--allow-outside",
    ]);
    assert_eq!(code, 1);
    assert!(
        err.contains(
            "object `cube`: with ideal shapes the reference models `bump_map` on cubes and planes only"
        ),
        "{err}"
    );
}

/// The names of the ladder's settings for a demo scene.
fn names(scene: &str) -> Vec<String> {
    let file = scene::SceneFile::read(&at_root().join(format!("effects/scenes/{scene}.ron")))
        .expect("scene");
    effectc_runtime::accuracy::settings(&file)
        .into_iter()
        .map(|s| s.name)
        .collect()
}

#[test]
fn the_ladder_offers_texgen_per_vertex_and_per_fragment_and_texture_size_by_distance() {
    for scene in ["texgen_cylindrical", "texgen_spherical"] {
        let n = names(scene);
        for s in ["texgen_per_vertex", "texgen_per_fragment"] {
            assert!(n.iter().any(|x| x == s), "{scene}: {n:?}");
        }
    }
    // Planar texgen is linear: per vertex is exact, and there is no rung.
    assert!(
        !names("texgen_planar")
            .iter()
            .any(|x| x.starts_with("texgen_per"))
    );
    let t = names("texture");
    for s in [
        "texture64",
        "texture1024",
        "texture64_far2",
        "texture256_far4",
        "texture1024_far4",
    ] {
        assert!(t.iter().any(|x| x == s), "{t:?}");
    }
    // Per fragment, the spherical mapping has no per-vertex interpolation error: it agrees with
    // the ideal better (lavapipe: FLIP 0.0195 against 0.0217 per vertex).
    let Some(gpu) = gpu() else { return };
    let path = at_root().join("effects/scenes/texgen_spherical.ron");
    let file = scene::SceneFile::read(&path).expect("scene");
    let truth = reference::render(
        &file,
        &path,
        &reference::Options {
            ideal_shapes: true,
            ..Default::default()
        },
    )
    .expect("reference");
    let settings = effectc_runtime::accuracy::settings(&file);
    let flip = |name: &str| {
        let s = settings.iter().find(|s| s.name == name).expect(name);
        let frame = Scene::from_file(gpu, s.file.clone(), &path, &s.options)
            .and_then(|mut sc| sc.render(gpu))
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        flip_frames(&truth, &frame).0
    };
    let (vertex, fragment) = (flip("texgen_per_vertex"), flip("texgen_per_fragment"));
    eprintln!("texgen_spherical: per vertex {vertex:.4}, per fragment {fragment:.4}");
    assert!(
        fragment < vertex,
        "per vertex {vertex}, per fragment {fragment}"
    );
}

#[test]
fn the_env_map_ladder_offers_vertex_fragment_cube_and_sphere() {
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

/// Each location varying of the module's `stage` entry point (the vertex stage's outputs, the
/// fragment stage's inputs), as (whether it is a float, its interpolation).
fn varyings(
    module: &naga::Module,
    stage: naga::ShaderStage,
) -> Vec<(bool, Option<naga::Interpolation>)> {
    use naga::{Binding, ScalarKind, TypeInner};
    let ep = module
        .entry_points
        .iter()
        .find(|e| e.stage == stage)
        .expect("an entry point of the stage");
    let bound: Vec<(Option<&Binding>, naga::Handle<naga::Type>)> = match stage {
        naga::ShaderStage::Vertex => ep
            .function
            .result
            .iter()
            .map(|r| (r.binding.as_ref(), r.ty))
            .collect(),
        _ => ep
            .function
            .arguments
            .iter()
            .map(|a| (a.binding.as_ref(), a.ty))
            .collect(),
    };
    let mut out = Vec::new();
    let mut push = |b: Option<&Binding>, ty: naga::Handle<naga::Type>| {
        if let Some(Binding::Location { interpolation, .. }) = b {
            let float = matches!(
                module.types[ty].inner,
                TypeInner::Scalar(s) | TypeInner::Vector { scalar: s, .. } if s.kind == ScalarKind::Float
            );
            out.push((float, *interpolation));
        }
    };
    for (b, ty) in bound {
        match &module.types[ty].inner {
            TypeInner::Struct { members, .. } => {
                for m in members {
                    push(m.binding.as_ref(), m.ty);
                }
            }
            _ => push(b, ty),
        }
    }
    out
}

/// An effect with a float, a vector and a flat integer varying, in a folder of its own.
fn varying_effect() -> tempfile::TempDir {
    at_root();
    let dir = tempfile::tempdir().expect("temp dir");
    let files = [
        (
            "varyings.vert",
            "#version 150\nin vec3 position;\nin vec2 texcoord;\nuniform mat4 viewProjection;\nout vec2 uv;\nout float height;\nflat out int id;\nvoid main() {\n    uv = texcoord;\n    height = position.z;\n    id = 3;\n    gl_Position = viewProjection * vec4(position, 1.0);\n}\n",
        ),
        (
            "varyings.frag",
            "#version 150\nin vec2 uv;\nin float height;\nflat in int id;\nout vec4 color;\nvoid main() {\n    color = vec4(uv, height, float(id));\n}\n",
        ),
        (
            "varyings.ron",
            r#"Effect(
    name: "varyings",
    vertex: File("varyings.vert"),
    fragment: File("varyings.frag"),
    uniforms: { "viewProjection": (semantic: WorldToClip) },
    attributes: { "position": Position, "texcoord": TexCoord },
)"#,
        ),
    ];
    for (name, text) in files {
        std::fs::write(dir.path().join(name), text).expect("write");
    }
    dir
}

/// The affine rung's effects are compiled with `affine_varyings`: on naga's IR, before WGSL and
/// SPIR-V are written, so both forms interpolate the float varyings linearly.
#[test]
fn affine_interpolation_qualifies_float_varyings_only() {
    let dir = varying_effect();
    let compile = |affine_varyings| {
        effectc_runtime::Effect::compile_with_options(
            &dir.path().join("varyings.ron"),
            &effectc_compiler::Options {
                affine_varyings,
                ..Default::default()
            },
        )
        .unwrap_or_else(|e| panic!("{e}"))
    };
    let affine = compile(true);
    assert_eq!(affine.shaders.len(), 2);
    for s in &affine.shaders {
        let stage = s.stage.naga();
        let wgsl = naga::front::wgsl::parse_str(&s.wgsl).expect("the WGSL parses");
        let bytes: Vec<u8> = s.spirv.iter().flat_map(|w| w.to_le_bytes()).collect();
        let spirv = naga::front::spv::parse_u8_slice(&bytes, &Default::default())
            .expect("the SPIR-V parses");
        for (form, module) in [("WGSL", &wgsl), ("SPIR-V", &spirv)] {
            let v = varyings(module, stage);
            assert_eq!(v.len(), 3, "{form} {stage:?}: {v:?}\n{}", s.wgsl);
            for (float, interpolation) in v {
                let want = if float {
                    naga::Interpolation::Linear
                } else {
                    naga::Interpolation::Flat
                };
                assert_eq!(interpolation, Some(want), "{form} {stage:?}\n{}", s.wgsl);
            }
        }
        assert!(s.wgsl.contains("@interpolate(linear)"), "{}", s.wgsl);
        assert!(s.wgsl.contains("@interpolate(flat)"), "{}", s.wgsl);
        if stage == naga::ShaderStage::Vertex {
            // Vertex inputs are attributes, not varyings: they stay.
            let ep = &wgsl.entry_points[0];
            assert!(
                ep.function.arguments.iter().all(|a| !matches!(
                    a.binding,
                    Some(naga::Binding::Location {
                        interpolation: Some(naga::Interpolation::Linear),
                        ..
                    })
                )),
                "{}",
                s.wgsl
            );
        }
    }
    // Without the option the varyings stay perspective-correct.
    for s in &compile(false).shaders {
        assert!(!s.wgsl.contains("@interpolate(linear)"), "{}", s.wgsl);
    }
}

/// The SPIR-V is affine too, the varyings being changed on the IR: the affine rung renders the
/// same frame via WGSL and via SPIR-V, and not the perspective-correct one.
#[test]
fn affine_frames_via_wgsl_and_spirv_are_identical() {
    let Some(gpu) = gpu() else { return };
    let path = at_root().join("effects/scenes/checker_horizon.ron");
    let frame = |via, affine| {
        let options = scene::Options {
            via,
            affine,
            width: Some(128),
            height: Some(128),
            ..Default::default()
        };
        let mut s = Scene::load(gpu, &path, &options).unwrap_or_else(|e| panic!("{e}"));
        s.render(gpu).unwrap_or_else(|e| panic!("{e}")).to_rgba8()
    };
    let differing = |a: &[u8], b: &[u8]| a.iter().zip(b).filter(|(x, y)| x != y).count();
    let wgsl = frame(Via::Wgsl, true);
    assert_eq!(
        differing(&wgsl, &frame(Via::Spirv, true)),
        0,
        "bytes differ between the affine frames via WGSL and via SPIR-V"
    );
    assert!(
        differing(&wgsl, &frame(Via::Wgsl, false)) > 0,
        "the affine frame is the perspective frame"
    );
}

/// A compiled bundle cannot be recompiled with affine varyings: the affine rung says so rather
/// than measuring the perspective-correct shaders under the affine name.
#[test]
fn an_affine_scene_refuses_a_precompiled_bundle() {
    let dir = varying_effect();
    let out = dir.path().join("out");
    let (code, _, err) = crate::common::effectc(&[
        "compile",
        &dir.path().join("varyings.ron").to_string_lossy(),
        "-o",
        &out.to_string_lossy(),
    ]);
    assert_eq!(code, 0, "{err}");
    let bundle = out.join("varyings.bundle.ron");
    let options = effectc_compiler::Options {
        affine_varyings: true,
        ..Default::default()
    };
    match effectc_runtime::Effect::open_with_options(&bundle, &options) {
        Err(effectc_runtime::Error::Precompiled { path, .. }) => assert_eq!(path, bundle),
        Err(e) => panic!("another error: {e}"),
        Ok(_) => panic!("a bundle was loaded in affine mode"),
    }
    let plain = effectc_compiler::Options::default();
    effectc_runtime::Effect::open_with_options(&bundle, &plain).unwrap_or_else(|e| panic!("{e}"));
    let Some(gpu) = gpu() else { return };
    std::fs::write(
        dir.path().join("scene.ron"),
        r#"Scene(
    output: (width: 16, height: 16),
    camera: (position: (0.0, 0.0, 3.0)),
    objects: [(name: "plane", mesh: Plane(size: 1.0, repeat: 1.0), effect: "out/varyings.bundle.ron")],
)"#,
    )
    .expect("write");
    let affine = scene::Options {
        affine: true,
        ..Default::default()
    };
    let err = match Scene::load(gpu, &dir.path().join("scene.ron"), &affine) {
        Err(e) => e.to_string(),
        Ok(_) => panic!("an affine scene loaded a bundle"),
    };
    assert!(
        err.contains("object `plane`")
            && err
                .contains("is a precompiled bundle and cannot be recompiled with affine varyings"),
        "{err}"
    );
}

/// The light a light map bakes and a shadow map leaves is the light the reference traces:
/// averaged over 16 × 16 pixel blocks, where texture filtering's differences cancel, the GPU
/// frame and the reference agree to within 8 levels (lavapipe: 5.4 for the room, 4.3 for the
/// shadowed ground). A light map baked upside down, a wrong ambient or a shadow falling the
/// wrong way moves whole blocks by tens of levels.
#[test]
fn light_maps_and_shadows_hold_the_references_light() {
    let Some(gpu) = gpu() else { return };
    for name in ["passes/light_room", "passes/shadowed_gloss"] {
        let path = at_root().join(format!("effects/scenes/{name}.ron"));
        let frame = Scene::load(gpu, &path, &Default::default())
            .and_then(|mut s| s.render(gpu))
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let truth = reference_frame(name, 4);
        let (a, b) = (frame.to_rgba8(), truth.to_rgba8());
        let w = frame.width as usize;
        let mut worst = 0.0f64;
        for by in (0..frame.height as usize).step_by(16) {
            for bx in (0..w).step_by(16) {
                for c in 0..3 {
                    let sum = |p: &[u8]| -> f64 {
                        let mut s = 0.0;
                        for y in by..(by + 16).min(frame.height as usize) {
                            for x in bx..(bx + 16).min(w) {
                                s += f64::from(p[(y * w + x) * 4 + c]);
                            }
                        }
                        s / 256.0
                    };
                    worst = worst.max((sum(&a) - sum(&b)).abs());
                }
            }
        }
        assert!(
            worst <= 8.0,
            "{name}: a 16 × 16 block differs by {worst:.1} levels"
        );
    }
}

#[test]
fn the_ladder_offers_the_rendered_textures_settings() {
    let mirrors = names("passes/mirror_balls");
    for s in [
        "static", "dynamic", "cube64", "cube256", "cube1024", "depth0", "depth1", "depth2",
        "depth3",
    ] {
        assert!(
            mirrors.iter().any(|n| n == s),
            "{s} missing from {mirrors:?}"
        );
    }
    // A dynamic cube map has no sphere-map form.
    assert!(!mirrors.iter().any(|n| n == "sphere"), "{mirrors:?}");
    let shadows = names("passes/shadowed_gloss");
    for s in ["shadow256", "shadow2048", "bias0", "bias0.0015", "bias0.02"] {
        assert!(
            shadows.iter().any(|n| n == s),
            "{s} missing from {shadows:?}"
        );
    }
    let room = names("passes/light_room");
    for s in ["lightmap16", "lightmap256"] {
        assert!(room.iter().any(|n| n == s), "{s} missing from {room:?}");
    }
    // Scenes without rendered textures get none of them.
    assert!(
        !names("texture")
            .iter()
            .any(|n| n.starts_with("depth") || n == "static")
    );
}

/// What the rendered textures' settings show, measured: a bounce buys the neighbour's own
/// reflection (depth 1 against depth 0, both against reflections traced 8 deep), and a shadow
/// map without a depth bias shadows itself (acne).
#[test]
fn a_bounce_buys_accuracy_and_no_bias_shows_acne() {
    let Some(gpu) = gpu() else { return };
    let options = effectc_runtime::accuracy::Options {
        frames: 1,
        samples: 2,
        allow_outside: false,
    };
    let row = |rows: &[effectc_runtime::accuracy::Row], name: &str| {
        rows.iter()
            .find(|r| r.setting == name)
            .unwrap_or_else(|| panic!("no {name}"))
            .clone()
    };
    let path = at_root().join("effects/scenes/passes/mirror_balls.ron");
    let (rows, _) = effectc_runtime::accuracy::run(gpu, &path, &options).expect("ladder");
    let (d0, d1) = (row(&rows, "depth0"), row(&rows, "depth1"));
    assert!(
        d1.psnr_db > d0.psnr_db + 3.0,
        "depth 1 {:.2} dB, depth 0 {:.2} dB",
        d1.psnr_db,
        d0.psnr_db
    );
    let path = at_root().join("effects/scenes/passes/shadowed_gloss.ron");
    let (rows, _) = effectc_runtime::accuracy::run(gpu, &path, &options).expect("ladder");
    let (acne, biased) = (row(&rows, "bias0"), row(&rows, "bias0.0015"));
    assert!(
        acne.flip_mean > 3.0 * biased.flip_mean,
        "no bias {:.4}, 0.0015 {:.4}",
        acne.flip_mean,
        biased.flip_mean
    );
}

/// The recommendation is the cheapest setting within 10 % of the best error, and on the frontier.
#[test]
fn the_ladder_recommends_the_cheapest_setting_within_a_tenth_of_the_best_error() {
    use effectc_runtime::accuracy::{Row, pareto, recommend};
    let row = |setting: &str, flip_mean: f64, frame_ms: f64| Row {
        setting: setting.into(),
        flip_mean,
        psnr_db: 0.0,
        max_error: 0.0,
        frame_ms,
        relative_time: 0.0,
        same_as: None,
    };
    let rows = vec![
        row("nearest", 0.30, 1.0),
        row("trilinear", 0.052, 1.2),
        row("aniso16", 0.050, 2.0),
        row("msaa4", 0.049, 4.0),
        row("slow_and_bad", 0.40, 5.0),
    ];
    // Best 0.049; within 10 %: up to 0.0539 — trilinear is the cheapest of those.
    assert_eq!(recommend(&rows), Some(1));
    let front = pareto(&rows);
    assert!(front.contains(&1) && !front.contains(&4), "{front:?}");
    assert_eq!(recommend(&[]), None);

    // Settings whose frames are byte for byte the same are named together.
    let mut same = rows.clone();
    same.push(Row {
        setting: "aniso4".into(),
        same_as: Some("aniso16".into()),
        ..row("aniso4", 0.050, 2.0)
    });
    let report = effectc_runtime::accuracy::same_frames(&same);
    assert!(
        report.contains("anisotropy: 2 levels, 1 distinct frame on this adapter"),
        "{report}"
    );
    assert!(report.contains("same frame as aniso16: aniso4"), "{report}");
}

/// The texgen seam fix is a rung of the ladder where an object generates its coordinates, and
/// only there.
#[test]
fn the_ladder_has_the_seam_fix_on_and_off_where_texgen_is_used() {
    let names = |scene: &str| -> Vec<String> {
        let file = effectc_runtime::scene::SceneFile::read(&at_root().join(scene)).expect("scene");
        effectc_runtime::accuracy::settings(&file)
            .into_iter()
            .map(|s| s.name)
            .collect()
    };
    let seam = names("effects/scenes/texgen_seam.ron");
    assert!(
        seam.iter().any(|n| n == "seam_fix") && seam.iter().any(|n| n == "no_seam_fix"),
        "{seam:?}"
    );
    let plain = names("effects/scenes/checker_horizon.ron");
    assert!(!plain.iter().any(|n| n.contains("seam")), "{plain:?}");
}
