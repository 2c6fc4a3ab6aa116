//! The code's shape, checked: no import circle between the compiler's modules, the crate roots
//! small, no file too long, the runtime's lower layers free of its higher ones, and the README's
//! diagnostics table the compiler's own.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use effectc_compiler::diag::Code;

use crate::common::at_root;

/// Longest a source file may grow before it is split.
const MAX_FILE_LINES: usize = 900;

fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).expect("source folder").flatten() {
            let p = entry.path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|e| e == "rs") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// The module path of a source file under `src`: `glsl/analyze.rs` → `["glsl", "analyze"]`.
fn module_of(src: &Path, file: &Path) -> Vec<String> {
    let rel = file.strip_prefix(src).expect("under src");
    let mut parts: Vec<String> = rel
        .with_extension("")
        .iter()
        .map(|s| s.to_string_lossy().into_owned())
        .collect();
    if matches!(parts.last().map(String::as_str), Some("mod" | "lib")) {
        parts.pop();
    }
    parts
}

/// Every path a file names through `crate::` or `super::`, as segments from the crate root
/// (`use crate::{a, b::c}` gives `a` and `b::c`).
fn named_paths(text: &str, module: &[String]) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    // `super::` is the parent module (a mod.rs is its folder's module, see `module_of`).
    let parent: Vec<String> = module[..module.len().saturating_sub(1)].to_vec();
    for (prefix, base) in [("crate::", Vec::new()), ("super::", parent)] {
        let mut rest = text;
        while let Some(at) = rest.find(prefix) {
            let before = rest[..at].chars().last();
            rest = &rest[at + prefix.len()..];
            if before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == ':') {
                continue;
            }
            for path in expand(rest) {
                let mut full = base.clone();
                full.extend(path);
                out.push(full);
            }
        }
    }
    out
}

/// The paths at the start of `text`: `a::b` or a brace group `{a, b::{c, d}}`.
fn expand(text: &str) -> Vec<Vec<String>> {
    let ident_end = text
        .find(|c: char| !(c.is_alphanumeric() || c == '_'))
        .unwrap_or(text.len());
    if text.starts_with('{') {
        let mut depth = 0;
        let mut end = 0;
        for (i, c) in text.char_indices() {
            match c {
                '{' => depth += 1,
                '}' => {
                    depth -= 1;
                    if depth == 0 {
                        end = i;
                        break;
                    }
                }
                _ => {}
            }
        }
        let inner = &text[1..end];
        let mut items = Vec::new();
        let (mut depth, mut start) = (0, 0);
        for (i, c) in inner.char_indices() {
            match c {
                '{' => depth += 1,
                '}' => depth -= 1,
                ',' if depth == 0 => {
                    items.push(inner[start..i].trim());
                    start = i + 1;
                }
                _ => {}
            }
        }
        items.push(inner[start..].trim());
        return items
            .into_iter()
            .filter(|i| !i.is_empty() && *i != "self")
            .flat_map(expand)
            .collect();
    }
    if ident_end == 0 {
        return Vec::new();
    }
    let head = text[..ident_end].to_string();
    match text[ident_end..].strip_prefix("::") {
        Some(tail) => {
            let rest = expand(tail);
            if rest.is_empty() {
                vec![vec![head]]
            } else {
                rest.into_iter()
                    .map(|mut p| {
                        p.insert(0, head.clone());
                        p
                    })
                    .collect()
            }
        }
        None => vec![vec![head]],
    }
}

/// The module → modules it imports, for a crate's source folder. A module's use of its own
/// submodules (declaring and re-exporting them) is not an import.
fn import_graph(src: &Path) -> BTreeMap<Vec<String>, BTreeSet<Vec<String>>> {
    let files = rust_files(src);
    let modules: BTreeSet<Vec<String>> = files.iter().map(|f| module_of(src, f)).collect();
    let mut graph = BTreeMap::new();
    for f in &files {
        let module = module_of(src, f);
        let text = std::fs::read_to_string(f).expect("source");
        // Doc links and comments name modules without importing them.
        let text: String = text
            .lines()
            .map(|l| l.split_once("//").map_or(l, |(code, _)| code))
            .collect::<Vec<_>>()
            .join("\n");
        let mut edges = BTreeSet::new();
        for path in named_paths(&text, &module) {
            // The longest prefix that is a module.
            let target = (0..=path.len())
                .rev()
                .map(|n| path[..n].to_vec())
                .find(|p| modules.contains(p))
                .unwrap_or_default();
            let descendant = target.len() >= module.len() && target[..module.len()] == module[..];
            let ancestor = module.len() > target.len() && module[..target.len()] == target[..];
            if !descendant && !ancestor {
                edges.insert(target);
            }
        }
        graph.insert(module, edges);
    }
    graph
}

/// A circle in the graph, if there is one, as a list of modules.
fn find_circle(graph: &BTreeMap<Vec<String>, BTreeSet<Vec<String>>>) -> Option<Vec<String>> {
    fn visit(
        node: &Vec<String>,
        graph: &BTreeMap<Vec<String>, BTreeSet<Vec<String>>>,
        path: &mut Vec<Vec<String>>,
        done: &mut BTreeSet<Vec<String>>,
    ) -> Option<Vec<String>> {
        if let Some(at) = path.iter().position(|p| p == node) {
            let mut circle: Vec<String> = path[at..].iter().map(|m| m.join("::")).collect();
            circle.push(node.join("::"));
            return Some(circle);
        }
        if done.contains(node) {
            return None;
        }
        path.push(node.clone());
        for next in graph.get(node).into_iter().flatten() {
            if let Some(c) = visit(next, graph, path, done) {
                return Some(c);
            }
        }
        path.pop();
        done.insert(node.clone());
        None
    }
    let mut done = BTreeSet::new();
    for node in graph.keys() {
        if let Some(c) = visit(node, graph, &mut Vec::new(), &mut done) {
            return Some(c);
        }
    }
    None
}

#[test]
fn the_compiler_has_no_import_circle() {
    let root = at_root();
    let graph = import_graph(&root.join("compiler/src"));
    assert!(
        graph.len() > 20,
        "the graph was read: {} modules",
        graph.len()
    );
    if let Some(circle) = find_circle(&graph) {
        panic!("import circle: {}", circle.join(" → "));
    }
}

#[test]
fn the_circle_finder_finds_a_circle() {
    let m = |s: &str| vec![s.to_string()];
    let mut graph = BTreeMap::new();
    graph.insert(m("a"), BTreeSet::from([m("b")]));
    graph.insert(m("b"), BTreeSet::from([m("c")]));
    graph.insert(m("c"), BTreeSet::from([m("a")]));
    assert_eq!(
        find_circle(&graph),
        Some(vec!["a".into(), "b".into(), "c".into(), "a".into()])
    );
    graph.insert(m("c"), BTreeSet::new());
    assert_eq!(find_circle(&graph), None);
    // Paths in use groups and through super:: are read.
    let paths = named_paths(
        "use crate::{a, b::{c, d::e}};\nuse super::f::G;",
        &["x".into(), "y".into()],
    );
    let flat: Vec<String> = paths.iter().map(|p| p.join("::")).collect();
    assert_eq!(flat, ["a", "b::c", "b::d::e", "x::f::G"]);
}

/// No source file grows past [`MAX_FILE_LINES`]: a longer one holds more than one job.
#[test]
fn no_file_is_too_long() {
    let root = at_root();
    let files: Vec<PathBuf> = ["compiler/src", "runtime/src", "cli/src"]
        .iter()
        .flat_map(|d| rust_files(&root.join(d)))
        .collect();
    assert!(files.len() > 40, "the files were read: {}", files.len());
    let long: Vec<String> = files
        .iter()
        .filter_map(|f| {
            let n = std::fs::read_to_string(f).expect("source").lines().count();
            (n > MAX_FILE_LINES).then(|| format!("{} ({n} lines)", f.display()))
        })
        .collect();
    assert!(
        long.is_empty(),
        "over {MAX_FILE_LINES} lines, split them: {long:?}"
    );
}

/// The runtime's layers, lowest first, do not import the modules built on them: the reference
/// renderer, the accuracy ladder and the web export use meshes, textures, scenes and the
/// renderer, never the other way round.
#[test]
fn the_runtime_layers_do_not_import_the_reference_or_the_ladder() {
    let root = at_root();
    let graph = import_graph(&root.join("runtime/src"));
    let lower = [
        "mesh", "texture", "units", "uniforms", "render", "scene", "gpu", "frame", "cube",
        "effect", "error",
    ];
    let higher = ["reference", "accuracy", "web"];
    for layer in lower {
        assert!(
            graph.keys().any(|m| m.first().is_some_and(|m| m == layer)),
            "module `{layer}` was read"
        );
    }
    let mut wrong = Vec::new();
    for (module, imports) in &graph {
        if !module.first().is_some_and(|m| lower.contains(&m.as_str())) {
            continue;
        }
        for i in imports {
            if i.first().is_some_and(|m| higher.contains(&m.as_str())) {
                wrong.push(format!("{} → {}", module.join("::"), i.join("::")));
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "lower layers importing higher ones: {wrong:?}"
    );
}

#[test]
fn the_compiler_crate_root_is_small() {
    let root = at_root();
    let lib = std::fs::read_to_string(root.join("compiler/src/lib.rs")).expect("lib.rs");
    assert!(
        lib.lines().count() < 200,
        "compiler/src/lib.rs has {} lines: the crate root holds the module list, options, outputs and entry points",
        lib.lines().count()
    );
}

/// The README's diagnostics table, between its markers, is the compiler's table of codes.
#[test]
fn readme_lists_every_diagnostic_code() {
    let root = at_root();
    let readme = std::fs::read_to_string(root.join("README.md")).expect("README");
    let start = "<!-- codes: generated from compiler/src/diag/code.rs -->\n";
    let end = "<!-- end of codes -->";
    let at = readme
        .find(start)
        .expect("the README marks its table of codes")
        + start.len();
    let len = readme[at..].find(end).expect("the table's end marker");
    let table = &readme[at..at + len];
    let expected = Code::markdown_table();
    assert!(
        table == expected,
        "the README's table of codes differs from compiler/src/diag/code.rs; put this between the markers:\n{expected}"
    );
}

/// Every code in the table is reported somewhere in the compiler.
#[test]
fn every_code_is_used() {
    let root = at_root();
    let mut text = String::new();
    for f in rust_files(&root.join("compiler/src")) {
        if !f.ends_with("diag/code.rs") {
            text.push_str(&std::fs::read_to_string(&f).expect("source"));
        }
    }
    let table = std::fs::read_to_string(root.join("compiler/src/diag/code.rs")).expect("code.rs");
    let unused: Vec<&str> = table
        .lines()
        .filter_map(|l| l.trim().split_once(" = \""))
        .map(|(name, _)| name)
        .filter(|name| !text.contains(&format!("Code::{name}")))
        .collect();
    assert!(unused.is_empty(), "codes never reported: {unused:?}");
    assert!(Code::ALL.len() > 50);
}
