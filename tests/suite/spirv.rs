//! SPIR-V stages beyond the library's twins: combined image-samplers that glslang writes for
//! OpenGL-style GLSL are split through function parameters and calls, and image queries of
//! them still work.

use effectc_compiler::{Options, compile_shader};

use crate::common::at_root;

const HELPERS: &str = "#version 330
in vec2 uv;
in vec3 dir;
uniform sampler2D albedo;
uniform samplerCube sky;
out vec4 color;
vec4 twice(sampler2D t, vec2 p) { return texture(t, p) + texture(t, p * 2.0); }
vec4 both(sampler2D t, samplerCube c, vec2 p, vec3 d) { return twice(t, p) * texture(c, d); }
void main() {
    color = both(albedo, sky, uv, dir) + vec4(textureSize(albedo, 0), 0.0, 0.0);
}
";

#[test]
fn combined_samplers_are_split_through_calls() {
    at_root();
    let dir = tempfile::tempdir().expect("scratch");
    let source = dir.path().join("helpers.frag");
    std::fs::write(&source, HELPERS).expect("write");
    let spv = dir.path().join("helpers.frag.spv");
    let run = std::process::Command::new("glslangValidator")
        .args(["-V", "-R", "--amb", "--aml"])
        .arg(&source)
        .arg("-o")
        .arg(&spv)
        .output()
        .expect("glslangValidator runs (apt-get install glslang-tools)");
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stdout)
    );
    let options = Options {
        access: effectc_compiler::confine::Access::allowing_outside(true),
        ..Options::default()
    };
    let out = compile_shader(&spv, None, &options)
        .unwrap_or_else(|f| panic!("{}", f.sources.render(&f.diagnostics, false)));
    let wgsl = out
        .files
        .iter()
        .find(|(n, _)| n.ends_with(".wgsl"))
        .map(|(_, b)| String::from_utf8_lossy(b).into_owned())
        .expect("WGSL");
    // Each combined sampler is a texture and a sampler, bound to the units in order.
    for global in [
        "var albedo_texture: texture_2d<f32>",
        "var albedo_sampler: sampler",
        "var sky_texture: texture_cube<f32>",
        "var sky_sampler: sampler",
    ] {
        assert!(wgsl.contains(global), "{global} missing:\n{wgsl}");
    }
    // The helpers take both halves, and the calls pass both.
    assert!(
        wgsl.contains("(albedo_texture, albedo_sampler, sky_texture, sky_sampler,"),
        "{wgsl}"
    );
    assert!(wgsl.contains("textureDimensions(albedo_texture"), "{wgsl}");
    let units: Vec<(String, u32)> = out
        .bundle
        .textures
        .iter()
        .map(|t| (t.uniform.clone(), t.unit))
        .collect();
    assert_eq!(units, [("albedo".to_string(), 0), ("sky".to_string(), 1)]);
}

#[test]
fn bytes_that_are_no_spirv_are_an_error() {
    at_root();
    let dir = tempfile::tempdir().expect("scratch");
    for (name, bytes) in [
        ("empty.frag.spv", Vec::new()),
        ("text.frag.spv", b"#version 330\nvoid main() {}\n".to_vec()),
        (
            "truncated.frag.spv",
            vec![0x03, 0x02, 0x23, 0x07, 0, 0, 1, 0],
        ),
    ] {
        let path = dir.path().join(name);
        std::fs::write(&path, bytes).expect("write");
        let options = Options {
            access: effectc_compiler::confine::Access::allowing_outside(true),
            ..Options::default()
        };
        let f = compile_shader(&path, None, &options).expect_err(name);
        assert!(
            f.diagnostics.iter().any(|d| d.code == "E0013"),
            "{name}: {:?}",
            f.diagnostics.iter().map(|d| &d.message).collect::<Vec<_>>()
        );
    }
}
