//! The acceptance corpus (tests/acceptance): classic shaders in every style that
//! glslangValidator accepts must compile, validate and pass spirv-val.

use std::path::PathBuf;

use effectc_compiler::{Options, compile_shader};

use crate::common::{at_root, validate_outputs};

/// The corpus's shader files (`.vert`, `.frag`, `.vs`, `.fs`), sorted.
pub fn corpus() -> Vec<PathBuf> {
    at_root();
    let mut files: Vec<PathBuf> = std::fs::read_dir("tests/acceptance")
        .expect("tests/acceptance exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.extension().is_some_and(|x| {
                ["vert", "frag", "vs", "fs"].contains(&x.to_string_lossy().as_ref())
            })
        })
        .collect();
    files.sort();
    files
}

#[test]
fn every_accepted_classic_shader_compiles_and_validates() {
    let files = corpus();
    assert!(
        files.len() >= 60,
        "the corpus has {} shaders; it must have at least 60",
        files.len()
    );
    let mut failures = Vec::new();
    for path in &files {
        match compile_shader(path, None, &Options::default()) {
            Ok(out) => validate_outputs(&out.files, &path.display().to_string()),
            Err(f) => failures.push(f.sources.render(&f.diagnostics, false)),
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} fail:\n{}",
        failures.len(),
        files.len(),
        failures.join("\n")
    );
}

/// Every target naga can write, for every corpus shader: no internal error (E0900). A target
/// naga's writer cannot express for a shader is E0304 at the user's call (MSL has no `inverse`).
#[test]
fn every_target_gives_an_output_or_a_coded_error() {
    let options = Options {
        targets: effectc_compiler::Targets {
            wgsl: true,
            spirv: true,
            glsl: true,
            msl: true,
            hlsl: true,
        },
        ..Options::default()
    };
    let mut internal = Vec::new();
    for path in corpus() {
        if let Err(f) = compile_shader(&path, None, &options) {
            for d in f.diagnostics.iter().filter(|d| d.code != "E0304") {
                internal.push(format!("{}: {} {}", path.display(), d.code, d.message));
            }
        }
    }
    assert!(internal.is_empty(), "{}", internal.join("\n"));
}

/// A few shaders of each style, as snapshots of what the legalizer hands naga and what comes out.
#[test]
fn selected_classic_shaders_match_snapshots() {
    at_root();
    let selected = [
        "gl110_texture.vert",
        "gl110_fragdata_emissive.frag",
        "gl120_multitexture_named_texture.frag",
        "gl120_projective_texture.frag",
        "gl130_sample_helper.frag",
        "gl150_phong_block.vert",
        "gl150_phong_block.frag",
        "gl330_learnopengl_lighting_maps.frag",
        "gl330_model_instanced.vert",
        "gl330_point_lights_array.frag",
        "gl330_uniform_initialisers.frag",
        "gl330_sampler_params.frag",
        "es100_texture.frag",
        "es300_gbuffer_mrt.frag",
    ];
    for name in selected {
        let path = PathBuf::from("tests/acceptance").join(name);
        assert!(path.exists(), "{} is missing", path.display());
        let out = compile_shader(&path, None, &Options::default())
            .unwrap_or_else(|f| panic!("{}", f.sources.render(&f.diagnostics, false)));
        for (_, text) in &out.legalized {
            insta::assert_snapshot!(
                format!("classic__{}_legalized", name.replace('.', "_")),
                text
            );
        }
        for (file, bytes) in &out.files {
            if file.ends_with(".wgsl") {
                insta::assert_snapshot!(
                    format!("classic__{}", file.replace('.', "_")),
                    String::from_utf8_lossy(bytes)
                );
            }
        }
    }
}
