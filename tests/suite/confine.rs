//! Confinement: effects, shaders, scenes and bundles read only below their root folder, unless
//! `--allow-outside`; a refusal names the path and the rule, exits 1, and never shows the
//! refused file's contents. (The bad corpus has one case per rule for shaders, too.)

use std::path::Path;

use crate::common::{at_root, effectc};

/// What every refused file holds: it must never appear in a message.
const SECRET: &str = "SECRET-CONTENTS-7f3a";

/// A folder `lib/` holding an effect whose fragment stage is `fragment`, and `secret/`
/// beside it holding `key.frag` (the secret) and `key.png` (not an image).
fn layout(fragment: &str) -> tempfile::TempDir {
    at_root();
    let dir = tempfile::tempdir().expect("temp dir");
    let lib = dir.path().join("lib");
    let secret = dir.path().join("secret");
    std::fs::create_dir_all(&lib).expect("lib");
    std::fs::create_dir_all(&secret).expect("secret");
    for f in ["texture.vert", "texture.frag"] {
        std::fs::copy(at_root().join("effects").join(f), lib.join(f)).expect("copy");
    }
    let effect = std::fs::read_to_string(at_root().join("effects/texture.ron"))
        .expect("effect")
        .replace("File(\"texture.frag\")", &format!("File(\"{fragment}\")"));
    std::fs::write(lib.join("fx.ron"), effect).expect("write effect");
    std::fs::write(secret.join("key.frag"), format!("{SECRET}\n")).expect("secret");
    std::fs::write(secret.join("key.png"), format!("{SECRET}\n")).expect("secret");
    dir
}

fn check(effect: &Path, extra: &[&str]) -> (u8, String) {
    let p = effect.to_string_lossy();
    let mut args = vec!["check"];
    args.extend_from_slice(extra);
    args.push(&p);
    let (code, _, err) = effectc(&args);
    (code, err)
}

#[cfg(unix)]
fn symlink(target: &Path, link: &Path) {
    std::os::unix::fs::symlink(target, link).expect("symlink");
}

#[test]
fn a_stage_file_outside_the_effects_folder_is_refused_by_each_rule() {
    let cases = [
        ("../secret/key.frag", "`..` steps leave the root folder"),
        ("/etc/passwd", "absolute paths are not allowed"),
        #[cfg(unix)]
        (
            "link/key.frag",
            "a symlink on the way leads outside the root folder",
        ),
        // By its text `inner/..` is `lib` again; the system goes up from where the link leads.
        #[cfg(unix)]
        (
            "inner/../key.frag",
            "a symlink on the way leads outside the root folder",
        ),
    ];
    for (written, rule) in cases {
        let dir = layout(written);
        #[cfg(unix)]
        {
            symlink(&dir.path().join("secret"), &dir.path().join("lib/link"));
            std::fs::create_dir_all(dir.path().join("secret/inner")).expect("inner");
            symlink(
                &dir.path().join("secret/inner"),
                &dir.path().join("lib/inner"),
            );
        }
        let (code, err) = check(&dir.path().join("lib/fx.ron"), &[]);
        assert_eq!(code, 1, "{written}: {err}");
        assert!(err.contains("error[E0030]"), "{written}: {err}");
        assert!(
            err.contains(&format!("`{written}`")),
            "names the path: {err}"
        );
        assert!(err.contains(rule), "names the rule ({rule}): {err}");
        assert!(
            err.contains("--allow-outside"),
            "says how to allow it: {err}"
        );
        assert!(!err.contains(SECRET), "never shows the contents: {err}");
    }
}

#[test]
fn allow_outside_reads_the_file() {
    let dir = layout("../secret/key.frag");
    // Allowed, the secret is read and is not GLSL: a syntax error, not a confinement error.
    let (code, err) = check(&dir.path().join("lib/fx.ron"), &["--allow-outside"]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("E0010") && !err.contains("E0030"), "{err}");
    // And a real shader outside compiles.
    std::fs::copy(
        at_root().join("effects/texture.frag"),
        dir.path().join("secret/key.frag"),
    )
    .expect("copy");
    let (code, err) = check(&dir.path().join("lib/fx.ron"), &["--allow-outside"]);
    assert_eq!(code, 0, "{err}");
}

#[test]
fn a_root_marker_widens_the_root_to_its_folder() {
    let dir = layout("../shared/key.frag");
    let shared = dir.path().join("lib/shared");
    std::fs::create_dir_all(&shared).expect("shared");
    std::fs::copy(
        at_root().join("effects/texture.frag"),
        shared.join("key.frag"),
    )
    .expect("copy");
    let sub = dir.path().join("lib/sub");
    std::fs::create_dir_all(&sub).expect("sub");
    std::fs::copy(
        at_root().join("effects/texture.vert"),
        sub.join("texture.vert"),
    )
    .expect("copy");
    std::fs::rename(dir.path().join("lib/fx.ron"), sub.join("fx.ron")).expect("move");
    // lib/sub/fx.ron names ../shared/key.frag: outside lib/sub, its own folder…
    let (code, err) = check(&sub.join("fx.ron"), &[]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("E0030"), "{err}");
    // …inside lib, once lib holds the marker. The secret beside lib stays out of reach.
    std::fs::write(dir.path().join("lib/.effectc-root"), "").expect("marker");
    let (code, err) = check(&sub.join("fx.ron"), &[]);
    assert_eq!(code, 0, "{err}");
}

#[test]
fn an_include_outside_is_refused_and_names_the_include() {
    let dir = layout("texture.frag");
    let frag = dir.path().join("lib/texture.frag");
    let text = std::fs::read_to_string(&frag).expect("frag");
    let text = text.replacen("\nuniform", "\n#include \"../secret/key.frag\"\nuniform", 1);
    std::fs::write(&frag, text).expect("write");
    let (code, err) = check(&dir.path().join("lib/fx.ron"), &[]);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("E0030") && err.contains("included here"),
        "{err}"
    );
    assert!(!err.contains(SECRET), "{err}");
}

#[test]
fn the_cache_does_not_skip_an_effect_that_reads_outside() {
    // Compiled with --allow-outside, then without: the cache entry's options differ, so the
    // effect is compiled again and refused rather than skipped as unchanged.
    let dir = layout("../secret/key.frag");
    std::fs::copy(
        at_root().join("effects/texture.frag"),
        dir.path().join("secret/key.frag"),
    )
    .expect("copy");
    let out = dir.path().join("out");
    let effect = dir.path().join("lib/fx.ron");
    let args = |allow: bool| {
        let mut a = vec![
            "compile".to_string(),
            effect.to_string_lossy().into_owned(),
            "-o".into(),
            out.to_string_lossy().into_owned(),
        ];
        if allow {
            a.push("--allow-outside".into());
        }
        a
    };
    let run = |a: Vec<String>| effectc(&a.iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(run(args(true)).0, 0);
    let (code, _, err) = run(args(false));
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("E0030"), "{err}");
}

/// A scene in `scenes/` beside `lib/` (the effect), `secret/` and, where asked, a marker in the
/// top folder; `texture` is the scene's texture source.
fn scene_layout(
    effect: &str,
    texture: &str,
    marker: bool,
) -> (tempfile::TempDir, std::path::PathBuf) {
    let dir = layout("texture.frag");
    std::fs::copy(
        at_root().join("effects/texture.frag"),
        dir.path().join("lib/texture.frag"),
    )
    .expect("copy");
    let scenes = dir.path().join("scenes");
    std::fs::create_dir_all(&scenes).expect("scenes");
    if marker {
        std::fs::write(dir.path().join(".effectc-root"), "").expect("marker");
    }
    let scene = format!(
        r#"Scene(
    output: (width: 16, height: 16),
    camera: (position: (2.0, 2.0, 2.0), target: (0.0, 0.0, 0.0)),
    objects: [(name: "crate", mesh: Cube(size: 1.0), effect: "{effect}", textures: {{ 0: {texture} }})],
)"#
    );
    let path = scenes.join("scene.ron");
    std::fs::write(&path, scene).expect("scene");
    (dir, path)
}

/// `effectc render --reference` (CPU only: confinement is checked before anything renders).
fn render_reference(scene: &Path, extra: &[&str]) -> (u8, String) {
    let png = scene.with_extension("png");
    let (s, p) = (scene.to_string_lossy(), png.to_string_lossy());
    let mut args = vec!["render", "--reference", "--samples", "1", &s, "-o", &p];
    args.extend_from_slice(extra);
    let (code, _, err) = effectc(&args);
    (code, err)
}

#[test]
fn a_scene_reads_only_below_its_root() {
    let grid = "Procedural(Grid(size: 8, cells: 2))";
    // The effect one folder up: refused without a marker, rendered with one.
    let (_d, scene) = scene_layout("../lib/fx.ron", grid, false);
    let (code, err) = render_reference(&scene, &[]);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("`../lib/fx.ron` is outside the root folder") && err.contains("`..` steps"),
        "{err}"
    );
    let (_d, scene) = scene_layout("../lib/fx.ron", grid, true);
    let (code, err) = render_reference(&scene, &[]);
    assert_eq!(code, 0, "{err}");

    // Texture files outside the root by each rule, even with a marker; none shows the file.
    let outside = tempfile::tempdir().expect("temp dir");
    std::fs::write(outside.path().join("key.png"), format!("{SECRET}\n")).expect("secret");
    let name = outside
        .path()
        .file_name()
        .expect("name")
        .to_string_lossy()
        .into_owned();
    let absolute = outside
        .path()
        .join("key.png")
        .to_string_lossy()
        .into_owned();
    let mut cases = vec![
        (format!("File(\"../../{name}/key.png\")"), "`..` steps"),
        (format!("File(\"{absolute}\")"), "absolute paths"),
        (format!("CubeCross(\"../../{name}/key.png\")"), "`..` steps"),
    ];
    if cfg!(unix) {
        cases.push(("File(\"link/key.png\")".to_string(), "a symlink"));
    }
    for (texture, rule) in cases {
        let (d, scene) = scene_layout("../lib/fx.ron", &texture, true);
        #[cfg(unix)]
        symlink(outside.path(), &d.path().join("scenes/link"));
        let (code, err) = render_reference(&scene, &[]);
        assert_eq!(code, 1, "{texture}: {err}");
        assert!(
            err.contains("is outside the root folder") && err.contains(rule),
            "{texture}: {err}"
        );
        assert!(err.contains("--allow-outside"), "{err}");
        assert!(!err.contains(SECRET), "{err}");
        // Allowed, the file is read and is not an image: a decoding error, still no contents.
        let (code, err) = render_reference(&scene, &["--allow-outside"]);
        assert_eq!(code, 1, "{texture}: {err}");
        assert!(!err.contains("outside the root"), "{err}");
        assert!(err.contains("key.png"), "names the file: {err}");
        assert!(!err.contains(SECRET), "{err}");
    }
}

#[test]
fn a_bundle_naming_shader_files_outside_is_refused() {
    let dir = tempfile::tempdir().expect("temp dir");
    let out = dir.path().join("out");
    let (code, _, err) = effectc(&[
        "compile",
        "effects/texture.ron",
        "-o",
        &out.to_string_lossy(),
    ]);
    assert_eq!(code, 0, "{err}");
    let bundle = out.join("texture.bundle.ron");
    let text = std::fs::read_to_string(&bundle).expect("bundle");
    std::fs::write(
        &bundle,
        text.replace("\"texture.frag.wgsl\"", "\"../texture.frag.wgsl\""),
    )
    .expect("write");
    std::fs::copy(
        out.join("texture.frag.wgsl"),
        dir.path().join("texture.frag.wgsl"),
    )
    .expect("copy");
    let e = effectc_runtime::Effect::load_bundle(&bundle).expect_err("refused");
    assert!(
        matches!(e, effectc_runtime::Error::Outside(ref v) if v.path == "../texture.frag.wgsl"),
        "{e}"
    );
    let access = effectc_compiler::confine::Access::Anywhere;
    effectc_runtime::Effect::load_bundle_with(&bundle, &access).expect("allowed");
}

#[cfg(unix)]
#[test]
fn a_pipe_or_a_device_is_refused_not_waited_on() {
    // A named pipe in the effect's own folder would block the open until a writer comes;
    // /dev/zero (allowed outside) never ends. Both are refused as not regular files.
    let dir = layout("texture.frag");
    let frag = dir.path().join("lib/texture.frag");
    let pipe = dir.path().join("lib/pipe.glsl");
    let made = std::process::Command::new("mkfifo").arg(&pipe).status();
    assert!(made.is_ok_and(|s| s.success()), "mkfifo");
    let text = std::fs::read_to_string(&frag).expect("frag");
    for (include, extra) in [
        ("pipe.glsl", &[][..]),
        ("/dev/zero", &["--allow-outside"][..]),
    ] {
        let with = text.replacen(
            "\nuniform",
            &format!("\n#include \"{include}\"\nuniform"),
            1,
        );
        std::fs::write(&frag, with).expect("write");
        let (code, err) = check(&dir.path().join("lib/fx.ron"), extra);
        assert_eq!(code, 1, "{include}: {err}");
        assert!(
            err.contains("E0002") && err.contains("not a regular file"),
            "{err}"
        );
    }
}
