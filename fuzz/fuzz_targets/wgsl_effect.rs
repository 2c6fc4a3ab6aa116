//! An effect whose stages are one fuzzed WGSL file: naga's WGSL frontend, the effect layer
//! (entry points, features, textures and samplers claimed for units, the uniform buffer, the
//! interface), the binding remap, validation and every backend.
#![no_main]

use libfuzzer_sys::fuzz_target;

/// A texture effect with a feature, both stages in `effect.wgsl`.
const EFFECT: &str = r#"Effect(
    name: "fuzz",
    vertex: File("effect.wgsl"),
    fragment: File("effect.wgsl"),
    textures: {
        "diffuseMap": (unit: 0, kind: Tex2D),
        "environment": (unit: 1, kind: Cube, feature: "ENV"),
    },
    uniforms: {
        "modelToWorld": (semantic: ModelToWorld),
        "viewToClip": (semantic: ViewToClip),
    },
    attributes: { "position": Position, "texcoord": TexCoord },
    features: { "ENV": "an environment map" },
)"#;

fuzz_target!(init: known_panics::install(), |data: &[u8]| {
    thread_local! {
        static DIR: std::path::PathBuf = {
            let d = std::env::temp_dir().join(format!("effectc-fuzz-wgsl-{}", std::process::id()));
            let _ = std::fs::create_dir_all(&d);
            let _ = std::fs::write(d.join("effect.ron"), EFFECT);
            d
        };
    }
    let Some((&selector, body)) = data.split_first() else { return };
    let dir = DIR.with(|d| d.clone());
    if std::fs::write(dir.join("effect.wgsl"), body).is_err() {
        return;
    }
    let options = effectc_compiler::Options {
        features: if selector & 1 == 1 { vec!["ENV".into()] } else { Vec::new() },
        ..Default::default()
    };
    // An internal error (E0900) for anything a user can write is a finding, like a panic.
    if let Err(f) = effectc_compiler::compile_effect(&dir.join("effect.ron"), &options)
        && let Some(d) = f.diagnostics.iter().find(|d| d.code == "E0900")
    {
        eprintln!("internal error: {}", d.message);
        std::process::abort();
    }
});

#[path = "known_panics.rs"]
mod known_panics;
