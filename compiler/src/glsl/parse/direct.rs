//! The direct parse: a stage whose text the preprocessor could not change is lexed by
//! glsl-lang's plain lexer, without the preprocessor's syntax tree and macro expander (about
//! 40 % of the GLSL parse of a Vulkan-flavoured shader, measured on `bench/vulkan.frag`).
//!
//! It applies only where preprocessing is the identity: no directive but `#version`, `#pragma`
//! and `#extension` of an extension that declares no types, no feature defines, no word the
//! stage's version leaves to the user that glsl-lang reads as a keyword, no line splices, and no
//! predefined macro (`__LINE__`, `GL_ES`, ...) outside the directive lines. Anything else, and
//! any error on the way (an unreadable file, a limit, a syntax error), returns `None`, and the
//! full path reads the stage again and reports, so both paths give the same diagnostics. The
//! suite checks that both give the same tree for every stage of the library and the corpus.

use std::collections::HashMap;

use glsl_lang::ast;
use glsl_lang::parse::{Parse, ParseOptions};
use glsl_lang_pp::exts::{DEFAULT_REGISTRY, names::ExtNameAtom};

use super::limits_pass::nesting_in_text;
use super::version::{declared_version, later_keywords, vulkan_lexing};
use super::{Input, Parsed, Version, int_constants};
use crate::confine::Root;
use crate::diag::Sources;
use crate::limits;

/// The stage parsed without the preprocessor, or `None` where that could differ from the full
/// path or fail.
pub(super) fn parse(
    input: &Input<'_>,
    defines: &[String],
    sources: &mut Sources,
    root: Option<&Root>,
) -> Option<Parsed> {
    if !defines.is_empty() {
        return None;
    }
    let (text, read) = match input {
        Input::File(path) => {
            if let Some(root) = root {
                root.check(path, &path.display().to_string()).ok()?;
            }
            let canonical = crate::files::canonicalize(path).ok()?;
            let bytes =
                crate::confine::read_file(&canonical, limits::MAX_SOURCE_BYTES as u64).ok()?;
            let text = String::from_utf8(bytes).ok()?;
            (text.clone(), Some((canonical, text)))
        }
        Input::Inline { text, .. } if text.len() <= limits::MAX_SOURCE_BYTES => {
            (text.to_string(), None)
        }
        Input::Inline { .. } => return None,
    };
    let declared = declared_version(&text);
    if !unchanged_by_preprocessing(&text) || !later_keywords(&text, declared).is_empty() {
        return None;
    }
    if nesting_in_text(&text).is_some() {
        return None;
    }
    let lexed = vulkan_lexing(&text);
    let (number, es) = declared_version(&lexed);
    // The full path's spans name the second of its two reads of inline text.
    let source_id = match input {
        Input::File(_) => 0,
        Input::Inline { .. } => 1,
    };
    let opts = ParseOptions {
        default_version: u16::try_from(number).ok()?,
        target_vulkan: !declared.1 && declared.0 >= 440,
        source_id: lang_util::FileId::new(source_id),
        ..ParseOptions::default()
    };
    let (mut unit, _, _) = ast::TranslationUnit::parse_with_options::<
        glsl_lang::lexer::min::str::Lexer,
    >(&lexed, &opts)
    .ok()?;
    unit.0
        .retain(|d| !matches!(**d, ast::ExternalDeclarationData::Preprocessor(_)));

    let mut files = HashMap::new();
    match input {
        Input::File(path) => {
            files.insert(0, (sources.add(path.display().to_string(), text), 0));
        }
        Input::Inline {
            origin: Some(origin),
            ..
        } => {
            files.insert(0, *origin);
            files.insert(1, *origin);
        }
        Input::Inline { name, .. } => {
            for id in 0..2 {
                files.insert(id, (sources.add(name.to_string(), text.clone()), 0));
            }
        }
    }
    Some(Parsed {
        int_constants: int_constants(&unit),
        struct_pads: Default::default(),
        vulkan_flavoured: false,
        unit,
        version: Version {
            number: u16::try_from(number).ok()?,
            es,
        },
        files,
        inputs: read.into_iter().collect(),
    })
}

/// Whether preprocessing leaves `text` as it is (see the module's documentation).
fn unchanged_by_preprocessing(text: &str) -> bool {
    if text.contains('\\') {
        return false;
    }
    text.lines()
        .all(|line| match line.trim_start().strip_prefix('#') {
            Some(directive) => harmless_directive(directive.trim_start()),
            None => !line.contains("__") && !line.contains("GL_"),
        })
}

/// `#version`, `#pragma`, or `#extension` of an extension that brings no type names.
fn harmless_directive(directive: &str) -> bool {
    let word: String = directive
        .chars()
        .take_while(|c| c.is_ascii_alphabetic())
        .collect();
    match word.as_str() {
        "version" | "pragma" => true,
        "extension" => {
            let name = directive["extension".len()..]
                .split(':')
                .next()
                .unwrap_or("")
                .trim();
            DEFAULT_REGISTRY
                .get(&ExtNameAtom::from(name))
                .is_some_and(|spec| spec.type_names().is_empty())
        }
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use std::path::PathBuf;

    use super::super::{Input, preprocess_and_parse};
    use crate::diag::Sources;

    fn shaders(dir: &std::path::Path, out: &mut Vec<PathBuf>) {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return;
        };
        for entry in entries.flatten() {
            let path = entry.path();
            if path.is_dir() {
                shaders(&path, out);
            } else if path.extension().is_some_and(|e| {
                ["vert", "frag", "glsl", "vs", "fs", "geom"].contains(&e.to_str().unwrap_or(""))
            }) {
                out.push(path);
            }
        }
    }

    /// Every stage of the library, the ports and the corpus that the direct parse takes gives
    /// the tree, version, spans and inputs the preprocessor's path gives.
    #[test]
    fn direct_parse_gives_the_preprocessors_tree() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        let mut files = Vec::new();
        for dir in ["effects", "tests", "bench"] {
            shaders(&root.join(dir), &mut files);
        }
        files.sort();
        let mut direct = 0;
        for path in &files {
            let (mut a, mut b) = (Sources::new(), Sources::new());
            let Some(fast) = super::parse(&Input::File(path), &[], &mut a, None) else {
                continue;
            };
            let full = preprocess_and_parse(Input::File(path), &[], &mut b, None);
            assert!(
                full.is_ok(),
                "{} parses directly but not fully",
                path.display()
            );
            let Ok(full) = full else { continue };
            direct += 1;
            assert_eq!(
                format!("{:?}", fast.unit),
                format!("{:?}", full.unit),
                "{}",
                path.display()
            );
            assert_eq!(fast.version, full.version, "{}", path.display());
            assert_eq!(fast.inputs, full.inputs, "{}", path.display());
            assert_eq!(fast.files, full.files, "{}", path.display());
            assert_eq!(fast.int_constants, full.int_constants, "{}", path.display());
        }
        eprintln!("{direct} of {} stages took the direct parse", files.len());
        assert!(
            direct * 3 > files.len(),
            "only {direct} of {} stages took the direct parse",
            files.len()
        );
    }
}
