//! The command line's conventions: `--version` names the naga and wgpu it is built against,
//! and shell completions are generated.

use crate::common::{at_root, effectc};

/// The version of a package in Cargo.lock.
fn locked(name: &str) -> String {
    let lock = std::fs::read_to_string(at_root().join("Cargo.lock")).expect("Cargo.lock");
    let at = lock
        .find(&format!("name = \"{name}\"\nversion = \""))
        .unwrap_or_else(|| panic!("{name} in Cargo.lock"));
    let rest = &lock[at..];
    let v = rest.lines().nth(1).expect("a version line");
    v.trim_start_matches("version = \"")
        .trim_end_matches('"')
        .to_string()
}

#[test]
fn version_names_the_naga_and_wgpu_it_is_built_against() {
    let (code, out, _) = effectc(&["--version"]);
    assert_eq!(code, 0);
    let expected = format!(
        "effectc {} (naga {}, wgpu {})",
        locked("effectc"),
        locked("naga"),
        locked("wgpu")
    );
    assert_eq!(out.trim(), expected);
}

#[test]
fn completions_are_generated_for_each_shell() {
    for (shell, marker) in [
        ("bash", "_effectc()"),
        ("zsh", "#compdef effectc"),
        ("fish", "complete -c effectc"),
        ("powershell", "Register-ArgumentCompleter"),
        ("elvish", "edit:completion:arg-completer[effectc]"),
    ] {
        let (code, out, err) = effectc(&["completions", shell]);
        assert_eq!(code, 0, "{shell}: {err}");
        assert!(
            out.contains(marker),
            "{shell}: {}",
            &out[..out.len().min(300)]
        );
        for sub in ["compile", "render", "accuracy", "completions"] {
            assert!(out.contains(sub), "{shell} completes `{sub}`");
        }
    }
    let (code, _, _) = effectc(&["completions", "tcsh"]);
    assert_eq!(code, 2, "an unknown shell is a usage error");
}

/// A scene whose one object's effect does not compile: `texture.ron` with its fragment stage
/// calling a function that does not exist.
fn scene_with_a_broken_effect(dir: &std::path::Path) -> std::path::PathBuf {
    for f in ["texture.ron", "texture.vert", "texture.frag"] {
        std::fs::copy(at_root().join("effects").join(f), dir.join(f)).expect("copy");
    }
    let frag = std::fs::read_to_string(dir.join("texture.frag")).expect("frag");
    std::fs::write(
        dir.join("texture.frag"),
        frag.replace("texture(", "textur("),
    )
    .expect("write");
    let scene = std::fs::read_to_string(at_root().join("effects/scenes/texture.ron"))
        .expect("scene")
        .replace("\"../texture.ron\"", "\"texture.ron\"");
    let path = dir.join("broken.ron");
    std::fs::write(&path, scene).expect("write");
    path
}

/// The one JSON value a command printed on stdout (nothing else there).
fn only_json(out: &str) -> serde_json::Value {
    assert_eq!(out.trim().lines().count(), 1, "one line of JSON: {out}");
    serde_json::from_str(out.trim()).unwrap_or_else(|e| panic!("{e}: {out}"))
}

#[test]
fn render_and_accuracy_honour_message_format_json() {
    if crate::render::gpu().is_none() {
        return;
    }
    let dir = tempfile::tempdir().expect("temp dir");
    let scene = scene_with_a_broken_effect(dir.path());
    let png = dir.path().join("frame.png").display().to_string();
    let s = scene.display().to_string();
    // Lenient: the frame is written without the object, which is listed with the compiler's
    // diagnostics as objects, not as rendered text; exit 1 so that CI notices.
    let (code, out, err) = effectc(&["render", &s, "-o", &png, "--message-format", "json"]);
    assert_eq!(code, 1, "{err}");
    let v = only_json(&out);
    assert_eq!(v["command"], "render");
    let left = &v["left_out"][0];
    assert_eq!(left["object"], "cube");
    let d = &left["diagnostics"][0];
    assert!(
        d["code"].as_str().is_some_and(|c| c.starts_with('E')),
        "{v}"
    );
    assert!(d["labels"][0]["line"].as_u64().is_some(), "{v}");
    assert!(err.is_empty(), "nothing on stderr in JSON mode: {err}");
    // Strict: no frame, and the error with the same diagnostics.
    let (code, out, _) = effectc(&[
        "render",
        &s,
        "-o",
        &png,
        "--strict",
        "--message-format",
        "json",
    ]);
    assert_eq!(code, 1);
    let v = only_json(&out);
    assert!(
        v["error"]
            .as_str()
            .is_some_and(|e| e.contains("does not compile")),
        "{v}"
    );
    assert_eq!(v["diagnostics"][0]["code"], d["code"]);
    // The ladder: its rows, frontier and recommendation.
    let out_dir = dir.path().join("ladder").display().to_string();
    let texture = at_root()
        .join("effects/scenes/texture.ron")
        .display()
        .to_string();
    let (code, out, err) = effectc(&[
        "accuracy",
        &texture,
        "-o",
        &out_dir,
        "--frames",
        "1",
        "--samples",
        "2",
        "--message-format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v = only_json(&out);
    let rows = v["rows"].as_array().expect("rows");
    assert!(rows.iter().any(|r| r["setting"] == "ewa8"), "{v}");
    let recommended = v["recommended"].as_str().expect("a recommendation");
    assert!(rows.iter().any(|r| r["setting"] == recommended));
    assert!(v["pareto"].as_array().is_some_and(|p| !p.is_empty()));
}

#[test]
fn cargo_install_gives_a_working_effectc() {
    // Into a temporary root; a debug build in the suite's own target folder (cargo holds its
    // lock only while it builds, not while the tests run), so it reuses what the suite built.
    let root = tempfile::tempdir().expect("temp dir");
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map_or_else(|| at_root().join("target"), std::path::PathBuf::from);
    let status = std::process::Command::new(cargo)
        .args([
            "install", "--quiet", "--debug", "--locked", "--path", "cli", "--root",
        ])
        .arg(root.path())
        .env("CARGO_TARGET_DIR", &target)
        .current_dir(at_root())
        .status()
        .expect("cargo runs");
    assert!(
        status.success(),
        "cargo install --path cli failed: {status}"
    );
    let exe = root
        .path()
        .join("bin")
        .join(format!("effectc{}", std::env::consts::EXE_SUFFIX));
    let run = |args: &[&str]| {
        std::process::Command::new(&exe)
            .args(args)
            .current_dir(at_root())
            .output()
            .expect("the installed effectc runs")
    };
    let version = run(&["--version"]);
    assert!(version.status.success());
    assert!(String::from_utf8_lossy(&version.stdout).contains("(naga "));
    let check = run(&["check", "effects/texture.ron", "effects/skybox.ron"]);
    assert!(
        check.status.success(),
        "{}",
        String::from_utf8_lossy(&check.stderr)
    );
    // The playground command carries its page inside the binary.
    let dir = tempfile::tempdir().expect("temp dir");
    let page = run(&[
        "playground",
        "-o",
        &dir.path().display().to_string(),
        "--wasm",
        "/nonexistent",
    ]);
    let text = String::from_utf8_lossy(&page.stderr);
    assert!(!text.contains("panicked"), "{text}");
}

/// The body of the watch test's child process (this test binary run with
/// `EFFECTC_WATCH_ARGS`): `effectc watch` with the process's own stdout, which the test reads
/// line by line. Run on its own it checks that a watch with nothing to watch is a usage error.
#[test]
fn watch_child_process() {
    let Some(args) = std::env::var_os("EFFECTC_WATCH_ARGS") else {
        let (code, _, err) = effectc(&["watch"]);
        assert_eq!(code, 2, "{err}");
        return;
    };
    let mut all = vec!["effectc".to_string()];
    all.extend(args.to_string_lossy().split('\u{1f}').map(String::from));
    let code = effectc::run(all, &mut std::io::stdout(), &mut std::io::stderr(), false);
    std::process::exit(i32::from(code));
}

/// Runs `effectc watch ARGS` as a child process (see [`watch_child_process`]): the child, its
/// round lines (`round …` or, with JSON, `{…}`) as they come, and its whole stderr once it ends.
fn spawn_watch(
    args: &[String],
) -> (
    std::process::Child,
    std::sync::mpsc::Receiver<String>,
    std::thread::JoinHandle<String>,
) {
    use std::io::BufRead as _;
    let mut child = std::process::Command::new(std::env::current_exe().expect("test binary"))
        .args([
            "--exact",
            "cli::watch_child_process",
            "--test-threads=1",
            "--nocapture",
            "-q",
        ])
        .env("EFFECTC_WATCH_ARGS", args.join("\u{1f}"))
        .current_dir(at_root())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("spawn");
    let (tx, rx) = std::sync::mpsc::channel();
    let stdout = child.stdout.take().expect("stdout");
    std::thread::spawn(move || {
        for line in std::io::BufReader::new(stdout)
            .lines()
            .map_while(Result::ok)
        {
            if (line.starts_with("round ") || line.starts_with('{')) && tx.send(line).is_err() {
                break;
            }
        }
    });
    let stderr = child.stderr.take().expect("stderr");
    let errors = std::thread::spawn(move || {
        let mut text = String::new();
        let _ = std::io::Read::read_to_string(&mut std::io::BufReader::new(stderr), &mut text);
        text
    });
    (child, rx, errors)
}

#[test]
fn watch_in_json_follows_a_broken_include_and_its_folder_deleted_and_restored() {
    // The effect in `fx/`; its include in `lib/`, broken from the start: the first round fails,
    // and only the failed compile's sources say that `lib/` is worth watching.
    let dir = tempfile::tempdir().expect("temp dir");
    let (root, d, lib) = (dir.path(), dir.path().join("fx"), dir.path().join("lib"));
    std::fs::create_dir_all(&d).expect("fx");
    std::fs::create_dir_all(&lib).expect("lib");
    std::fs::write(root.join(".effectc-root"), "").expect("root marker");
    for f in ["texture.vert", "texture.ron"] {
        std::fs::copy(at_root().join("effects").join(f), d.join(f)).expect("copy");
    }
    std::fs::write(
        d.join("texture.frag"),
        "#version 150\n#include \"../lib/tint.glsl\"\nin vec2 uv;\nuniform sampler2D diffuseMap;\nout vec4 fragColor;\nvoid main()\n{\n    fragColor = tint(texture(diffuseMap, uv));\n}\n",
    )
    .expect("frag");
    let (good, broken) = (
        "vec4 tint(vec4 c) { return c; }\n",
        "vec4 tint(vec4 c) { return c * ; }\n",
    );
    let tint = lib.join("tint.glsl");
    std::fs::write(&tint, broken).expect("include");
    let args = [
        "watch".to_string(),
        d.join("texture.ron").display().to_string(),
        "-o".into(),
        d.join("out").display().to_string(),
        "--message-format".into(),
        "json".into(),
    ];
    let (mut child, rx, errors) = spawn_watch(&args);
    let next = |what: &str| -> serde_json::Value {
        let line = rx
            .recv_timeout(std::time::Duration::from_secs(90))
            .unwrap_or_else(|_| panic!("no round line after {what}"));
        serde_json::from_str(&line).unwrap_or_else(|e| panic!("not JSON ({e}): {line}"))
    };
    let counts = |r: &serde_json::Value| {
        let n = |k: &str| r[k].as_u64().unwrap_or(u64::MAX);
        (n("round"), n("compiled"), n("unchanged"), n("failed"))
    };
    let first = next("starting");
    assert_eq!(counts(&first), (1, 0, 0, 1), "{first}");
    assert!(first["rendered"].is_null(), "{first}");
    let diagnostics = first["diagnostics"].as_array().expect("diagnostics");
    let error = diagnostics.first().expect("the failed round's diagnostics");
    assert_eq!(error["severity"], "error", "{error}");
    let file = error["labels"][0]["file"].as_str().unwrap_or_default();
    assert!(file.ends_with("tint.glsl"), "{error}");

    std::fs::write(&tint, good).expect("fix");
    let fixed = next("the include's fix");
    assert_eq!(counts(&fixed), (2, 1, 0, 0), "{fixed}");
    assert_eq!(fixed["diagnostics"], serde_json::json!([]), "{fixed}");
    assert!(d.join("out/texture.frag.wgsl").is_file());

    // `lib/` deleted (its watch goes with it), then restored: the watch must see it come back.
    std::fs::remove_dir_all(&lib).expect("remove lib");
    let gone = next("the folder's removal");
    assert_eq!(counts(&gone).3, 1, "the include is missing: {gone}");
    // A round may also start between the folder's creation and its file's: wait for the one
    // that finds the include again (the same text as compiled last: nothing to compile).
    std::fs::create_dir_all(&lib).expect("restore lib");
    std::fs::write(&tint, good).expect("restore the include");
    let mut back = next("the folder's return");
    while counts(&back).3 != 0 {
        back = next("the include's return");
    }
    assert_eq!(counts(&back).2, 1, "{back}");
    // And `lib/` is watched again: an edit of the include compiles.
    std::fs::write(&tint, "vec4 tint(vec4 c) { return c.bgra; }\n").expect("edit");
    let edited = next("the restored include's edit");
    assert_eq!(counts(&edited).1, 1, "{edited}");
    let _ = child.kill();
    let _ = child.wait();
    let errors = errors.join().unwrap_or_default();
    assert!(
        !errors.contains("error["),
        "diagnostics went to stdout, not stderr: {errors}"
    );
}

#[test]
fn watch_survives_a_broken_edit_and_recompiles_on_the_fix() {
    let Some(_) = crate::render::gpu() else {
        return;
    };
    let dir = tempfile::tempdir().expect("temp dir");
    // The effect in `fx/`, the include it reads in `lib/` beside it: a folder the watch learns of
    // only from what the compile read.
    let (root, d, lib) = (dir.path(), dir.path().join("fx"), dir.path().join("lib"));
    std::fs::create_dir_all(&d).expect("fx");
    std::fs::create_dir_all(&lib).expect("lib");
    std::fs::write(root.join(".effectc-root"), "").expect("root marker");
    std::fs::copy(
        at_root().join("effects/texture.vert"),
        d.join("texture.vert"),
    )
    .expect("copy");
    std::fs::copy(at_root().join("effects/texture.ron"), d.join("texture.ron")).expect("copy");
    let good = "#version 150\n#include \"../lib/tint.glsl\"\nin vec2 uv;\nuniform sampler2D diffuseMap;\nout vec4 fragColor;\nvoid main()\n{\n    fragColor = tint(texture(diffuseMap, uv));\n}\n";
    std::fs::write(d.join("texture.frag"), good).expect("frag");
    std::fs::write(lib.join("tint.glsl"), "vec4 tint(vec4 c) { return c; }\n").expect("include");
    let scene = std::fs::read_to_string(at_root().join("effects/scenes/texture.ron"))
        .expect("scene")
        .replace("\"../texture.ron\"", "\"texture.ron\"");
    std::fs::write(d.join("scene.ron"), scene).expect("scene");
    let (out, frame) = (d.join("out"), d.join("frame.png"));
    // Compiled once before the watch starts: its first round finds the cache up to date and
    // compiles nothing, and must still follow the include.
    let effect = d.join("texture.ron").display().to_string();
    let (code, _, err) = effectc(&["compile", &effect, "-o", &out.display().to_string()]);
    assert_eq!(code, 0, "{err}");
    let args = [
        "watch".to_string(),
        effect,
        "-o".into(),
        out.display().to_string(),
        "--render".into(),
        d.join("scene.ron").display().to_string(),
        "--frame".into(),
        frame.display().to_string(),
    ];
    let (mut child, rx, errors) = spawn_watch(&args);
    let next = |what: &str| {
        rx.recv_timeout(std::time::Duration::from_secs(90))
            .unwrap_or_else(|_| panic!("no round line after {what}"))
    };
    let wgsl = || std::fs::read(out.join("texture.frag.wgsl")).expect("the WGSL");
    let first = next("starting");
    assert!(
        first.contains("0 compiled, 1 unchanged") && first.contains("rendered"),
        "{first}"
    );
    let (wgsl_good, frame_good) = (wgsl(), std::fs::read(&frame).expect("the frame"));
    // A broken edit: the round fails, the outputs and the frame stay, the watch goes on.
    std::fs::write(
        d.join("texture.frag"),
        good.replace("texture(diffuseMap", "textur(diffuseMap"),
    )
    .expect("break");
    let broken = next("the broken edit");
    assert!(
        broken.contains("1 failed") && broken.contains("last good outputs kept"),
        "{broken}"
    );
    assert_eq!(wgsl(), wgsl_good);
    assert_eq!(std::fs::read(&frame).expect("the frame"), frame_good);
    // The fix restores what was compiled last (the cache knows it: nothing to compile), and
    // the frame is drawn again; then an edit of the include compiles the effect again.
    std::fs::write(d.join("texture.frag"), good).expect("fix");
    let fixed = next("the fix");
    assert!(
        fixed.contains("0 failed") && fixed.contains("rendered"),
        "{fixed}"
    );
    assert_eq!(wgsl(), wgsl_good, "the fixed stage is the first one again");
    std::fs::write(
        lib.join("tint.glsl"),
        "vec4 tint(vec4 c) { return c * vec4(1.0, 0.2, 0.2, 1.0); }\n",
    )
    .expect("include");
    let tinted = next("the include's edit");
    assert!(
        tinted.contains("1 compiled") && tinted.contains("rendered"),
        "{tinted}"
    );
    assert_ne!(wgsl(), wgsl_good);
    assert_ne!(std::fs::read(&frame).expect("the frame"), frame_good);
    let _ = child.kill();
    let _ = child.wait();
    let errors = errors.join().unwrap_or_default();
    assert!(errors.contains("Unknown function 'textur'"), "{errors}");
}

#[test]
fn render_via_gl_draws_the_frame_opengl_draws_and_compare_writes_the_difference() {
    if crate::render::gpu().is_none() {
        return;
    }
    let dir = tempfile::tempdir().expect("temp dir");
    let scene = at_root()
        .join("effects/scenes/bump_map.ron")
        .display()
        .to_string();
    let png = dir.path().join("frame.png");
    let p = png.display().to_string();
    let (code, out, err) = effectc(&["render", &scene, "-o", &p, "--via", "gl"]);
    if err.contains("OpenGL through EGL needs") && !crate::common::adapter_required() {
        eprintln!("skipped: {err}");
        return;
    }
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("OpenGL 4.5 (Compatibility Profile)"), "{out}");
    let frame = image::open(&png).expect("the frame is a PNG").to_rgba8();
    assert_eq!(frame.dimensions(), (256, 256));

    let (code, out, err) = effectc(&[
        "render",
        &scene,
        "-o",
        &p,
        "--compare",
        "--message-format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v = only_json(&out);
    let c = &v["compare"];
    assert!(c["flip_mean"].as_f64().is_some_and(|f| f < 0.01), "{v}");
    assert!(
        c["max_difference"].as_f64().is_some_and(|m| m <= 8.0),
        "{v}"
    );
    for name in ["frame.png", "frame.gl.png", "frame.diff.png"] {
        let f = image::open(dir.path().join(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!((f.width(), f.height()), (256, 256), "{name}");
    }
}
