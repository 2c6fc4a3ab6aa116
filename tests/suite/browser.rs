//! Chrome's WebGPU as a second validator beside naga: every WGSL module the suite knows, and
//! every library effect's render pipeline as the runtime builds it, go to headless Chromium
//! (tint on SwiftShader) through `tests/browser/validate.mjs`; whatever it rejects fails.
//!
//! Consumes the library effects (`effects/*.ron`, with default options and with each of their
//! features on its own) and their WGSL twins (`effects/wgsl/*.ron`), the acceptance corpus (`tests/acceptance`), both compiled in-process,
//! and the committed WGSL snapshots (`tests/suite/snapshots/*_wgsl.snap`). Produces a JSON
//! manifest of modules and pipeline descriptions for the script, and reads back its JSON result.
//!
//! Without node, the script's `node_modules` or Chromium, or when Chromium finds no WebGPU
//! adapter, the test skips with the install lines, except in CI (`CI` or
//! `EFFECTC_REQUIRE_ADAPTER` set), where it fails.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use effectc_compiler::{Bundle, Failure, Options, compile_effect, compile_shader};
use effectc_runtime::web::spell;
use serde_json::{Value, json};

use crate::common::{adapter_required, at_root};

const SCRIPT: &str = "tests/browser/validate.mjs";
const RELAXED: &str = "diagnostic(off, derivative_uniformity);";
const INSTALL: &str = "    apt-get install -y chromium\n    npm ci --prefix tests/browser";
/// The script's exit status when Chromium starts and WebGPU gives it no adapter.
pub const NO_ADAPTER: i32 = 3;

#[test]
fn chromium_webgpu_accepts_every_module_and_pipeline() {
    at_root();
    if let Some(what) = missing_tool() {
        unavailable(&what);
        return;
    }
    let mut manifest = Manifest::default();
    for path in crate::effects::library() {
        if let Some(bundle) = manifest.add_effect(&path, &[]) {
            for feature in bundle.available_features.keys() {
                manifest.add_effect(&path, std::slice::from_ref(feature));
            }
        }
    }
    // The WGSL twins of the library, in every variant.
    for path in crate::twins::wgsl_twin_paths() {
        if let Some(bundle) = manifest.add_effect(&path, &[]) {
            for feature in bundle.available_features.keys() {
                manifest.add_effect(&path, std::slice::from_ref(feature));
            }
        }
    }
    for path in crate::acceptance::corpus() {
        manifest.add_shader(&path);
    }
    manifest.add_snapshots(Path::new("tests/suite/snapshots"));
    assert!(!manifest.modules.is_empty(), "no WGSL module to check");

    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("manifest.json");
    let body = json!({ "modules": manifest.modules, "pipelines": manifest.pipelines });
    std::fs::write(&path, body.to_string()).expect("write the manifest");
    let started = Instant::now();
    let run = Command::new("node")
        .arg(SCRIPT)
        .arg(&path)
        .output()
        .expect("node runs");
    let seconds = started.elapsed().as_secs_f64();
    let stderr = String::from_utf8_lossy(&run.stderr);
    if run.status.code() == Some(NO_ADAPTER) {
        unavailable(&format!("WebGPU adapter ({})", stderr.trim()));
        return;
    }
    assert!(
        run.status.success(),
        "{SCRIPT} failed ({}):\n{stderr}",
        run.status
    );
    let result: Value = serde_json::from_slice(&run.stdout)
        .unwrap_or_else(|e| panic!("{SCRIPT} wrote no JSON result ({e}):\n{stderr}"));
    let list = |key: &str| result[key].as_array().cloned().unwrap_or_default();
    let (modules, pipelines) = (list("modules"), list("pipelines"));
    assert_eq!(
        (modules.len(), pipelines.len()),
        (manifest.modules.len(), manifest.pipelines.len()),
        "{SCRIPT} reports on (modules, pipelines) other than the manifest's"
    );
    let adapter = &result["adapter"];
    eprintln!(
        "browser: Chromium's WebGPU ({} {}) checked {} WGSL modules and {} render pipelines in {seconds:.1} s",
        text(&adapter["vendor"]),
        text(&adapter["architecture"]),
        modules.len(),
        pipelines.len()
    );

    let mut failures = manifest.failures;
    let has_errors = |c: &Value| c["errors"].as_array().is_some_and(|e| !e.is_empty());
    let rejected = |checked: &[Value], what: &str| -> Vec<String> {
        checked
            .iter()
            .filter(|c| has_errors(c) && !manifest.must_fail.contains(&text(&c["name"])))
            .map(|c| format!("{what} {}:\n{}", text(&c["name"]), messages(c)))
            .collect()
    };
    // Each W0030 is real: without the directive, tint refuses the module for uniformity.
    let mut relaxed = 0;
    for c in modules
        .iter()
        .filter(|c| manifest.must_fail.contains(&text(&c["name"])))
    {
        relaxed += 1;
        if !has_errors(c) || !messages(c).contains("uniform control flow") {
            failures.push(format!(
                "module {} is accepted without the directive: W0030 was a false positive\n{}",
                text(&c["name"]),
                messages(c)
            ));
        }
    }
    eprintln!(
        "browser: {relaxed} relaxed modules are rejected without their directive, as they must be"
    );
    let bad_modules = rejected(&modules, "module");
    let bad_pipelines = rejected(&pipelines, "pipeline");
    let summary = format!(
        "Chromium rejects {} of {} WGSL modules and {} of {} render pipelines",
        bad_modules.len(),
        modules.len(),
        bad_pipelines.len(),
        pipelines.len()
    );
    failures.extend(bad_modules);
    failures.extend(bad_pipelines);
    for error in list("uncaptured") {
        failures.push(format!("uncaptured WebGPU error: {}", text(&error)));
    }
    if !result["deviceLost"].is_null() {
        failures.push(format!(
            "the device was lost: {}",
            text(&result["deviceLost"])
        ));
    }
    assert!(failures.is_empty(), "{summary}:\n{}", failures.join("\n"));
}

/// Skips the test for want of `what`, or fails it where an adapter is required.
pub fn unavailable(what: &str) {
    assert!(
        !adapter_required(),
        "the browser test needs {what}; install with:\n{INSTALL}"
    );
    eprintln!("skipping the browser test: no {what}; install with:\n{INSTALL}");
}

/// What the browser test lacks here, if anything.
pub fn missing_tool() -> Option<String> {
    let node = Command::new("node").arg("--version").output();
    if !node.is_ok_and(|o| o.status.success()) {
        return Some("`node`".into());
    }
    if !Path::new("tests/browser/node_modules/playwright-core").is_dir() {
        return Some("tests/browser/node_modules/playwright-core".into());
    }
    let chromium = std::env::var_os("CHROMIUM")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("/usr/bin/chromium"));
    if !chromium.exists() {
        return Some(format!("Chromium at {}", chromium.display()));
    }
    None
}

/// What goes to the browser, and what never got there.
#[derive(Default)]
struct Manifest {
    modules: Vec<Value>,
    /// Modules that must be rejected: a module effectc relaxed, with its directive taken out.
    must_fail: std::collections::BTreeSet<String>,
    pipelines: Vec<Value>,
    /// Inputs that did not compile or describe no pipeline.
    failures: Vec<String>,
}

impl Manifest {
    fn does_not_compile(&mut self, source: &str, failure: &Failure) {
        let diagnostics = failure.sources.render(&failure.diagnostics, false);
        self.failures
            .push(format!("{source} does not compile:\n{diagnostics}"));
    }

    fn add_module(&mut self, name: String, code: String) {
        self.modules.push(json!({ "name": name, "code": code }));
    }

    /// Every WGSL file of a compile, named `SOURCE: FILE`. Where effectc wrote
    /// `diagnostic(off, derivative_uniformity);` (W0030), the module without it is checked too,
    /// and must be rejected: a warning Chrome would not need is a false positive.
    fn add_files(&mut self, source: &str, files: &[(String, Vec<u8>)]) {
        for (file, bytes) in files.iter().filter(|(f, _)| f.ends_with(".wgsl")) {
            let code = String::from_utf8_lossy(bytes).into_owned();
            if let Some(strict) = code.strip_prefix(RELAXED) {
                let name = format!("{source}: {file} without `{RELAXED}`");
                self.must_fail.insert(name.clone());
                self.add_module(name, strict.to_string());
            }
            self.add_module(format!("{source}: {file}"), code);
        }
    }

    /// One variant of a library effect: its modules and its pipeline. Gives its bundle.
    fn add_effect(&mut self, path: &Path, features: &[String]) -> Option<Bundle> {
        let source = if features.is_empty() {
            path.display().to_string()
        } else {
            format!("{} [{}]", path.display(), features.join(", "))
        };
        let options = Options {
            features: features.to_vec(),
            ..Options::default()
        };
        let out = match compile_effect(path, &options) {
            Ok(out) => out,
            Err(f) => {
                self.does_not_compile(&source, &f);
                return None;
            }
        };
        self.add_files(&source, &out.files);
        // The pipeline the runtime builds, drawing into its default target (one sample).
        match spell::pipeline(&source, &out.bundle, 1, false, |file| {
            format!("{source}: {file}")
        }) {
            Ok(p) => self.pipelines.push(p),
            Err(e) => self.failures.push(format!("{source}: {e}")),
        }
        Some(out.bundle)
    }

    fn add_shader(&mut self, path: &Path) {
        let source = path.display().to_string();
        match compile_shader(path, None, &Options::default()) {
            Ok(out) => self.add_files(&source, &out.files),
            Err(f) => self.does_not_compile(&source, &f),
        }
    }

    /// The committed WGSL snapshots, which are what the snapshot tests hold the outputs to.
    fn add_snapshots(&mut self, dir: &Path) {
        let mut snaps: Vec<PathBuf> = std::fs::read_dir(dir)
            .expect("the snapshot folder")
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.to_string_lossy().ends_with("_wgsl.snap"))
            .collect();
        snaps.sort();
        for path in snaps {
            let text = std::fs::read_to_string(&path).expect("a snapshot file");
            let name = path.display().to_string();
            match snapshot_body(&text) {
                Some(body) => self.add_module(name, body.to_string()),
                None => self
                    .failures
                    .push(format!("{name} has no body after a `---` header")),
            }
        }
    }
}

/// The body of an insta snapshot: what follows the second `---` line.
fn snapshot_body(text: &str) -> Option<&str> {
    let mut offset = 0;
    let mut rules = 0;
    for line in text.split_inclusive('\n') {
        offset += line.len();
        if line.trim_end() == "---" {
            rules += 1;
            if rules == 2 {
                return Some(&text[offset..]);
            }
        }
    }
    None
}

/// A checked item's errors, one a line, then tint's notes on them (where a non-uniform value
/// comes from).
fn messages(checked: &Value) -> String {
    let place = |m: &Value| match (m["line"].as_u64(), m["column"].as_u64()) {
        (Some(line), Some(column)) if line > 0 => format!("{line}:{column}: "),
        _ => String::new(),
    };
    let mut lines = Vec::new();
    for error in checked["errors"].as_array().into_iter().flatten() {
        let message = text(&error["message"]).trim_end().replace('\n', "\n      ");
        lines.push(format!("    {}{message}", place(error)));
    }
    for note in checked["notes"].as_array().into_iter().flatten() {
        lines.push(format!(
            "      note: {}{}",
            place(note),
            text(&note["message"])
        ));
    }
    lines.join("\n")
}

fn text(value: &Value) -> String {
    value
        .as_str()
        .map_or_else(|| value.to_string(), str::to_string)
}

/// Runs a browser script (`node SCRIPT ARGS...`) and reads the JSON it prints; `None` when
/// Chromium finds no WebGPU adapter and the test may skip (in CI it fails instead).
pub fn run_script(script: &str, args: &[&std::ffi::OsStr]) -> Option<Value> {
    let run = Command::new("node")
        .arg(script)
        .args(args)
        .output()
        .expect("node runs");
    let stderr = String::from_utf8_lossy(&run.stderr);
    if run.status.code() == Some(NO_ADAPTER) {
        unavailable(&format!("WebGPU adapter ({})", stderr.trim()));
        return None;
    }
    assert!(run.status.success(), "{script} failed:\n{stderr}");
    Some(
        serde_json::from_slice(&run.stdout)
            .unwrap_or_else(|e| panic!("{script} wrote no JSON ({e}):\n{stderr}")),
    )
}
