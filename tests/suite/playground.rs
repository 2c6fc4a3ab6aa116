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
            let text = String::from_utf8_lossy(bytes).replace("texture(skybox, direction)", "texture(skybox, direction.xy)");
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
