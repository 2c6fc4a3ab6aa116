//! Struct uniforms whose fields WebGPU cannot store as GLSL declares them (`bool`, `bvecN`,
//! scalar and `vec2` arrays, such structs nested or in arrays): the block holds a storage twin,
//! the bundle lists the fields as declared at their std140 offsets, and the values the runtime
//! writes there are the ones the shader reads.

use effectc_runtime::Scene;

use crate::render::gpu;

const VERTEX: &str = "#version 120
attribute vec3 position;
void main() { gl_Position = vec4(position.xy * 2.0, 0.0, 1.0); }
";

/// Light 1's weight and flags, and the nested and single structs, each to one channel: red is
/// `ls[1].w[1]`, green 1 where `ls[1].on` and `ls[1].flags[1]` (and `ls[0].on`,
/// `ls[1].flags[0]` and both of `ls[1].b2`, left at zero, are off), blue `ls[1].uv[2].y`, alpha
/// `one.inner.k[1]` where `one.inner.on`.
const FRAGMENT: &str = "#version 120
struct Inner { bool on; float k[2]; };
struct L { vec3 p; float w[2]; bool on; bvec2 b2; vec2 uv[3]; bool flags[2]; };
struct One { Inner inner; mat3 m; };
uniform L ls[2];
uniform One one;
float weight(int i) { return ls[i].w[1]; }
void main() {
    bool lit = ls[1].on && !ls[0].on && !any(ls[1].b2) && ls[1].flags[1] && !ls[1].flags[0];
    L copy = ls[1];
    float a = one.inner.on ? one.inner.k[1] : 0.0;
    gl_FragColor = vec4(weight(1), lit ? 1.0 : 0.0, copy.uv[2].y, a);
}
";

const EFFECT: &str = r#"Effect(
    name: "packed",
    vertex: File("packed.vert"),
    fragment: File("packed.frag"),
    attributes: { "position": Position },
    render: (depth_test: false, cull: None),
)"#;

/// A listed member: name, declared type, offset, and (count, stride) of an array.
type Listed<'a> = (&'a str, &'a str, u32, Option<(u32, u32)>);

fn write_effect(dir: &std::path::Path) -> std::path::PathBuf {
    std::fs::write(dir.join("packed.vert"), VERTEX).expect("write");
    std::fs::write(dir.join("packed.frag"), FRAGMENT).expect("write");
    let path = dir.join("packed.ron");
    std::fs::write(&path, EFFECT).expect("write");
    path
}

#[test]
fn struct_uniforms_with_bools_and_padded_arrays_are_listed_as_declared_at_std140_offsets() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = effectc_compiler::compile_effect(&write_effect(dir.path()), &Default::default())
        .unwrap_or_else(|e| panic!("{e:?}"));
    let block = out.bundle.uniform_block.as_ref().expect("a block");
    let listed: Vec<Listed> = block
        .members
        .iter()
        .map(|m| {
            (
                m.name.as_str(),
                m.ty.as_str(),
                m.offset,
                m.array.map(|a| (a.count, a.stride)),
            )
        })
        .collect();
    // std140 by hand. L: p 0 (vec3), w 16 (2 × 16), on 48, b2 56 (align 8), uv 64 (3 × 16),
    // flags 112 (2 × 16); size 144. ls: 2 × 144. One: inner 0 (Inner: on 0, k 16 (2 × 16),
    // size 48), m 48 (3 columns of 16); size 96, at 288.
    let mut expected = Vec::new();
    for (i, base) in [(0, 0), (1, 144)] {
        let n = |f: &str| format!("ls[{i}].{f}");
        expected.extend([
            (n("p"), "vec3", base, None),
            (n("w"), "float", base + 16, Some((2, 16))),
            (n("on"), "bool", base + 48, None),
            (n("b2"), "bvec2", base + 56, None),
            (n("uv"), "vec2", base + 64, Some((3, 16))),
            (n("flags"), "bool", base + 112, Some((2, 16))),
        ]);
    }
    expected.extend([
        ("one.inner.on".to_string(), "bool", 288, None),
        ("one.inner.k".to_string(), "float", 304, Some((2, 16))),
        ("one.m".to_string(), "mat3", 336, None),
    ]);
    let expected: Vec<Listed> = expected
        .iter()
        .map(|(n, t, o, a)| (n.as_str(), *t, *o, *a))
        .collect();
    assert_eq!(listed, expected);
    assert_eq!(block.size, 384);
    // Every output validates (WGSL again through naga, SPIR-V through spirv-val).
    crate::common::validate_outputs(&out.files, "packed");
}

#[test]
fn values_written_into_packed_struct_fields_are_the_values_the_shader_reads() {
    let Some(gpu) = gpu() else { return };
    let dir = tempfile::tempdir().expect("tempdir");
    write_effect(dir.path());
    let scene = dir.path().join("packed_scene.ron");
    std::fs::write(
        &scene,
        r#"Scene(
    output: (width: 8, height: 8),
    camera: (position: (0.0, 0.0, 3.0), target: (0.0, 0.0, 0.0)),
    objects: [(
        name: "quad",
        mesh: Plane(size: 1.0, repeat: 1.0),
        effect: "packed.ron",
        uniforms: {
            "ls[0].on": Bool(false),
            "ls[0].w[1]": Float(0.9),
            "ls[1].w[0]": Float(0.9),
            "ls[1].w[1]": Float(0.25),
            "ls[1].on": Bool(true),
            "ls[1].uv[2]": Vec2((0.9, 0.5)),
            "ls[1].flags[1]": Bool(true),
            "one.inner.on": Bool(true),
            "one.inner.k[1]": Float(0.75),
        },
    )],
)"#,
    )
    .expect("write");
    let options = effectc_runtime::scene::Options {
        format: effectc_runtime::render::ColorFormat::Float32,
        ..Default::default()
    };
    let mut s = Scene::load(gpu, &scene, &options).unwrap_or_else(|e| panic!("{e}"));
    let frame = s.render(gpu).unwrap_or_else(|e| panic!("{e}"));
    let effectc_runtime::frame::Pixels::Rgba32F(p) = &frame.pixels else {
        panic!("a float frame")
    };
    let centre = ((4 * 8 + 4) * 4) as usize;
    let got = &p[centre..centre + 4];
    let want = [0.25, 1.0, 0.5, 0.75];
    for (g, w) in got.iter().zip(want) {
        assert!(
            (g - w).abs() < 1e-6,
            "the shader read {got:?}, not {want:?}"
        );
    }
}
