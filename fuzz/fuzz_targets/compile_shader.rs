//! The whole compile of one shader file: legalizer, naga's frontend, validator and every
//! backend, through the public API (the file is written to a scratch folder).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(init: known_panics::install(), |data: &[u8]| {
    thread_local! {
        static DIR: std::path::PathBuf = {
            let d = std::env::temp_dir().join(format!("effectc-fuzz-{}", std::process::id()));
            let _ = std::fs::create_dir_all(&d);
            d
        };
    }
    let Some((&selector, body)) = data.split_first() else { return };
    let name = if selector & 1 == 0 { "shader.vert" } else { "shader.frag" };
    let path = DIR.with(|d| d.join(name));
    if std::fs::write(&path, body).is_err() {
        return;
    }
    let options = effectc_compiler::Options {
        targets: effectc_compiler::Targets { wgsl: true, spirv: true, glsl: true, msl: true, hlsl: true },
        ..Default::default()
    };
    // An internal error (E0900) for anything a user can write is a finding, like a panic.
    if let Err(f) = effectc_compiler::compile_shader(&path, None, &options)
        && let Some(d) = f.diagnostics.iter().find(|d| d.code == "E0900")
    {
        eprintln!("internal error: {}", d.message);
        std::process::abort();
    }
});

#[path = "known_panics.rs"]
mod known_panics;
