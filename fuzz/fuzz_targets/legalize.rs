//! The GLSL legalizer: preprocess, parse, analyze, link (the plan) and rewrite any text as a vertex and a
//! fragment stage; errors are fine, panics and hangs are findings.
#![no_main]

use std::collections::BTreeSet;
use std::path::Path;

use effectc_compiler::confine::Root;
use effectc_compiler::glsl::{analyze, parse, rewrite};
use effectc_compiler::{Sources, Stage, plan};
use libfuzzer_sys::fuzz_target;

fuzz_target!(init: known_panics::install(), |data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    // effectc runs the legalizer under catch_unwind (E0901); so does this target, and only
    // panics other than the known one are findings.
    let _ = std::panic::catch_unwind(|| legalize(text));
});

fn legalize(text: &str) {
    for stage in [Stage::Vertex, Stage::Fragment] {
        let mut sources = Sources::new();
        let input = parse::Input::Inline {
            origin: None,
            text,
            dir: Path::new("/nonexistent"),
            name: "fuzz.glsl",
        };
        // Includes are confined as in effectc (the fuzzer must not read the machine's files).
        let root = Root::new(Path::new("/nonexistent"));
        let Ok(parsed) = parse::parse(input, &[], &mut sources, Some(&root)) else { continue };
        let Ok(info) = analyze::analyze(&parsed, stage) else { continue };
        let mut diags = Vec::new();
        let plan = plan::link(None, &[&info], &BTreeSet::new(), &mut diags);
        let _ = rewrite::rewrite(parsed, &info, &plan);
    }
}

#[path = "known_panics.rs"]
mod known_panics;
