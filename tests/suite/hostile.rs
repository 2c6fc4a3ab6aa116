//! Hostile files, as a new user would try them: each makes `effectc` print a clear error (one
//! that names the file or the field) and exit 1 — no panic, no hang, no frame of NaNs passed off
//! as a success. (The compiler's own corpus is tests/bad; this covers what it cannot hold:
//! random bytes, folders, pipes, decompression bombs, scenes.)

use std::path::Path;

use crate::common::{at_root, effectc};
use crate::render::gpu;

/// Runs effectc and checks the failure: exit 1, an `error` that contains `says`, no panic.
fn fails(args: &[&str], says: &str) {
    let (code, out, err) = effectc(args);
    assert_eq!(
        code, 1,
        "{args:?}: expected exit 1\nstdout: {out}\nstderr: {err}"
    );
    assert!(err.contains("error"), "{args:?}: no error printed: {err}");
    assert!(err.contains(says), "{args:?}: expected `{says}` in: {err}");
    assert!(!err.contains("panicked"), "{args:?}: {err}");
}

fn random_bytes(n: usize) -> Vec<u8> {
    // A fixed xorshift stream: the same bytes every run.
    let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
    (0..n)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 24) as u8
        })
        .collect()
}

#[test]
fn hostile_effect_and_shader_files_fail_clearly() {
    at_root();
    let dir = tempfile::tempdir().expect("temp dir");
    let d = dir.path();
    let p = |name: &str| d.join(name).to_string_lossy().into_owned();
    std::fs::write(d.join("random.ron"), random_bytes(4096)).expect("write");
    std::fs::write(d.join("random.frag"), random_bytes(4096)).expect("write");
    std::fs::write(d.join("empty.frag"), "").expect("write");
    std::fs::write(d.join("nul.frag"), b"\0\0\0void main() {}\n").expect("write");
    let huge = format!(
        "#version 150\nvoid main() {{}}\n//{}\n",
        "x".repeat(2 << 20)
    );
    std::fs::write(d.join("huge.frag"), huge).expect("write");
    std::fs::create_dir_all(d.join("folder.ron")).expect("dir");
    let deep = format!("Effect({}{})", "(".repeat(100_000), ")".repeat(100_000));
    std::fs::write(d.join("deep.ron"), deep).expect("write");

    fails(&["check", &p("random.ron")], "random.ron");
    fails(&["check", &p("random.frag")], "not valid UTF-8");
    fails(&["check", &p("empty.frag")], "entry point");
    fails(&["check", &p("nul.frag")], "nul.frag:1");
    fails(&["check", &p("huge.frag")], "the limit is 1048576 bytes");
    fails(&["check", &p("folder.ron")], "not a regular file");
    fails(&["check", &p("deep.ron")], "deep.ron");
    fails(&["check", &p("missing.ron")], "missing.ron");
    fails(
        &["compile", &p("random.ron"), "-o", &p("out")],
        "random.ron",
    );
    assert!(!d.join("out/random.bundle.ron").exists(), "nothing written");
    #[cfg(unix)]
    {
        let pipe = d.join("pipe.frag");
        let made = std::process::Command::new("mkfifo").arg(&pipe).status();
        assert!(made.is_ok_and(|s| s.success()), "mkfifo");
        fails(&["check", &p("pipe.frag")], "not a regular file");
    }
}

/// A PNG whose header claims `w`×`h` (its pixel data is a few bytes).
fn png_claiming(w: u32, h: u32) -> Vec<u8> {
    fn chunk(out: &mut Vec<u8>, kind: &[u8], data: &[u8]) {
        out.extend((data.len() as u32).to_be_bytes());
        let crc = crc32(&[kind, data].concat());
        out.extend(kind);
        out.extend(data);
        out.extend(crc.to_be_bytes());
    }
    /// PNG's CRC-32 (ISO 3309), bit by bit.
    fn crc32(bytes: &[u8]) -> u32 {
        let mut c = !0u32;
        for b in bytes {
            c ^= u32::from(*b);
            for _ in 0..8 {
                c = if c & 1 == 1 {
                    0xedb8_8320 ^ (c >> 1)
                } else {
                    c >> 1
                };
            }
        }
        !c
    }
    let mut png = b"\x89PNG\r\n\x1a\n".to_vec();
    let mut ihdr = Vec::new();
    ihdr.extend(w.to_be_bytes());
    ihdr.extend(h.to_be_bytes());
    ihdr.extend([8, 6, 0, 0, 0]);
    chunk(&mut png, b"IHDR", &ihdr);
    chunk(
        &mut png,
        b"IDAT",
        &[0x78, 0x9c, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01],
    );
    chunk(&mut png, b"IEND", &[]);
    png
}

/// A 32×32 scene of one textured cube, with the given mesh, texture and camera position, the
/// effect library copied beside it.
fn cube_scene(dir: &Path, name: &str, mesh: &str, texture: &str, camera: &str, extra: &str) {
    let lib = dir.join("lib");
    if !lib.exists() {
        std::fs::create_dir_all(&lib).expect("lib");
        for f in ["texture.ron", "texture.vert", "texture.frag"] {
            std::fs::copy(at_root().join("effects").join(f), lib.join(f)).expect("copy");
        }
    }
    let scene = format!(
        r#"Scene(
    output: (width: 32, height: 32),
    camera: {camera},
    objects: [(name: "crate", mesh: {mesh}, effect: "lib/texture.ron",
               textures: {{ 0: {texture} }}{extra})],
)"#
    );
    std::fs::write(dir.join(name), scene).expect("scene");
}

#[test]
fn hostile_scenes_fail_clearly() {
    let Some(_) = gpu() else { return };
    let dir = tempfile::tempdir().expect("temp dir");
    let d = dir.path();
    std::fs::write(d.join("bomb.png"), png_claiming(100_000, 100_000)).expect("write");
    std::fs::write(d.join("truncated.png"), &png_claiming(64, 64)[..30]).expect("write");
    std::fs::write(
        d.join("nan.obj"),
        "v nan 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\n",
    )
    .expect("write");
    std::fs::write(d.join("broken.obj"), "v 1 2 3\nvt x y\nf 1 2 99\n").expect("write");
    std::fs::write(d.join("random.ron"), random_bytes(3000)).expect("write");
    let grid = "Procedural(Grid(size: 8, cells: 2))";
    let cube = "Cube(size: 1.0)";
    let cam = "(position: (2.0, 2.0, 2.0))";
    let cases: Vec<(&str, String, String, String, &str, &str)> = vec![
        (
            "bomb",
            cube.into(),
            "File(\"bomb.png\")".into(),
            cam.into(),
            "",
            "MAX_TEXTURE_SIZE",
        ),
        (
            "truncated",
            cube.into(),
            "File(\"truncated.png\")".into(),
            cam.into(),
            "",
            "truncated.png",
        ),
        (
            "not_an_image",
            cube.into(),
            "File(\"lib/texture.frag\")".into(),
            cam.into(),
            "",
            "texture.frag",
        ),
        (
            "huge_texture",
            cube.into(),
            "Procedural(Grid(size: 1000000, cells: 2))".into(),
            cam.into(),
            "",
            "MAX_TEXTURE_SIZE",
        ),
        (
            "huge_mesh",
            "Sphere(radius: 1.0, segments: 100000000, rings: 100000000)".into(),
            grid.into(),
            cam.into(),
            "",
            "MAX_MESH_VERTICES",
        ),
        (
            "nan_size",
            "Cube(size: NaN)".into(),
            grid.into(),
            cam.into(),
            "",
            "finite",
        ),
        (
            "nan_obj",
            "Obj(\"nan.obj\")".into(),
            grid.into(),
            cam.into(),
            "",
            "every value must be finite",
        ),
        (
            "broken_obj",
            "Obj(\"broken.obj\")".into(),
            grid.into(),
            cam.into(),
            "",
            "broken.obj",
        ),
        (
            "missing_obj",
            "Obj(\"nope.obj\")".into(),
            grid.into(),
            cam.into(),
            "",
            "nope.obj",
        ),
        (
            "camera_at_target",
            cube.into(),
            grid.into(),
            "(position: (0.0, 0.0, 0.0))".into(),
            "",
            "looks nowhere",
        ),
        (
            "camera_along_up",
            cube.into(),
            grid.into(),
            "(position: (0.0, 5.0, 0.0))".into(),
            "",
            "along its `up`",
        ),
        (
            "camera_infinite",
            cube.into(),
            grid.into(),
            "(position: (inf, 0.0, 0.0))".into(),
            "",
            "camera.position must be finite",
        ),
        (
            "fov_zero",
            cube.into(),
            grid.into(),
            "(position: (2.0, 2.0, 2.0), fov_y: 0.0)".into(),
            "",
            "fov_y",
        ),
        (
            "near_far",
            cube.into(),
            grid.into(),
            "(position: (2.0, 2.0, 2.0), near: 10.0, far: 1.0)".into(),
            "",
            "near",
        ),
        (
            "nan_transform",
            cube.into(),
            grid.into(),
            cam.into(),
            ", transform: (scale: (NaN, 1.0, 1.0))",
            "transform of object `crate`",
        ),
        (
            "unit_99",
            cube.into(),
            format!("{grid}, 99: {grid}"),
            cam.into(),
            "",
            "unit 99",
        ),
        (
            "unknown_uniform",
            cube.into(),
            grid.into(),
            cam.into(),
            ", uniforms: { \"nope\": Float(1.0) }",
            "no uniform `nope`",
        ),
    ];
    for (name, mesh, texture, camera, extra, says) in &cases {
        let file = format!("{name}.ron");
        cube_scene(d, &file, mesh, texture, camera, extra);
        let scene = d.join(&file).to_string_lossy().into_owned();
        let png = d
            .join(format!("{name}.frame.png"))
            .to_string_lossy()
            .into_owned();
        fails(&["render", &scene, "-o", &png], says);
        fails(&["render", "--strict", &scene, "-o", &png], says);
    }
    let p = |name: &str| d.join(name).to_string_lossy().into_owned();
    let frame = p("frame.png");
    fails(&["render", &p("random.ron"), "-o", &frame], "random.ron");
    fails(&["render", &p("lib"), "-o", &frame], "not a regular file");
    std::fs::write(
        d.join("deep.ron"),
        format!("Scene({}{})", "[".repeat(50_000), "]".repeat(50_000)),
    )
    .expect("write");
    fails(&["render", &p("deep.ron"), "-o", &frame], "deep.ron");
    // An effect that is a scene, and an effect that is a folder.
    cube_scene(d, "ok.ron", cube, grid, cam, "");
    let text = std::fs::read_to_string(d.join("ok.ron")).expect("scene");
    std::fs::write(
        d.join("scene_as_effect.ron"),
        text.replace("lib/texture.ron", "ok.ron"),
    )
    .expect("write");
    fails(
        &["render", &p("scene_as_effect.ron"), "-o", &frame],
        "Expected struct `Effect`",
    );
    std::fs::write(
        d.join("folder_as_effect.ron"),
        text.replace("lib/texture.ron", "lib"),
    )
    .expect("write");
    fails(
        &["render", &p("folder_as_effect.ron"), "-o", &frame],
        "not a regular file",
    );
    // The good scene beside them all renders.
    let (code, _, err) = effectc(&["render", &p("ok.ron"), "-o", &frame]);
    assert_eq!(code, 0, "{err}");
}
