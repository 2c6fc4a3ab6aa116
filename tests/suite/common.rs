//! Shared helpers: the workspace root as working directory, running the CLI in-process,
//! validating outputs with spirv-val and naga.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Once;

/// Makes the workspace root the working directory, so paths in diagnostics and snapshots are
/// stable (`tests/bad/x/effect.ron`). Every test calls this first.
pub fn at_root() -> PathBuf {
    static ONCE: Once = Once::new();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_default();
    ONCE.call_once(|| {
        std::env::set_current_dir(&root).expect("workspace root exists");
    });
    root
}

/// Whether a test that finds no adapter (or no browser) fails instead of skipping: when `CI` or
/// `EFFECTC_REQUIRE_ADAPTER` is set, as in `.ci/run`.
pub fn adapter_required() -> bool {
    std::env::var_os("CI").is_some() || std::env::var_os("EFFECTC_REQUIRE_ADAPTER").is_some()
}

/// Runs `effectc ARGS...` in-process: (exit code, stdout, stderr).
pub fn effectc(args: &[&str]) -> (u8, String, String) {
    at_root();
    let mut out = Vec::new();
    let mut err = Vec::new();
    let mut all = vec!["effectc"];
    all.extend_from_slice(args);
    let code = effectc::run(all, &mut out, &mut err, false);
    (
        code,
        String::from_utf8_lossy(&out).into_owned(),
        String::from_utf8_lossy(&err).into_owned(),
    )
}

/// Validates SPIR-V words with `spirv-val` (Debian package spirv-tools).
pub fn spirv_val(bytes: &[u8], what: &str) {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("shader.spv");
    std::fs::write(&path, bytes).expect("write spv");
    let result = Command::new("spirv-val")
        .arg("--target-env")
        .arg("vulkan1.1")
        .arg(&path)
        .output();
    match result {
        Err(e) => {
            panic!("cannot run spirv-val ({e}): install it with `apt-get install spirv-tools`")
        }
        Ok(o) => assert!(
            o.status.success(),
            "spirv-val rejects the SPIR-V of {what}:\n{}{}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        ),
    }
}

/// Parses and validates WGSL with naga, as wgpu will.
pub fn wgsl_valid(text: &str, what: &str) {
    let module = match naga::front::wgsl::parse_str(text) {
        Ok(m) => m,
        Err(e) => panic!(
            "the WGSL of {what} does not parse:\n{}",
            e.emit_to_string(text)
        ),
    };
    if let Err(e) = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    )
    .validate(&module)
    {
        panic!(
            "the WGSL of {what} does not validate:\n{}",
            e.emit_to_string(text)
        );
    }
}

/// SPIR-V as text, for snapshots.
pub fn disassemble(bytes: &[u8]) -> String {
    use rspirv::binary::Disassemble;
    let words: Vec<u32> = bytes
        .chunks_exact(4)
        .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
        .collect();
    match rspirv::dr::load_words(words) {
        Ok(m) => m.disassemble(),
        Err(e) => panic!("cannot load SPIR-V: {e}"),
    }
}

/// Checks every output file of a compile: SPIR-V with spirv-val, WGSL with naga.
pub fn validate_outputs(files: &[(String, Vec<u8>)], what: &str) {
    for (name, bytes) in files {
        if name.ends_with(".spv") {
            spirv_val(bytes, &format!("{what} ({name})"));
        } else if name.ends_with(".wgsl") {
            wgsl_valid(&String::from_utf8_lossy(bytes), &format!("{what} ({name})"));
        }
    }
}

/// The files under `dir` that name the checkout's absolute path or the home folder (where
/// cargo keeps the crates' sources), or load anything from the network (`src`, `href`, `import …
/// from`, `fetch` or CSS `url` of an `http(s)://` address): a folder written for the web must
/// work copied anywhere and offline, and say nothing of the machine that made it.
pub fn not_self_contained(dir: &Path) -> Vec<String> {
    let root = at_root().display().to_string();
    let home = std::env::var("HOME")
        .ok()
        .filter(|h| h.len() > 1)
        .map(|h| format!("{}/", h.trim_end_matches('/')));
    let network = [
        "src=\"http",
        "src='http",
        "href=\"http",
        "href='http",
        "from 'http",
        "from \"http",
        "fetch('http",
        "fetch(\"http",
        "fetch(`http",
        "url(http",
        "import('http",
    ];
    let mut wrong = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).into_iter().flatten().flatten() {
            let path = entry.path();
            if path.is_dir() {
                stack.push(path);
                continue;
            }
            let bytes = std::fs::read(&path).unwrap_or_default();
            let text = String::from_utf8_lossy(&bytes);
            if text.contains(&root) {
                wrong.push(format!(
                    "{} names the checkout's path {root}",
                    path.display()
                ));
            }
            if let Some(h) = home.as_ref().filter(|h| text.contains(h.as_str())) {
                wrong.push(format!("{} names the home folder {h}", path.display()));
            }
            if let Some(n) = network.iter().find(|n| text.contains(*n)) {
                wrong.push(format!("{} loads from the network ({n}…)", path.display()));
            }
        }
    }
    wrong
}
