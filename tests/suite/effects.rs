//! The effect library: every effect compiles with no warning, its outputs validate, they match
//! the committed snapshots, and compiling twice gives the same bytes.

use std::path::{Path, PathBuf};

use effectc_compiler::{Options, compile_effect};

use crate::common::{at_root, disassemble, effectc, validate_outputs};

/// The library's effect files (`effects/*.ron`), sorted.
pub fn library() -> Vec<PathBuf> {
    at_root();
    let mut effects: Vec<PathBuf> = std::fs::read_dir("effects")
        .expect("effects/ exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "ron"))
        .collect();
    effects.sort();
    effects
}

const LIBRARY: [&str; 13] = [
    "bump_map",
    "cube_envmap",
    "cube_envmap_perpixel",
    "gloss_map",
    "light_map",
    "multitexture",
    "multitexture_light",
    "skybox",
    "sphere_envmap",
    "texgen_cylindrical",
    "texgen_planar",
    "texgen_spherical",
    "texture",
];

#[test]
fn the_library_has_the_thirteen_effects() {
    let names: Vec<String> = library()
        .iter()
        .filter_map(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()))
        .collect();
    assert_eq!(names, LIBRARY);
}

#[test]
fn every_effect_compiles_without_warnings_and_validates() {
    let options = Options {
        deny_warnings: true,
        ..Options::default()
    };
    for path in library() {
        let out = match compile_effect(&path, &options) {
            Ok(o) => o,
            Err(f) => panic!(
                "{} fails:\n{}",
                path.display(),
                f.sources.render(&f.diagnostics, false)
            ),
        };
        assert!(out.warnings.is_empty(), "{} warns", path.display());
        assert_eq!(
            out.files.len(),
            5,
            "{}: two WGSL, two SPIR-V, one bundle",
            path.display()
        );
        validate_outputs(&out.files, &path.display().to_string());
    }
}

#[test]
fn every_feature_variant_compiles() {
    let out = compile_effect(
        Path::new("effects/gloss_map.ron"),
        &Options {
            features: vec!["GLOSS".into()],
            deny_warnings: true,
            ..Options::default()
        },
    )
    .unwrap_or_else(|f| panic!("{}", f.sources.render(&f.diagnostics, false)));
    validate_outputs(&out.files, "gloss_map +GLOSS");
    let gloss = out.bundle.textures.iter().find(|t| t.uniform == "glossMap");
    assert!(gloss.is_some_and(|t| t.unit == 1 && !t.stages.is_empty()));
}

#[test]
fn effect_outputs_match_snapshots() {
    for path in library() {
        let out = compile_effect(&path, &Options::default())
            .unwrap_or_else(|f| panic!("{}", f.sources.render(&f.diagnostics, false)));
        for (name, bytes) in &out.files {
            let text = if name.ends_with(".spv") {
                disassemble(bytes)
            } else {
                String::from_utf8_lossy(bytes).into_owned()
            };
            insta::assert_snapshot!(format!("effect__{}", name.replace('.', "_")), text);
        }
        for (stage, text) in &out.legalized {
            insta::assert_snapshot!(
                format!("effect__{}_{}_legalized_glsl", out.name, stage.short()),
                text
            );
        }
    }
}

#[test]
fn compiling_twice_gives_identical_bytes() {
    for path in library() {
        let a = compile_effect(&path, &Options::default()).map(|o| o.files);
        let b = compile_effect(&path, &Options::default()).map(|o| o.files);
        match (a, b) {
            (Ok(a), Ok(b)) => assert_eq!(a, b, "{} is not deterministic", path.display()),
            _ => panic!("{} fails", path.display()),
        }
    }
}

#[test]
fn cli_compile_writes_the_five_files() {
    let dir = tempfile::tempdir().expect("temp dir");
    let out = dir.path().to_string_lossy().into_owned();
    let (code, _, err) = effectc(&["compile", "effects/skybox.ron", "-o", &out]);
    assert_eq!(code, 0, "{err}");
    // Beside them, the cache's folder (hidden, as `ls` shows the outputs).
    assert!(dir.path().join(effectc_compiler::cache::CACHE_DIR).is_dir());
    let mut written: Vec<String> = std::fs::read_dir(dir.path())
        .expect("out dir")
        .filter_map(|e| e.ok())
        .filter(|e| e.path().is_file())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    written.sort();
    assert_eq!(
        written,
        [
            "skybox.bundle.ron",
            "skybox.frag.spv",
            "skybox.frag.wgsl",
            "skybox.vert.spv",
            "skybox.vert.wgsl"
        ]
    );
    let bundle = std::fs::read_to_string(dir.path().join("skybox.bundle.ron")).expect("bundle");
    let parsed = effectc_compiler::Bundle::from_ron(
        bundle
            .lines()
            .skip(1)
            .collect::<Vec<_>>()
            .join("\n")
            .as_str(),
    );
    assert!(
        parsed.is_ok_and(|b| b.name == "skybox"),
        "the bundle reads back"
    );
}

#[test]
fn a_failed_compile_leaves_earlier_outputs_untouched() {
    let dir = tempfile::tempdir().expect("temp dir");
    let src = tempfile::tempdir().expect("temp dir");
    // A copy of the skybox effect, compiled once, then broken and compiled again.
    for f in ["skybox.ron", "skybox.vert", "skybox.frag"] {
        std::fs::copy(
            crate::common::at_root().join("effects").join(f),
            src.path().join(f),
        )
        .expect("copy");
    }
    let effect = src.path().join("skybox.ron").to_string_lossy().into_owned();
    let out = dir.path().to_string_lossy().into_owned();
    assert_eq!(effectc(&["compile", &effect, "-o", &out]).0, 0);
    let before: Vec<(String, Vec<u8>)> = snapshot_dir(dir.path());
    std::fs::write(
        src.path().join("skybox.frag"),
        "#version 150\nvoid main() { fragColor = ; }\n",
    )
    .expect("write");
    let (code, _, err) = effectc(&["compile", &effect, "-o", &out]);
    assert_eq!(code, 1);
    assert!(err.contains("skybox.frag"), "{err}");
    assert_eq!(snapshot_dir(dir.path()), before);
}

fn snapshot_dir(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .expect("dir")
        .filter_map(|e| e.ok())
        .map(|e| {
            (
                e.file_name().to_string_lossy().into_owned(),
                std::fs::read(e.path()).unwrap_or_default(),
            )
        })
        .collect();
    v.sort();
    v
}

#[test]
fn extra_targets_are_written_on_request() {
    let out = compile_effect(
        Path::new("effects/texture.ron"),
        &Options {
            targets: effectc_compiler::Targets::parse("wgsl,spirv,glsl,msl,hlsl").expect("targets"),
            ..Options::default()
        },
    )
    .unwrap_or_else(|f| panic!("{}", f.sources.render(&f.diagnostics, false)));
    let names: Vec<&str> = out.files.iter().map(|(n, _)| n.as_str()).collect();
    for want in [
        "texture.vert.es300.glsl",
        "texture.frag.330.glsl",
        "texture.vert.metal",
        "texture.frag.hlsl",
    ] {
        assert!(names.contains(&want), "{want} missing from {names:?}");
    }
}

#[test]
fn reflect_prints_units_uniforms_and_attributes() {
    let (code, out, err) = effectc(&["reflect", "effects/multitexture.ron"]);
    assert_eq!(code, 0, "{err}");
    insta::assert_snapshot!("reflect_multitexture", out);
    let (code, json, _) = effectc(&["reflect", "effects/multitexture.ron", "--json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&json).expect("json");
    assert_eq!(v["textures"].as_array().map(Vec::len), Some(2));
}

#[test]
fn the_runtime_loads_a_written_bundle() {
    let dir = tempfile::tempdir().expect("temp dir");
    let out = dir.path().to_string_lossy().into_owned();
    assert_eq!(
        effectc(&["compile", "effects/cube_envmap.ron", "-o", &out]).0,
        0
    );
    let loaded = effectc_runtime::Effect::load_bundle(&dir.path().join("cube_envmap.bundle.ron"))
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(loaded.bundle.name, "cube_envmap");
    assert_eq!(loaded.shaders.len(), 2);
    assert_eq!(
        loaded.shaders[0].spirv.first(),
        Some(&0x0723_0203),
        "SPIR-V magic number"
    );
    // inverse() reaches WGSL through naga's polyfill.
    assert!(
        loaded.shaders[0].wgsl.contains("_naga_inverse_3x3"),
        "{}",
        loaded.shaders[0].wgsl
    );
}

#[test]
fn a_single_wgsl_shader_compiles() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("solid.frag.wgsl");
    std::fs::write(
        &path,
        "@fragment fn main() -> @location(0) vec4<f32> { return vec4<f32>(1.0); }\n",
    )
    .expect("write");
    let out = effectc_compiler::compile_shader(&path, None, &Options::default())
        .unwrap_or_else(|f| panic!("{}", f.sources.render(&f.diagnostics, false)));
    validate_outputs(&out.files, "solid.frag.wgsl");
}
