//! The output folder's cache: for each compiled effect, a manifest of what went in (the
//! compiler version, the options, every file read with its SHA-256) and what came out (every
//! file written with its SHA-256), so an unchanged effect is not compiled again.
//!
//! Consumes an output folder and a compile's [`Output`]; produces a decision (`fresh` or not)
//! and the manifest file to write beside the outputs, atomically, with them.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use crate::{COMPILER_VERSION, Options, Output};

/// Where manifests live inside an output folder.
pub const CACHE_DIR: &str = ".effectc-cache";

#[derive(Debug, Serialize, Deserialize, PartialEq)]
struct Manifest {
    compiler: String,
    source: PathBuf,
    options: String,
    inputs: Vec<(PathBuf, String)>,
    outputs: Vec<(String, String)>,
}

fn sha256(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

fn options_key(options: &Options) -> String {
    format!(
        "{:?} features={:?} deny_warnings={} access={:?} strict_uniformity={} read_back={:?} affine={} ewa={:?}",
        options.targets,
        options.features,
        options.deny_warnings,
        options.access,
        options.strict_uniformity,
        options.read_back,
        options.affine_varyings,
        options.ewa
    )
}

/// The manifest's path for a source: its file name and a hash of its full path, so two
/// effects with one name in different folders do not share an entry.
fn manifest_name(source: &Path) -> String {
    let canonical = std::fs::canonicalize(source).unwrap_or_else(|_| source.to_path_buf());
    let stem = source
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    format!(
        "{stem}.{}.ron",
        &sha256(canonical.to_string_lossy().as_bytes())[..16]
    )
}

/// Largest file the cache check reads (a manifest, an input, an output).
const CACHED_FILE_LIMIT: u64 = 64 << 20;

/// Whether the outputs in `dir` for `source` are up to date: a manifest exists, parses, was
/// written by this compiler with these options, every input still hashes the same and every
/// output is present and unmodified. Anything else — a missing, stale or corrupted entry, an
/// edited output — is `false`, and the effect is compiled again.
pub fn is_fresh(dir: &Path, source: &Path, options: &Options) -> bool {
    fresh_inputs(dir, source, options).is_some()
}

/// The files the last compile of `source` read (its stages, every `#include`), where its
/// outputs in `dir` are up to date as [`is_fresh`] decides; `None` where they are not. A watch
/// follows these files although it compiled nothing.
pub fn fresh_inputs(dir: &Path, source: &Path, options: &Options) -> Option<Vec<PathBuf>> {
    let path = dir.join(CACHE_DIR).join(manifest_name(source));
    // The manifest and the files it names are read as regular files within a limit: an entry
    // naming a pipe or a device would otherwise hang the check.
    let read = |p: &Path| crate::confine::read_file(p, CACHED_FILE_LIMIT);
    let text = read(&path).ok().and_then(|b| String::from_utf8(b).ok())?;
    let m = ron::from_str::<Manifest>(&text).ok()?;
    let canonical = std::fs::canonicalize(source).unwrap_or_else(|_| source.to_path_buf());
    if m.compiler != COMPILER_VERSION || m.source != canonical || m.options != options_key(options)
    {
        return None;
    }
    let same = |p: &Path, hash: &str| read(p).is_ok_and(|b| sha256(&b) == hash);
    let fresh = m.inputs.iter().all(|(p, h)| same(p, h))
        && m.outputs.iter().all(|(n, h)| same(&dir.join(n), h));
    fresh.then(|| m.inputs.into_iter().map(|(p, _)| p).collect())
}

/// The manifest to write with a compile's files: (path relative to the output folder, bytes).
/// Written after the outputs in the same atomic batch, a manifest never describes files that
/// are not there.
pub fn manifest(source: &Path, options: &Options, out: &Output) -> (String, Vec<u8>) {
    let canonical = std::fs::canonicalize(source).unwrap_or_else(|_| source.to_path_buf());
    let m = Manifest {
        compiler: COMPILER_VERSION.into(),
        source: canonical,
        options: options_key(options),
        inputs: out
            .read
            .iter()
            .map(|(p, text)| {
                let p = std::fs::canonicalize(p).unwrap_or_else(|_| p.clone());
                (p, sha256(text))
            })
            .collect(),
        outputs: out
            .files
            .iter()
            .map(|(n, b)| (n.clone(), sha256(b)))
            .collect(),
    };
    let text = ron::ser::to_string_pretty(&m, ron::ser::PrettyConfig::new()).unwrap_or_default();
    (
        format!("{CACHE_DIR}/{}", manifest_name(source)),
        format!("// effectc's cache entry: delete it (or use --force) to recompile.\n{text}\n")
            .into_bytes(),
    )
}
