//! Property test: randomly generated valid effects — texture units, sampler states, uniforms,
//! a vertex and fragment stage that use them — compile, and their bundles survive a round trip
//! through RON unchanged.

use proptest::prelude::*;

#[derive(Clone, Debug)]
struct Tex {
    unit: u32,
    cube: bool,
    min: &'static str,
    mag: &'static str,
    mipmaps: bool,
    anisotropy: u32,
    wrap: [&'static str; 3],
    lod: (f32, f32),
}

const MINS: [&str; 6] = [
    "Nearest",
    "Linear",
    "NearestMipmapNearest",
    "LinearMipmapNearest",
    "NearestMipmapLinear",
    "LinearMipmapLinear",
];
const WRAPS: [&str; 3] = ["Repeat", "MirroredRepeat", "ClampToEdge"];
const TYPES: [&str; 6] = ["float", "vec2", "vec3", "vec4", "mat4", "int"];

fn texture() -> impl Strategy<Value = Tex> {
    (
        any::<bool>(),
        0usize..6,
        any::<bool>(),
        any::<bool>(),
        1u32..=16,
        [0usize..3, 0usize..3, 0usize..3],
        0.0f32..4.0,
        0.0f32..28.0,
    )
        .prop_map(
            |(cube, min, mag_linear, extra_mips, aniso, wrap, lod_min, lod_extra)| {
                let min_name = MINS[min];
                let mag = if mag_linear { "Linear" } else { "Nearest" };
                // WebGPU allows anisotropy only with every filter linear.
                let anisotropy = if min_name == "LinearMipmapLinear" && mag == "Linear" {
                    aniso
                } else {
                    1
                };
                Tex {
                    unit: 0,
                    cube,
                    min: min_name,
                    mag,
                    mipmaps: min_name.contains("Mipmap") || extra_mips,
                    anisotropy,
                    wrap: wrap.map(|w| WRAPS[w]),
                    lod: (lod_min, lod_min + lod_extra),
                }
            },
        )
}

fn effect() -> impl Strategy<Value = (Vec<Tex>, Vec<(usize, bool)>)> {
    (
        proptest::collection::vec(texture(), 0..5),
        proptest::sample::subsequence((0u32..16).collect::<Vec<_>>(), 5),
        proptest::collection::vec((0usize..6, any::<bool>()), 0..6),
    )
        .prop_map(|(mut textures, units, uniforms)| {
            for (t, u) in textures.iter_mut().zip(units) {
                t.unit = u;
            }
            (textures, uniforms)
        })
}

fn default_value(ty: &str) -> &'static str {
    match ty {
        "float" => "Float(0.5)",
        "vec2" => "Vec2((0.1, 0.2))",
        "vec3" => "Vec3((0.1, 0.2, 0.3))",
        "vec4" => "Vec4((0.1, 0.2, 0.3, 0.4))",
        "mat4" => {
            "Mat4((1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0))"
        }
        _ => "Int(3)",
    }
}

fn contribution(ty: &str, name: &str) -> String {
    match ty {
        "float" => format!("vec3({name})"),
        "vec2" => format!("vec3({name}, 0.0)"),
        "vec3" => name.to_string(),
        "vec4" => format!("{name}.rgb"),
        "mat4" => format!("({name} * vec4(1.0)).rgb"),
        _ => format!("vec3(float({name}))"),
    }
}

fn write_effect(
    dir: &std::path::Path,
    textures: &[Tex],
    uniforms: &[(usize, bool)],
) -> std::path::PathBuf {
    let mut tex_ron = String::new();
    let mut frag_decls = String::new();
    let mut frag_sum = String::from("vec3(0.0)");
    for (i, t) in textures.iter().enumerate() {
        tex_ron.push_str(&format!(
            "        \"t{i}\": (unit: {}, kind: {}, mipmaps: {}, sampler: (wrap: (s: {}, t: {}, r: {}), mag: {}, min: {}, anisotropy: {}, lod: (min: {:?}, max: {:?}))),\n",
            t.unit,
            if t.cube { "Cube" } else { "Tex2D" },
            t.mipmaps,
            t.wrap[0],
            t.wrap[1],
            t.wrap[2],
            t.mag,
            t.min,
            t.anisotropy,
            t.lod.0,
            t.lod.1
        ));
        let (ty, coord) = if t.cube {
            ("samplerCube", "dir")
        } else {
            ("sampler2D", "uv")
        };
        frag_decls.push_str(&format!("uniform {ty} t{i};\n"));
        frag_sum.push_str(&format!(" + texture(t{i}, {coord}).rgb"));
    }
    let mut uni_ron = String::from("        \"m\": (semantic: ModelToClip),\n");
    for (i, (ty, with_default)) in uniforms.iter().enumerate() {
        let ty = TYPES[*ty];
        if *with_default {
            uni_ron.push_str(&format!(
                "        \"u{i}\": (default: {}),\n",
                default_value(ty)
            ));
        }
        frag_decls.push_str(&format!("uniform {ty} u{i};\n"));
        frag_sum.push_str(&format!(" + {}", contribution(ty, &format!("u{i}"))));
    }
    let effect = format!(
        "Effect(\n    name: \"generated\",\n    vertex: File(\"g.vert\"),\n    fragment: File(\"g.frag\"),\n    textures: {{\n{tex_ron}    }},\n    uniforms: {{\n{uni_ron}    }},\n    attributes: {{ \"position\": Position, \"texcoord\": TexCoord }},\n)\n"
    );
    let vert = "#version 150\nin vec3 position;\nin vec2 texcoord;\nuniform mat4 m;\nout vec2 uv;\nout vec3 dir;\nvoid main()\n{\n    uv = texcoord;\n    dir = position;\n    gl_Position = m * vec4(position, 1.0);\n}\n";
    let frag = format!(
        "#version 150\nin vec2 uv;\nin vec3 dir;\n{frag_decls}out vec4 fragColor;\nvoid main()\n{{\n    fragColor = vec4({frag_sum} + uv.xyx * 0.0 + dir * 0.0, 1.0);\n}}\n"
    );
    std::fs::write(dir.join("g.vert"), vert).expect("write");
    std::fs::write(dir.join("g.frag"), frag).expect("write");
    let path = dir.join("generated.ron");
    std::fs::write(&path, effect).expect("write");
    path
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn generated_effects_compile_and_their_bundles_round_trip((textures, uniforms) in effect()) {
        let dir = tempfile::tempdir().expect("temp dir");
        let path = write_effect(dir.path(), &textures, &uniforms);
        let out = match effectc_compiler::compile_effect(&path, &Default::default()) {
            Ok(o) => o,
            Err(f) => {
                let text = std::fs::read_to_string(&path).unwrap_or_default();
                return Err(TestCaseError::fail(format!(
                    "{}\n{text}",
                    f.sources.render(&f.diagnostics, false)
                )));
            }
        };
        prop_assert_eq!(out.bundle.textures.len(), textures.len());
        for t in &textures {
            let b = out.bundle.textures.iter().find(|b| b.unit == t.unit).expect("the unit");
            prop_assert_eq!(b.sampler_state.anisotropy, t.anisotropy);
            prop_assert_eq!(b.mipmaps, t.mipmaps);
        }
        let text = out.bundle.to_ron().expect("RON");
        let back = effectc_compiler::Bundle::from_ron(&text).expect("the bundle parses");
        prop_assert_eq!(&back, &out.bundle);
        prop_assert_eq!(back.to_ron().expect("RON"), text);
    }
}
