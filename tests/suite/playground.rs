//! The compiler reading files held in memory (`effectc_compiler::files::in_memory`), as the
//! playground does in a browser: every library effect compiled from its files in memory gives
//! byte for byte the outputs of the compile from the disk, and a planted mistake the same
//! diagnostic at the same line.

use std::path::{Path, PathBuf};

use effectc_compiler::files::in_memory;
use effectc_compiler::{Options, compile_effect};

use crate::common::at_root;

/// An effect's files, by their names relative to the effect's folder (the names the playground
/// gives them), as a compile from the disk read them.
fn effect_files(path: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let out = compile_effect(path, &Options::default()).unwrap_or_else(|f| {
        panic!(
            "{}: {}",
            path.display(),
            f.sources.render(&f.diagnostics, false)
        )
    });
    let dir = std::fs::canonicalize(path.parent().expect("a folder")).expect("the folder");
    out.read
        .iter()
        .map(|(p, bytes)| {
            let p = std::fs::canonicalize(p).unwrap_or_else(|_| p.clone());
            let name = p.strip_prefix(&dir).map(Path::to_path_buf).unwrap_or(p);
            (name, bytes.clone())
        })
        .collect()
}

#[test]
fn every_library_effect_compiles_from_memory_as_from_the_disk() {
    at_root();
    for path in crate::effects::library() {
        let name = PathBuf::from(path.file_name().expect("a file name"));
        let files = effect_files(&path);
        assert!(
            files.iter().any(|(p, _)| *p == name),
            "{}: {files:?}",
            path.display()
        );
        let disk = compile_effect(&path, &Options::default()).expect("compiles from the disk");
        let memory = in_memory(files, || compile_effect(&name, &Options::default()))
            .unwrap_or_else(|f| {
                panic!(
                    "{} in memory: {}",
                    name.display(),
                    f.sources.render(&f.diagnostics, false)
                )
            });
        assert_eq!(memory.files, disk.files, "{}", name.display());
    }
}

#[test]
fn a_mistake_in_memory_is_reported_at_its_line_as_on_the_disk() {
    at_root();
    let dir = tempfile::tempdir().expect("temp dir");
    let mut files = effect_files(Path::new("effects/skybox.ron"));
    for (name, bytes) in &mut files {
        if name.as_os_str() == "skybox.frag" {
            let text = String::from_utf8_lossy(bytes).replace(
                "texture(skybox, direction)",
                "texture(skybox, direction.xy)",
            );
            *bytes = text.into_bytes();
        }
        let on_disk = dir.path().join(&*name);
        std::fs::write(&on_disk, &*bytes).expect("write");
    }
    let render = |f: effectc_compiler::Failure| f.sources.render(&f.diagnostics, false);
    let disk = compile_effect(&dir.path().join("skybox.ron"), &Options::default())
        .map(|_| String::new())
        .unwrap_or_else(render);
    let memory = in_memory(files, || {
        compile_effect(Path::new("skybox.ron"), &Options::default())
    })
    .map(|_| String::new())
    .unwrap_or_else(render);
    assert!(memory.contains("error"), "{memory}");
    // The same report, but for the folder the files were named in.
    let folder = format!("{}/", dir.path().display());
    assert_eq!(memory, disk.replace(&folder, ""));
}

/// The playground in headless Chromium: every library effect compiles in the page to the WGSL
/// the CLI writes, byte for byte, and draws; a planted mistake shows the diagnostic the CLI
/// prints, at its line, marked in the editor. Needs the playground's wasm package
/// (`bash playground/build.sh`; `.ci/run` builds it) besides the browser.
#[test]
fn the_playground_compiles_and_draws_every_effect_in_chromium_as_the_cli() {
    use crate::browser::{missing_tool, unavailable};
    at_root();
    if let Some(what) = missing_tool() {
        unavailable(&what);
        return;
    }
    let pkg = std::env::var_os("EFFECTC_PLAYGROUND_PKG")
        .map(PathBuf::from)
        .unwrap_or_else(|| at_root().join("target/playground-pkg"));
    if !pkg.join("effectc_playground_bg.wasm").is_file() {
        unavailable(&format!(
            "the playground's wasm package in {} (build it with `bash playground/build.sh`)",
            pkg.display()
        ));
        return;
    }
    let dir = tempfile::tempdir().expect("temp dir");
    let root = dir.path().join("play");
    let (code, _, stderr) = crate::common::effectc(&[
        "playground",
        "-o",
        &root.to_string_lossy(),
        "--wasm",
        &pkg.to_string_lossy(),
    ]);
    assert_eq!(code, 0, "{stderr}");
    let wrong = crate::common::not_self_contained(&root);
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));

    // The mistake: a cube map sampled with a 2D coordinate, in the sky box's fragment stage.
    let fragment = std::fs::read_to_string("effects/skybox.frag").expect("skybox.frag");
    let planted = fragment.replace(
        "texture(skybox, direction)",
        "texture(skybox, direction.xy)",
    );
    assert_ne!(planted, fragment);
    let plant = dir.path().join("plant.json");
    let body = serde_json::json!({ "effect": "skybox", "editor": "fragment", "text": planted });
    std::fs::write(&plant, body.to_string()).expect("write the plant");
    let args = [root.as_os_str(), plant.as_os_str()];
    let Some(result) = crate::browser::run_script("tests/browser/playground.mjs", &args) else {
        return;
    };

    let mut failures = Vec::new();
    let library = crate::effects::library();
    for path in &library {
        let native = compile_effect(path, &Options::default()).expect("the library compiles");
        let name = native.bundle.name.clone();
        let page = &result["compiled"][&name];
        if page["ok"] != true {
            failures.push(format!(
                "{name} does not compile in the page:\n{}",
                page["rendered"]
            ));
            continue;
        }
        for shader in &native.bundle.shaders {
            let (_, bytes) = native
                .files
                .iter()
                .find(|(f, _)| *f == shader.wgsl)
                .expect("the bundle's WGSL file");
            let in_page = page["wgsl"][shader.stage.short()]
                .as_str()
                .unwrap_or_default();
            if in_page.as_bytes() != bytes.as_slice() {
                failures.push(format!(
                    "{name}: the page's {} WGSL differs from the CLI's",
                    shader.stage.short()
                ));
            }
        }
        let drawn = &result["drawn"][&name];
        if drawn["error"] != false {
            failures.push(format!("{name} is not drawn: {}", drawn["message"]));
            continue;
        }
        // Drawn: the frame is not one colour.
        let frame =
            std::fs::read(root.join("frames").join(format!("{name}.rgba"))).unwrap_or_default();
        let first = frame.get(..4).map(<[u8]>::to_vec).unwrap_or_default();
        let other = frame
            .chunks_exact(4)
            .filter(|p| *p != first.as_slice())
            .count();
        if other * 10 < frame.len() / 4 {
            failures.push(format!(
                "{name}: the frame is almost one colour ({other} other pixels)"
            ));
        }
    }

    // The CLI on the same mistake.
    let planted_dir = dir.path().join("planted");
    std::fs::create_dir_all(&planted_dir).expect("a folder");
    for f in ["skybox.ron", "skybox.vert"] {
        std::fs::copy(Path::new("effects").join(f), planted_dir.join(f)).expect("copy");
    }
    std::fs::write(planted_dir.join("skybox.frag"), &planted).expect("write");
    let (_, cli, _) = crate::common::effectc(&[
        "check",
        &planted_dir.join("skybox.ron").to_string_lossy(),
        "--message-format",
        "json",
    ]);
    let cli: serde_json::Value = serde_json::from_str(&cli).expect("the CLI's JSON");
    let first_error = |list: &serde_json::Value| {
        list.as_array()
            .and_then(|l| l.iter().find(|d| d["severity"] == "error"))
            .map(|d| {
                let at = d["labels"]
                    .as_array()
                    .and_then(|l| l.iter().find(|l| l["primary"] == true))
                    .map(|l| (l["line"].clone(), l["column"].clone()));
                (d["code"].clone(), d["message"].clone(), at)
            })
    };
    let page_error = first_error(&result["planted"]["diagnostics"]);
    let cli_error = first_error(&cli);
    assert!(
        cli_error.is_some(),
        "the CLI reports no error for the mistake: {cli}"
    );
    if page_error != cli_error {
        failures.push(format!(
            "the planted mistake: the page says {page_error:?}, the CLI {cli_error:?}"
        ));
    }
    let line = cli_error
        .and_then(|(_, _, at)| at)
        .and_then(|(l, _)| l.as_u64());
    let marked: Vec<u64> = result["marked"]
        .as_array()
        .map(|m| m.iter().filter_map(serde_json::Value::as_u64).collect())
        .unwrap_or_default();
    if !line.is_some_and(|l| marked.contains(&l)) {
        failures.push(format!(
            "the editor marks lines {marked:?}, not the error's line {line:?}"
        ));
    }

    // The README's walk-through: an edit of the sky box's fragment stage shows in the frame.
    let edited = &result["edited"];
    let (changed, pixels) = (edited["changed"].as_u64(), edited["pixels"].as_u64());
    if edited["ok"] != true || changed.zip(pixels).is_none_or(|(c, p)| c * 2 <= p) {
        failures.push(format!(
            "swapping the sky's colours in skybox.frag: {edited}"
        ));
    }

    let mut times: Vec<f64> = result["times"]
        .as_array()
        .map(|t| t.iter().filter_map(serde_json::Value::as_f64).collect())
        .unwrap_or_default();
    times.sort_by(f64::total_cmp);
    eprintln!(
        "playground: {} effects compiled and drawn in Chromium; started in {} ms; `texture` compiles in the page in {:.2} ms (median of {})",
        library.len(),
        result["startMs"],
        times.get(times.len() / 2).copied().unwrap_or(f64::NAN),
        times.len()
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
