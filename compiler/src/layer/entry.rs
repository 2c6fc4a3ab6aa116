//! Choosing a stage's entry point in a WGSL or SPIR-V module, which may hold several (a WGSL
//! file with `vs_main` and `fs_main`, an HLSL file's SPIR-V): the module keeps only the chosen
//! one, so the stage's outputs and its checks are about it alone.

use crate::Stage;
use crate::diag::{Code, Diagnostic, FileId, Span};

/// Keeps the entry point of `stage` (named `wanted`, if given) and returns its name.
///
/// # Errors
/// No entry point of the stage, or several and none named, or the named one missing.
pub fn select(
    module: &mut naga::Module,
    stage: Stage,
    wanted: Option<&str>,
    file: Option<FileId>,
    source: Option<&str>,
) -> Result<String, Vec<Diagnostic>> {
    let of_stage: Vec<&str> = module
        .entry_points
        .iter()
        .filter(|e| e.stage == stage.naga())
        .map(|e| e.name.as_str())
        .collect();
    let chosen = match (wanted, of_stage.as_slice()) {
        (Some(w), names) if names.contains(&w) => w.to_string(),
        (None, [one]) => one.to_string(),
        (w, names) => {
            let message = match (w, names) {
                (Some(w), _) => format!(
                    "the {} stage has no {} entry point `{w}`",
                    stage.name(),
                    stage.name()
                ),
                (None, []) => format!(
                    "the {} stage has no {} entry point",
                    stage.name(),
                    stage.name()
                ),
                (None, _) => format!(
                    "the {} stage has {} {} entry points; say which one",
                    stage.name(),
                    names.len(),
                    stage.name()
                ),
            };
            let found = if names.is_empty() {
                "none".to_string()
            } else {
                names
                    .iter()
                    .map(|n| format!("`{n}`"))
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            let mut d = Diagnostic::error(Code::NoEntryPoint, message).with_note(format!(
                "{} entry points in the module: {found}; choose one with `entry_points: ({}: \"NAME\")` in the effect",
                stage.name(),
                stage.name()
            ));
            // Each entry point of the stage where the text declares it (naga keeps no span).
            let at = |n: &str| -> Option<Span> {
                let decl = format!("fn {n}(");
                let start = source?.find(&decl)? + 3;
                Some(Span::new(file?, start..start + n.len()))
            };
            let mut labelled = false;
            for n in names {
                if let Some(span) = at(n) {
                    d = if labelled {
                        d.with_secondary(Some(span), "and this")
                    } else {
                        d.with_primary(Some(span), "a candidate")
                    };
                    labelled = true;
                }
            }
            if !labelled && let Some(f) = file {
                d = d.with_primary(Some(Span::new(f, 0..0)), "in this file");
            }
            return Err(vec![d]);
        }
    };
    module
        .entry_points
        .retain(|e| e.stage == stage.naga() && e.name == chosen);
    Ok(chosen)
}
