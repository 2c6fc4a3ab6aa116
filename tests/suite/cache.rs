//! The output folder's cache and concurrent compiles into one folder.

use std::path::Path;
use std::process::Command;

use crate::common::{at_root, effectc};

fn library() -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(at_root().join("effects"))
        .expect("effects")
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

fn compile_into(dir: &Path, extra: &[&str]) -> (u8, String) {
    let out = dir.to_string_lossy().into_owned();
    let mut args = vec!["compile"];
    args.extend_from_slice(extra);
    let lib = library();
    args.extend(lib.iter().map(String::as_str));
    args.extend(["-o", &out]);
    let (code, _, err) = effectc(&args);
    (code, err)
}

/// Every file of a folder (not the cache), by name.
fn outputs(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .expect("outputs")
        .filter_map(|e| e.ok())
        .filter(|e| e.path().is_file())
        .map(|e| {
            (
                e.file_name().to_string_lossy().into_owned(),
                std::fs::read(e.path()).expect("read"),
            )
        })
        .collect();
    v.sort();
    v
}

#[test]
fn an_unchanged_library_is_not_compiled_again() {
    let dir = tempfile::tempdir().expect("temp dir");
    let (code, err) = compile_into(dir.path(), &[]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("13 of 13 compiled\n"), "{err}");
    let first = outputs(dir.path());
    let (_, err) = compile_into(dir.path(), &[]);
    assert!(
        err.contains("13 of 13 compiled (13 unchanged, not compiled again)"),
        "{err}"
    );

    // An edited output is detected and rebuilt.
    std::fs::write(dir.path().join("texture.frag.wgsl"), "garbage").expect("write");
    let (_, err) = compile_into(dir.path(), &[]);
    assert!(err.contains("(12 unchanged"), "{err}");
    // A corrupted cache entry too.
    let cache = dir.path().join(effectc_compiler::cache::CACHE_DIR);
    let entry = std::fs::read_dir(&cache)
        .expect("cache")
        .flatten()
        .next()
        .expect("an entry")
        .path();
    std::fs::write(&entry, "not a manifest (").expect("write");
    let (_, err) = compile_into(dir.path(), &[]);
    assert!(err.contains("(12 unchanged"), "{err}");
    assert_eq!(
        outputs(dir.path()),
        first,
        "rebuilt outputs are the same bytes"
    );
    // An entry naming a device as an input (reading /dev/zero would never end) is not
    // trusted either: the device is not read, the entry is stale, the effect is rebuilt.
    #[cfg(unix)]
    {
        let text = std::fs::read_to_string(&entry).expect("entry");
        let start = text.find("inputs: [\n        (\"").expect("an input") + 20;
        let end = start + text[start..].find('"').expect("path end");
        std::fs::write(
            &entry,
            format!("{}/dev/zero{}", &text[..start], &text[end..]),
        )
        .expect("write");
        let (_, err) = compile_into(dir.path(), &[]);
        assert!(err.contains("(12 unchanged"), "{err}");
    }
    // --force compiles everything; --sync writes the same files, synced.
    let (_, err) = compile_into(dir.path(), &["--force"]);
    assert!(err.contains("13 of 13 compiled\n"), "{err}");
    let listing = |d: &Path| {
        let mut names: Vec<_> = std::fs::read_dir(d)
            .expect("list")
            .map(|e| e.expect("entry").file_name())
            .collect();
        names.sort();
        names
    };
    let before = listing(dir.path());
    let (_, err) = compile_into(dir.path(), &["--force", "--sync"]);
    assert!(err.contains("13 of 13 compiled\n"), "{err}");
    assert_eq!(listing(dir.path()), before);
}

#[test]
fn a_changed_input_is_compiled_again() {
    let src = tempfile::tempdir().expect("temp dir");
    for f in ["texture.ron", "texture.vert", "texture.frag"] {
        std::fs::copy(at_root().join("effects").join(f), src.path().join(f)).expect("copy");
    }
    let out = tempfile::tempdir().expect("temp dir");
    let effect = src
        .path()
        .join("texture.ron")
        .to_string_lossy()
        .into_owned();
    let o = out.path().to_string_lossy().into_owned();
    let run = || effectc(&["compile", &effect, &effect, "-o", &o]).2;
    run();
    assert!(run().contains("(2 unchanged"));
    let frag = src.path().join("texture.frag");
    let text = std::fs::read_to_string(&frag).expect("read");
    std::fs::write(
        &frag,
        text.replace("texture(diffuseMap, uv)", "texture(diffuseMap, uv * 2.0)"),
    )
    .expect("write");
    let err = run();
    assert!(
        err.contains("2 of 2 compiled\n") || err.contains("(1 unchanged"),
        "{err}"
    );
    let wgsl = std::fs::read_to_string(out.path().join("texture.frag.wgsl")).expect("wgsl");
    assert!(wgsl.contains("2f"), "the new source was compiled: {wgsl}");
}

/// A rebuild whose output did not change leaves the file in place with a new modification
/// time (so make-style tools see it made now); changed bytes, and a link where the file was,
/// are replaced by a new file.
#[test]
fn an_output_that_holds_the_bytes_is_kept_with_a_new_time() {
    use std::time::{Duration, SystemTime};
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("a.wgsl");
    let write = |bytes: &[u8]| {
        effectc_compiler::bundle::write_atomically(
            dir.path(),
            &[("a.wgsl".to_string(), bytes.to_vec())],
            effectc_compiler::bundle::Durability::Synced,
        )
        .expect("write")
    };
    write(b"one");
    let long_ago = SystemTime::UNIX_EPOCH + Duration::from_secs(1_000_000_000);
    std::fs::File::options()
        .write(true)
        .open(&path)
        .and_then(|f| f.set_modified(long_ago))
        .expect("set the time");
    #[cfg(unix)]
    let inode =
        |p: &Path| std::os::unix::fs::MetadataExt::ino(&std::fs::metadata(p).expect("meta"));
    #[cfg(unix)]
    let before = inode(&path);
    write(b"one");
    let modified = std::fs::metadata(&path)
        .and_then(|m| m.modified())
        .expect("time");
    assert!(modified > long_ago, "the kept file has a new time");
    #[cfg(unix)]
    assert_eq!(inode(&path), before, "the same file, not a new one");

    write(b"two");
    assert_eq!(std::fs::read(&path).expect("read"), b"two");

    #[cfg(unix)]
    {
        let elsewhere = dir.path().join("elsewhere");
        std::fs::write(&elsewhere, b"two").expect("write");
        std::fs::remove_file(&path).expect("remove");
        std::os::unix::fs::symlink(&elsewhere, &path).expect("symlink");
        write(b"two");
        let meta = std::fs::symlink_metadata(&path).expect("meta");
        assert!(meta.file_type().is_file(), "the link is replaced by a file");
    }
    let leftovers: Vec<_> = walk(dir.path())
        .into_iter()
        .filter(|p| p.ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "temporary files left: {leftovers:?}");
}

/// The body of the concurrency test's child processes, which run this test binary with
/// `EFFECTC_CHILD_ARGS` set: they run effectc with those arguments and exit with its code.
/// Run on its own (without the variable) it checks what each child does once: the compile
/// the children race, alone, writes every bundle and succeeds.
#[test]
fn child_process_runs_effectc() {
    let Some(args) = std::env::var_os("EFFECTC_CHILD_ARGS") else {
        let dir = tempfile::tempdir().expect("temp dir");
        let (code, err) = compile_into(dir.path(), &["--force"]);
        assert_eq!(code, 0, "{err}");
        let bundles = outputs(dir.path())
            .iter()
            .filter(|(name, _)| name.ends_with(".bundle.ron"))
            .count();
        assert_eq!(bundles, library().len(), "{err}");
        return;
    };
    let args: Vec<String> = args
        .to_string_lossy()
        .split('\u{1f}')
        .map(String::from)
        .collect();
    let code = effectc(&args.iter().map(String::as_str).collect::<Vec<_>>()).0;
    std::process::exit(i32::from(code));
}

#[test]
fn concurrent_compiles_into_one_folder_never_corrupt_it() {
    let dir = tempfile::tempdir().expect("temp dir");
    let expected = {
        let alone = tempfile::tempdir().expect("temp dir");
        compile_into(alone.path(), &[]);
        outputs(alone.path())
    };
    let exe = std::env::current_exe().expect("the test binary");
    let out = dir.path().to_string_lossy().into_owned();
    let mut args = vec!["compile".to_string(), "--force".into()];
    args.extend(library());
    args.extend(["-o".into(), out]);
    let joined = args.join("\u{1f}");
    for round in 0..2 {
        let children: Vec<_> = (0..4)
            .map(|_| {
                Command::new(&exe)
                    .args([
                        "--exact",
                        "cache::child_process_runs_effectc",
                        "--test-threads=1",
                        "-q",
                    ])
                    .env("EFFECTC_CHILD_ARGS", &joined)
                    .current_dir(at_root())
                    .spawn()
                    .expect("spawn")
            })
            .collect();
        for mut c in children {
            let status = c.wait().expect("wait");
            assert!(
                status.success(),
                "a child failed in round {round}: {status}"
            );
        }
        assert_eq!(
            outputs(dir.path()),
            expected,
            "round {round}: every output whole and right"
        );
        let leftovers: Vec<_> = walk(dir.path())
            .into_iter()
            .filter(|p| p.ends_with(".tmp"))
            .collect();
        assert!(leftovers.is_empty(), "temporary files left: {leftovers:?}");
    }
    // The cache the racing writers left is consistent.
    let (_, err) = compile_into(dir.path(), &[]);
    assert!(err.contains("(13 unchanged"), "{err}");
}

fn walk(dir: &Path) -> Vec<String> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).into_iter().flatten().flatten() {
        let p = e.path();
        if p.is_dir() {
            out.extend(walk(&p));
        } else {
            out.push(p.to_string_lossy().into_owned());
        }
    }
    out
}
