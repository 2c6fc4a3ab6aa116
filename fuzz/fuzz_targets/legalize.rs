//! The GLSL legalizer: preprocess, parse, analyze, plan and rewrite any text as a vertex and a
//! fragment stage; errors are fine, panics and hangs are findings.
#![no_main]

use std::collections::BTreeSet;
use std::path::Path;

use effectc_compiler::glsl::{analyze, parse, rewrite};
use effectc_compiler::{Sources, Stage, plan};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    for stage in [Stage::Vertex, Stage::Fragment] {
        let mut sources = Sources::new();
        let input = parse::Input::Inline {
            origin: None,
            text,
            dir: Path::new("/nonexistent"),
            name: "fuzz.glsl",
        };
        let Ok(parsed) = parse::parse(input, &[], &mut sources) else { continue };
        let Ok(info) = analyze::analyze(&parsed, stage) else { continue };
        let mut diags = Vec::new();
        let plan = plan::plan(None, &[&info], &BTreeSet::new(), &mut diags);
        let _ = rewrite::rewrite(parsed, &info, &plan);
    }
});
