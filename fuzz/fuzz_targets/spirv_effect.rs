//! A SPIR-V stage from fuzzed bytes: rspirv's loader, the combined image-sampler split, naga's
//! SPIR-V frontend and the effect layer, as the fragment stage of an effect (first byte odd) or
//! as a single shader of either stage (first byte even: bit 1 picks the stage).
#![no_main]

use libfuzzer_sys::fuzz_target;

/// A WGSL vertex stage writing `uv` at location 0, and the fuzzed fragment stage.
const EFFECT: &str = r#"Effect(
    name: "fuzz",
    vertex: Wgsl("
        struct U { modelToWorld: mat4x4<f32>, viewToClip: mat4x4<f32> }
        @group(0) @binding(0) var<uniform> u: U;
        struct O { @builtin(position) p: vec4<f32>, @location(0) uv: vec2<f32> }
        @vertex fn main(@location(0) position: vec3<f32>, @location(1) texcoord: vec2<f32>) -> O {
            return O(u.viewToClip * u.modelToWorld * vec4(position, 1.0), texcoord);
        }
    "),
    fragment: Spirv("shader.frag.spv"),
    textures: { "diffuseMap": (unit: 0, kind: Tex2D) },
    uniforms: {
        "modelToWorld": (semantic: ModelToWorld),
        "viewToClip": (semantic: ViewToClip),
    },
    attributes: { "position": Position, "texcoord": TexCoord },
)"#;

fuzz_target!(init: known_panics::install(), |data: &[u8]| {
    thread_local! {
        static DIR: std::path::PathBuf = {
            let d = std::env::temp_dir().join(format!("effectc-fuzz-spirv-{}", std::process::id()));
            let _ = std::fs::create_dir_all(&d);
            let _ = std::fs::write(d.join("effect.ron"), EFFECT);
            d
        };
    }
    let Some((&selector, body)) = data.split_first() else { return };
    let dir = DIR.with(|d| d.clone());
    let options = effectc_compiler::Options::default();
    let result = if selector & 1 == 1 {
        if std::fs::write(dir.join("shader.frag.spv"), body).is_err() {
            return;
        }
        effectc_compiler::compile_effect(&dir.join("effect.ron"), &options)
    } else {
        let name = if selector & 2 == 0 { "alone.vert.spv" } else { "alone.frag.spv" };
        if std::fs::write(dir.join(name), body).is_err() {
            return;
        }
        effectc_compiler::compile_shader(&dir.join(name), None, &options)
    };
    if let Err(f) = result
        && let Some(d) = f.diagnostics.iter().find(|d| d.code == "E0900")
    {
        eprintln!("internal error: {}", d.message);
        std::process::abort();
    }
});

#[path = "known_panics.rs"]
mod known_panics;
