//! effectc in the browser: what the playground page calls, built for `wasm32-unknown-unknown`
//! and bound to JavaScript by wasm-bindgen.
//!
//! The page holds the files (an effect, its stages, the library's sky box) as text and hands
//! them over on every edit; the compiler reads them in memory
//! ([`files::in_memory`](effectc_compiler::files::in_memory)), exactly as the CLI reads them from
//! the disk, so the WGSL and the diagnostics are the CLI's, byte for byte.
//!
//! - [`compile`]: an effect's outputs, or its diagnostics, as JSON.
//! - [`scene`]: a scene's draw plan, as `effectc web` writes it, for the page's player.
//!
//! Both take the files as a JSON object `{ "name": "text", … }`, names relative to the virtual
//! working folder.

use std::path::{Path, PathBuf};

use effectc_compiler::files::in_memory;
use effectc_compiler::{Options, compile_effect};
use serde_json::{Value, json};
use wasm_bindgen::prelude::wasm_bindgen;

/// The files of a JSON object `{ name: text }`.
fn files(json: &str) -> Result<Vec<(PathBuf, Vec<u8>)>, String> {
    let value: Value =
        serde_json::from_str(json).map_err(|e| format!("the files are not JSON: {e}"))?;
    let Value::Object(map) = value else {
        return Err("the files are not a JSON object of names and texts".into());
    };
    Ok(map
        .into_iter()
        .map(|(name, text)| {
            let text = text.as_str().map(str::to_string).unwrap_or_default();
            (PathBuf::from(name), text.into_bytes())
        })
        .collect())
}

/// Compiles the effect `effect` (a name among `files`) with `features` (a JSON list), as
/// `effectc compile` does. Gives JSON:
/// `{ "ok", "rendered": diagnostics as the CLI prints them, "diagnostics": [{ severity, code,
/// message, labels: [{ file, line, column, … }] }], "wgsl": { "vert", "frag" }, "reflection":
/// the `effectc reflect` table, "bundle" }`.
#[wasm_bindgen]
pub fn compile(files_json: &str, effect: &str, features_json: &str) -> String {
    let result = (|| {
        let files = files(files_json)?;
        let features: Vec<String> = serde_json::from_str(features_json)
            .map_err(|e| format!("the features are not a JSON list: {e}"))?;
        let options = Options {
            features,
            ..Options::default()
        };
        Ok::<Value, String>(in_memory(files, || {
            match compile_effect(Path::new(effect), &options) {
                Ok(out) => {
                    let wgsl: serde_json::Map<String, Value> = out
                        .bundle
                        .shaders
                        .iter()
                        .filter_map(|s| {
                            let file = out.files.iter().find(|(name, _)| *name == s.wgsl)?;
                            Some((
                                s.stage.short().to_string(),
                                Value::String(String::from_utf8_lossy(&file.1).into_owned()),
                            ))
                        })
                        .collect();
                    json!({
                        "ok": true,
                        "rendered": out.sources.render(&out.warnings, false),
                        "diagnostics": out.sources.to_json(&out.warnings),
                        "wgsl": wgsl,
                        "reflection": out.bundle.reflection_table(),
                        "bundle": out.bundle,
                    })
                }
                Err(f) => json!({
                    "ok": false,
                    "rendered": f.sources.render(&f.diagnostics, false),
                    "diagnostics": f.sources.to_json(&f.diagnostics),
                }),
            }
        }))
    })();
    result
        .unwrap_or_else(|message| json!({ "ok": false, "rendered": format!("error: {message}\n"), "diagnostics": [] }))
        .to_string()
}

/// A scene's draw plan, as `effectc web` writes it.
#[wasm_bindgen]
pub struct Plan {
    plan: String,
    data: Vec<u8>,
    shaders: String,
    error: String,
}

#[wasm_bindgen]
impl Plan {
    /// `plan.json`; empty when the scene could not be exported.
    #[wasm_bindgen(getter)]
    pub fn plan(&self) -> String {
        self.plan.clone()
    }

    /// `data.bin`.
    #[wasm_bindgen(getter)]
    pub fn data(&self) -> Vec<u8> {
        self.data.clone()
    }

    /// The WGSL files the plan's modules name, as a JSON object `{ file: code }`.
    #[wasm_bindgen(getter)]
    pub fn shaders(&self) -> String {
        self.shaders.clone()
    }

    /// Why the scene could not be exported; empty when it was.
    #[wasm_bindgen(getter)]
    pub fn error(&self) -> String {
        self.error.clone()
    }
}

/// Exports the scene `scene` (the name of a scene file among `files`) as `effectc web` does.
#[wasm_bindgen]
pub fn scene(files_json: &str, scene: &str) -> Plan {
    let failed = |error: String| Plan {
        plan: String::new(),
        data: Vec::new(),
        shaders: String::new(),
        error,
    };
    let files = match files(files_json) {
        Ok(f) => f,
        Err(e) => return failed(e),
    };
    let result = in_memory(files, || {
        effectc_runtime::web::export(Path::new(scene), &Default::default())
    });
    match result {
        Ok(export) => {
            let mut plan = String::new();
            let mut data = Vec::new();
            let mut shaders = serde_json::Map::new();
            for (name, bytes) in export.files {
                match name.as_str() {
                    "plan.json" => plan = String::from_utf8_lossy(&bytes).into_owned(),
                    "data.bin" => data = bytes,
                    n if n.ends_with(".wgsl") => {
                        shaders.insert(
                            n.to_string(),
                            Value::String(String::from_utf8_lossy(&bytes).into_owned()),
                        );
                    }
                    _ => {}
                }
            }
            Plan {
                plan,
                data,
                shaders: Value::Object(shaders).to_string(),
                error: String::new(),
            }
        }
        Err(e) => failed(e.to_string()),
    }
}
