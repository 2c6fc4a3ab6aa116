//! One test per legalizer rule: a small classic shader in, the construct it must become out.

use effectc_compiler::{Options, compile_shader};

use crate::common::{at_root, validate_outputs};

/// Compiles `source` as `file_name` (in a temp folder, with optional extra files) and returns
/// the legalized GLSL; the outputs must validate.
fn legalize(file_name: &str, source: &str, extra: &[(&str, &str)]) -> String {
    at_root();
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join(file_name);
    std::fs::write(&path, source).expect("write");
    for (n, t) in extra {
        std::fs::write(dir.path().join(n), t).expect("write");
    }
    let out = compile_shader(&path, None, &Options::default())
        .unwrap_or_else(|f| panic!("{}", f.sources.render(&f.diagnostics, false)));
    validate_outputs(&out.files, file_name);
    out.legalized.into_iter().map(|(_, t)| t).collect()
}

fn has(text: &str, parts: &[&str]) {
    for p in parts {
        assert!(text.contains(p), "expected `{p}` in:\n{text}");
    }
}

#[test]
fn attribute_and_varying_become_located_in_and_out() {
    let v = legalize(
        "a.vert",
        "#version 120\nattribute vec3 position;\nattribute vec2 uv;\nvarying vec2 vUv;\nvarying vec3 vPos;\nvoid main() { vUv = uv; vPos = position; gl_Position = vec4(position, 1.0); }\n",
        &[],
    );
    has(
        &v,
        &[
            "layout(location = 0) in vec3 position;",
            "layout(location = 1) in vec2 uv;",
            "layout(location = 0) out vec2 vUv;",
            "layout(location = 1) out vec3 vPos;",
        ],
    );
}

#[test]
fn gl_frag_color_and_frag_data_become_outputs() {
    let f = legalize(
        "a.frag",
        "#version 110\nvoid main() { gl_FragColor = vec4(1.0); }\n",
        &[],
    );
    has(
        &f,
        &[
            "layout(location = 0) out vec4 fragColor;",
            "fragColor = vec4(1.);",
        ],
    );
    let f = legalize(
        "b.frag",
        "#version 110\nvoid main() { gl_FragData[0] = vec4(1.0); gl_FragData[1] = vec4(0.5); }\n",
        &[],
    );
    has(
        &f,
        &[
            "layout(location = 1) out vec4 fragData1;",
            "fragData0 = vec4(1.);",
        ],
    );
}

#[test]
fn legacy_texture_functions_become_modern() {
    let f = legalize(
        "a.frag",
        "#version 120\nuniform sampler2D t;\nuniform samplerCube c;\nvarying vec4 p;\nvoid main() { gl_FragColor = texture2D(t, p.xy) + texture2DProj(t, p) + textureCube(c, p.xyz); }\n",
        &[],
    );
    has(
        &f,
        &[
            "texture(sampler2D(t_texture, t_sampler), p.xy)",
            "textureProj(sampler2D(t_texture, t_sampler), p)",
            "texture(samplerCube(c_texture, c_sampler), p.xyz)",
        ],
    );
}

#[test]
fn combined_samplers_split_at_their_units() {
    let f = legalize(
        "a.frag",
        "#version 330\nuniform sampler2D a;\nuniform samplerCube b;\nin vec3 d;\nout vec4 o;\nvoid main() { o = texture(a, d.xy) * texture(b, d); }\n",
        &[],
    );
    has(
        &f,
        &[
            "layout(set = 1, binding = 0) uniform texture2D a_texture;",
            "layout(set = 1, binding = 1) uniform sampler a_sampler;",
            "layout(set = 1, binding = 2) uniform textureCube b_texture;",
            "layout(set = 1, binding = 3) uniform sampler b_sampler;",
        ],
    );
}

#[test]
fn samplers_in_structs_become_bindings() {
    let f = legalize(
        "a.frag",
        "#version 330\nstruct M { sampler2D diffuse; float shininess; };\nuniform M m;\nin vec2 uv;\nout vec4 o;\nvoid main() { o = texture(m.diffuse, uv) * m.shininess; }\n",
        &[],
    );
    has(
        &f,
        &[
            "uniform texture2D m_diffuse_texture;",
            // std140 rounds the struct to 16 bytes; naga needs the padding said.
            "struct M {\n    float shininess;\n    float effectc_pad0_;\n    float effectc_pad1_;\n    float effectc_pad2_;\n};",
            "M m;",
            "sampler2D(m_diffuse_texture, m_diffuse_sampler)",
        ],
    );
}

#[test]
fn sampler_parameters_become_texture_sampler_pairs() {
    let f = legalize(
        "a.frag",
        "#version 330\nuniform sampler2D t;\nin vec2 uv;\nout vec4 o;\nvec4 tap(sampler2D s, vec2 c) { return texture(s, c); }\nvoid main() { o = tap(t, uv); }\n",
        &[],
    );
    has(
        &f,
        &[
            "vec4 tap(texture2D s_texture, sampler s_sampler, vec2 c)",
            "texture(sampler2D(s_texture, s_sampler), c)",
            "tap(t_texture, t_sampler, uv)",
        ],
    );
}

#[test]
fn loose_uniforms_pack_into_one_std140_block() {
    let f = legalize(
        "a.frag",
        "#version 330\nuniform mat4 m;\nuniform bool flag;\nuniform float w[3];\nuniform vec3 tint = vec3(1.0, 0.5, 0.25);\nout vec4 o;\nvoid main() { o = flag ? m[0] * w[1] : vec4(tint, 1.0); if (!flag) o *= 0.5; }\n",
        &[],
    );
    has(
        &f,
        &[
            "layout(std140, set = 0, binding = 0) uniform EffectUniforms {",
            "uint flag;",
            "vec4 w[3];",
            "flag != 0u ?",
            "!(flag != 0u)",
            "w[1].x",
        ],
    );
}

#[test]
fn uniform_blocks_without_instance_join_the_shared_block() {
    let v = legalize(
        "a.vert",
        "#version 330 core\nlayout(location = 0) in vec3 p;\nlayout(std140) uniform Matrices { mat4 projection; mat4 view; };\nuniform mat4 model;\nvoid main() { gl_Position = projection * view * model * vec4(p, 1.0); }\n",
        &[],
    );
    has(
        &v,
        &["uniform EffectUniforms {\n    mat4 projection;\n    mat4 view;\n    mat4 model;\n};"],
    );
    assert!(!v.contains("Matrices"), "the user block is replaced:\n{v}");
}

#[test]
fn interface_blocks_flatten_to_varyings() {
    let v = legalize(
        "a.vert",
        "#version 150\nin vec3 p;\nout VS_OUT { vec3 n; vec2 uv; } vs_out;\nvoid main() { vs_out.n = p; vs_out.uv = p.xy; gl_Position = vec4(p, 1.0); }\n",
        &[],
    );
    has(
        &v,
        &[
            "layout(location = 0) out vec3 VS_OUT_n;",
            "VS_OUT_uv = p.xy;",
        ],
    );
}

#[test]
fn reserved_identifiers_are_renamed() {
    let f = legalize(
        "a.frag",
        "#version 120\nuniform sampler2D texture;\nvarying vec2 uv;\nvec4 get(sampler2D sampler) { return texture2D(sampler, uv); }\nvoid main() { gl_FragColor = get(texture); }\n",
        &[],
    );
    has(
        &f,
        &[
            "uniform texture2D texture_texture;",
            "vec4 get(texture2D sampler_texture, sampler sampler_sampler)",
            "get(texture_texture, texture_sampler)",
        ],
    );
    assert!(!f.contains("__"), "no reserved double underscores:\n{f}");
}

#[test]
fn precision_and_es_versions_are_accepted() {
    let f = legalize(
        "a.frag",
        "#version 100\nprecision mediump float;\nuniform sampler2D t;\nvarying lowp vec2 uv;\nvoid main() { highp vec4 c = texture2D(t, uv); gl_FragColor = c; }\n",
        &[],
    );
    has(&f, &["#version 450 core"]);
}

#[test]
fn preprocessor_defines_ifdefs_and_includes_are_expanded() {
    let f = legalize(
        "a.frag",
        "#version 330\n#define SCALE 2.0\n#include \"common.glsl\"\nout vec4 o;\nvoid main() {\n#ifdef SCALE\n o = tint * SCALE;\n#else\n o = vec4(0.0);\n#endif\n}\n",
        &[("common.glsl", "uniform vec4 tint;\n")],
    );
    has(&f, &["vec4 tint;", "o = tint * 2.;"]);
    assert!(!f.contains("vec4(0.)"), "the #else branch is dropped:\n{f}");
}

#[test]
fn matrix_varyings_travel_as_columns() {
    let v = legalize(
        "a.vert",
        "#version 330\nlayout(location = 0) in vec3 p;\nlayout(location = 1) in mat4 instance;\nout mat3 tbn;\nvoid main() { tbn = mat3(instance); gl_Position = instance * vec4(p, 1.0); }\n",
        &[],
    );
    has(
        &v,
        &[
            "layout(location = 1) in vec4 instance_col0;",
            "instance = mat4(instance_col0, instance_col1, instance_col2, instance_col3);",
            "layout(location = 2) out vec3 tbn_col2;",
            "tbn_col0 = tbn[0];",
        ],
    );
}

#[test]
fn geometry_shaders_are_refused_clearly() {
    at_root();
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("a.geom");
    std::fs::write(&path, "#version 330\nvoid main() {}\n").expect("write");
    let err = compile_shader(&path, None, &Options::default()).expect_err("refused");
    assert!(
        err.diagnostics[0]
            .message
            .contains("not supported by WebGPU")
    );
}

#[test]
fn vulkan_glsl_keeps_its_bindings_or_takes_the_effects_units() {
    // Vulkan GLSL 4.50, which naga reads as is: separate texture2D and sampler, and a uniform
    // block with its own binding. Compiled alone it keeps what it was written with.
    let frag = "#version 450\nlayout(location = 0) in vec2 uv;\nlayout(location = 0) out vec4 color;\nlayout(set = 1, binding = 0) uniform texture2D tex;\nlayout(set = 1, binding = 1) uniform sampler samp;\nlayout(set = 0, binding = 0) uniform UBO { vec4 tint; } ubo;\nvoid main() { color = texture(sampler2D(tex, samp), uv) * ubo.tint; }\n";
    let f = legalize("a.frag", frag, &[]);
    has(
        &f,
        &[
            "layout(set = 1, binding = 0) uniform texture2D tex;",
            "layout(set = 1, binding = 1) uniform sampler samp;",
            "uniform UBO",
        ],
    );

    // In an effect that puts `tex` on unit 3, the texture and the sampler it is sampled with
    // move to that unit's bindings, and the bundle describes them like any unit.
    at_root();
    let dir = tempfile::tempdir().expect("temp dir");
    let vert = "#version 450\nlayout(location = 0) in vec3 position;\nlayout(location = 1) in vec2 texcoord;\nlayout(location = 0) out vec2 uv;\nvoid main() { uv = texcoord; gl_Position = vec4(position, 1.0); }\n";
    for (n, t) in [
        ("a.vert", vert),
        ("a.frag", frag),
        (
            "e.ron",
            "Effect(name: \"vk\", vertex: File(\"a.vert\"), fragment: File(\"a.frag\"), textures: { \"tex\": (unit: 3) }, attributes: { \"position\": Position, \"texcoord\": TexCoord })",
        ),
    ] {
        std::fs::write(dir.path().join(n), t).expect("write");
    }
    let out = effectc_compiler::compile_effect(&dir.path().join("e.ron"), &Options::default())
        .unwrap_or_else(|f| panic!("{}", f.sources.render(&f.diagnostics, false)));
    validate_outputs(&out.files, "vk effect");
    let legalized: String = out.legalized.iter().map(|(_, t)| t.as_str()).collect();
    has(
        &legalized,
        &[
            "layout(set = 1, binding = 6) uniform texture2D tex;",
            "layout(set = 1, binding = 7) uniform sampler samp;",
        ],
    );
    let t = &out.bundle.textures;
    assert_eq!(t.len(), 1);
    assert_eq!((t[0].uniform.as_str(), t[0].unit), ("tex", 3));
    assert_eq!((t[0].texture.binding, t[0].sampler.binding), (6, 7));
}

#[test]
fn structs_in_uniforms_take_std140_offsets() {
    // std140: a struct member starts on 16 bytes and a struct's size rounds to 16, which naga's
    // frontend does not do by itself: `a` after a vec3 at 16, `after` at 16 + 16, and the
    // constructor of the padded struct still takes the user's arguments.
    at_root();
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("s.frag");
    std::fs::write(
        &path,
        "#version 330\nstruct A { float k; };\nstruct B { vec3 p; A a; float after; };\nuniform B b;\nuniform float tail;\nout vec4 o;\nvoid main() { B local = B(vec3(1.0), A(2.0), 3.0); o = vec4(b.p + local.p, b.a.k + b.after + tail + local.after); }\n",
    )
    .expect("write");
    let out = compile_shader(&path, None, &Options::default())
        .unwrap_or_else(|f| panic!("{}", f.sources.render(&f.diagnostics, false)));
    validate_outputs(&out.files, "std140 structs");
    let block = out.bundle.uniform_block.expect("a uniform block");
    let offset = |n: &str| {
        block
            .members
            .iter()
            .find(|m| m.name == n)
            .map(|m| m.offset)
            .unwrap_or_else(|| panic!("no member {n}"))
    };
    assert_eq!(
        (
            offset("b.p"),
            offset("b.a.k"),
            offset("b.after"),
            offset("tail")
        ),
        (0, 16, 32, 48)
    );
    assert!(
        block
            .members
            .iter()
            .all(|m| !m.name.contains("effectc_pad"))
    );
}

#[test]
fn dfdy_turns_over_and_gl_frag_coord_counts_from_the_bottom() {
    let f = legalize(
        "a.frag",
        "#version 120\nvarying vec2 uv;\nvoid main() { gl_FragColor = vec4(dFdx(uv.x), dFdy(uv.y), gl_FragCoord.y, 1.0); }\n",
        &[],
    );
    has(
        &f,
        &[
            "dFdx(uv.x)",
            "-dFdy(uv.y)",
            "effectc_fragCoord().y",
            "effectc_Viewport.y - gl_FragCoord.y",
        ],
    );
    // OpenGL's GLSL 4.50 counts from the bottom too (measured on Mesa: gl450_bayer_dither.frag).
    let gl = legalize(
        "c.frag",
        "#version 450 core\nlayout(location = 0) in vec2 uv;\nlayout(location = 0) out vec4 c;\nvoid main() { c = vec4(gl_FragCoord.y, dFdy(uv.y), 0.0, 1.0); }\n",
        &[],
    );
    has(&gl, &["effectc_fragCoord().y", "-dFdy(uv.y)"]);
    // Vulkan GLSL's window origin is the top left already, and its y runs down.
    let v = legalize(
        "b.frag",
        "#version 450\nlayout(set = 0, binding = 0) uniform U { float k; };\nlayout(location = 0) in vec2 uv;\nlayout(location = 0) out vec4 c;\nvoid main() { c = vec4(gl_FragCoord.y, dFdy(uv.y), k, 1.0); }\n",
        &[],
    );
    assert!(!v.contains("effectc_fragCoord"), "{v}");
    assert!(!v.contains("-dFdy"), "{v}");
}

#[test]
fn a_redeclared_gl_frag_coord_takes_its_origin_and_pixel_centres() {
    let f = legalize(
        "a.frag",
        "#version 150\nlayout(origin_upper_left, pixel_center_integer) in vec4 gl_FragCoord;\nout vec4 c;\nvoid main() { c = gl_FragCoord; }\n",
        &[],
    );
    has(
        &f,
        &["gl_FragCoord.x - 0.5, gl_FragCoord.y - 0.5, gl_FragCoord.zw"],
    );
    assert!(!f.contains("in vec4 gl_FragCoord"), "{f}");
    let g = legalize(
        "b.frag",
        "#version 150\nlayout(pixel_center_integer) in vec4 gl_FragCoord;\nout vec4 c;\nvoid main() { c = gl_FragCoord; }\n",
        &[],
    );
    has(&g, &["effectc_Viewport.y - gl_FragCoord.y - 0.5"]);
}

#[test]
fn layout_qualifiers_take_constant_expressions_and_the_last_value() {
    let f = legalize(
        "a.frag",
        "#version 440 core\nconst int BASE = 1;\nlayout(location = BASE + 1) in vec3 tint;\nlayout(location = 0, location = BASE - 1) out vec4 c;\nvoid main() { c = vec4(tint, 1.0); }\n",
        &[],
    );
    has(
        &f,
        &[
            "layout(location = 2) in vec3 tint",
            "layout(location = 0) out vec4 c",
        ],
    );
}

#[test]
fn texel_fetch_offset_moves_the_coordinates() {
    let f = legalize(
        "a.frag",
        "#version 130\nuniform sampler2D t;\nout vec4 c;\nvoid main() { c = texelFetchOffset(t, ivec2(3, 4), 0, ivec2(7, 0)); }\n",
        &[],
    );
    has(&f, &["ivec2(3, 4) + ivec2(7, 0)"]);
    assert!(!f.contains("texelFetchOffset"), "{f}");
}

#[test]
fn a_right_operand_with_side_effects_is_evaluated_only_when_needed() {
    let f = legalize(
        "a.frag",
        "#version 120\nfloat n = 0.0;\nbool bump() { n += 1.0; return true; }\nuniform float k;\nvoid main() { bool a = k > 2.0 && bump(); bool b = k < 2.0 || bump(); bool c = k > 0.0 && k < 1.0; gl_FragColor = vec4(n, float(a), float(b), float(c)); }\n",
        &[],
    );
    has(&f, &["? bump() : false", "? true : bump()", "&& k < 1."]);
}

#[test]
fn es_stages_see_gl_es_and_gl_fragment_precision_high() {
    let f = legalize(
        "a.frag",
        "#version 300 es\nprecision mediump float;\nout vec4 c;\nvoid main() {\n#if defined(GL_ES) && GL_FRAGMENT_PRECISION_HIGH == 1\n c = vec4(1.0);\n#else\n c = vec4(0.5);\n#endif\n}\n",
        &[],
    );
    has(&f, &["c = vec4(1.)"]);
    let desktop = legalize(
        "b.frag",
        "#version 330\nout vec4 c;\nvoid main() {\n#ifdef GL_ES\n c = vec4(1.0);\n#else\n c = vec4(0.5);\n#endif\n}\n",
        &[],
    );
    assert!(!desktop.contains("c = vec4(1.)"), "{desktop}");
}

#[test]
fn line_counts_from_one_and_from_a_line_directive() {
    let f = legalize(
        "a.frag",
        "#version 330\nout vec4 c;\nvoid main() {\n c = vec4(float(__LINE__));\n#line 200\n c.y = float(__LINE__);\n}\n",
        &[],
    );
    has(&f, &["float(4)", "float(200)"]);
}

#[test]
fn a_narrow_fragment_output_is_written_as_a_vec4() {
    // GL stores a `float` output into an RGBA8 buffer's red channel; WebGPU refuses a pipeline
    // whose output has fewer components than its target.
    let f = legalize(
        "a.frag",
        "#version 330\nout float occlusion;\nvoid main() { occlusion = 0.25; }\n",
        &[],
    );
    has(
        &f,
        &[
            "layout(location = 0) out vec4 occlusion_rgba;",
            "float occlusion;",
            "occlusion_rgba = vec4(occlusion, 0., 0., 1.);",
        ],
    );
}

#[test]
fn a_compound_assignment_evaluates_its_index_once() {
    let f = legalize(
        "a.frag",
        "#version 130\nuniform int k;\nout vec4 c;\nvoid main() { float a[4] = float[](1.0, 2.0, 3.0, 4.0); int j = k; a[j++] *= 2.0; a[j++]++; c = vec4(a[0], a[1], a[2], float(j)); }\n",
        &[],
    );
    has(
        &f,
        &[
            "int effectc_index0 = int(j++);",
            "a[effectc_index0] *= 2.",
            "(a[effectc_index0])++",
        ],
    );
}

#[test]
fn a_uniform_block_binding_of_opengls_glsl_is_a_binding_point_the_effect_replaces() {
    // GLSL 4.20's `layout(binding = 3)` on a block names a UBO binding point: its members join
    // the shared block, beside the loose uniforms, at the binding model's slot.
    let f = legalize(
        "a.frag",
        "#version 420 core\nlayout(std140, binding = 3) uniform Material { vec4 tint; };\nuniform float gain;\nout vec4 c;\nvoid main() { c = tint * gain; }\n",
        &[],
    );
    assert!(!f.contains("binding = 3"), "{f}");
    has(&f, &["vec4 tint;", "float gain;"]);
}

#[test]
fn varyings_with_locations_of_their_own_link_by_location() {
    // GLSL 4.10 and ESSL 3.10 link an input with a location to the output at that location,
    // whatever their names; without one, by name (E0120 where no output has the name).
    at_root();
    let dir = tempfile::tempdir().expect("temp dir");
    let effect = |fragment_location: u32| {
        format!(
            r##"Effect(
    name: "linked",
    vertex: Glsl("#version 310 es
layout(location = 0) in vec3 position;
layout(location = 1) out vec2 out_uv;
void main() {{ out_uv = position.xy; gl_Position = vec4(position, 1.0); }}
"),
    fragment: Glsl("#version 310 es
precision highp float;
layout(location = {fragment_location}) in vec2 in_uv;
layout(location = 0) out vec4 colour;
void main() {{ colour = vec4(in_uv, 0.0, 1.0); }}
"),
    attributes: {{ "position": Position }},
)"##
        )
    };
    let path = dir.path().join("linked.ron");
    std::fs::write(&path, effect(1)).expect("write");
    let out = effectc_compiler::compile_effect(&path, &Options::default())
        .unwrap_or_else(|f| panic!("{}", f.sources.render(&f.diagnostics, false)));
    validate_outputs(&out.files, "linked.ron");
    std::fs::write(&path, effect(2)).expect("write");
    let refused = effectc_compiler::compile_effect(&path, &Options::default())
        .expect_err("no output at location 2");
    assert_eq!(refused.diagnostics[0].code, "E0120");
}
