//! Derivative uniformity (W0030): which derivative operations WebGPU would refuse in non-uniform
//! control flow, what effectc does with them (an exact level-0 rewrite, or the
//! `diagnostic(off, derivative_uniformity)` directive and a warning), and the strict mode.
//! Chrome's own verdict on the same outputs is in `browser.rs`.

use std::path::{Path, PathBuf};

use effectc_compiler::{Diagnostic, Options, Output, compile_effect, compile_shader};

use crate::common::{at_root, validate_outputs};

const DIRECTIVE: &str = "diagnostic(off, derivative_uniformity);";

fn write(dir: &Path, files: &[(&str, &str)]) {
    for (name, text) in files {
        std::fs::write(dir.join(name), text).expect("write");
    }
}

/// Compiles a fragment shader alone; its outputs must validate.
fn fragment(body: &str) -> Output {
    at_root();
    let dir = tempfile::tempdir().expect("temp dir");
    let source = format!(
        "#version 330 core\nin vec2 uv;\nin float h;\nout vec4 color;\nuniform sampler2D tex;\nuniform float level;\nuniform int count;\nuniform bool on;\n{body}\n"
    );
    write(dir.path(), &[("s.frag", &source)]);
    let out = compile_shader(&dir.path().join("s.frag"), None, &Options::default())
        .unwrap_or_else(|f| panic!("{}", f.sources.render(&f.diagnostics, false)));
    validate_outputs(&out.files, body);
    out
}

fn wgsl(out: &Output) -> String {
    out.files
        .iter()
        .filter(|(n, _)| n.ends_with(".wgsl"))
        .map(|(_, b)| String::from_utf8_lossy(b).into_owned())
        .collect()
}

fn w0030(out: &Output) -> Vec<&Diagnostic> {
    out.warnings.iter().filter(|d| d.code == "W0030").collect()
}

#[test]
fn uniform_control_flow_does_not_warn() {
    let cases = [
        // A branch on a uniform, and on a local assigned from uniforms.
        "void main() { color = vec4(0.0); if (on) color = texture(tex, uv); }",
        "void main() { float k = level * 2.0; color = vec4(0.0); if (k > 1.0) color = texture(tex, uv); }",
        // Loops with constant and uniform bounds; a break on the uniform counter.
        "void main() { color = vec4(0.0); for (int i = 0; i < 4; i++) color += texture(tex, uv * float(i)); }",
        "void main() { color = vec4(0.0); for (int i = 0; i < count; i++) { if (i == 3) break; color += texture(tex, uv); } }",
        // A switch on a uniform.
        "void main() { switch (count) { case 1: color = texture(tex, uv); break; default: color = vec4(1.0); } }",
        // Discard demotes to a helper invocation: sampling after it stays uniform.
        "void main() { if (uv.x > 0.5) discard; color = texture(tex, uv); }",
        // A helper branching on its parameter, called with a uniform argument.
        "vec4 f(float s) { if (s > 1.0) return texture(tex, uv); return vec4(0.0); }\nvoid main() { color = f(level); }",
        // A varying decides the value, not the flow.
        "void main() { vec2 p = uv.x > 0.5 ? uv : uv.yx; color = texture(tex, p); }",
        // Branches that re-converge before the sample.
        "void main() { vec2 p = uv; if (h > 0.5) { p *= 2.0; } color = texture(tex, p); }",
    ];
    for body in cases {
        let out = fragment(body);
        assert!(w0030(&out).is_empty(), "W0030 on uniform flow: {body}");
        assert!(
            !wgsl(&out).contains(DIRECTIVE),
            "directive written for: {body}"
        );
    }
}

#[test]
fn non_uniform_control_flow_warns_and_writes_the_directive() {
    let cases = [
        // A branch on a varying, on a texture read, on a local assigned in divergent flow.
        "void main() { color = vec4(0.0); if (uv.x > 0.5) color = texture(tex, uv); }",
        "void main() { color = vec4(0.0); if (texture(tex, uv).r > 0.5) color = texture(tex, uv * 2.0); }",
        "void main() { float k = 0.0; if (h > 0.5) k = 1.0; color = vec4(0.0); if (k > 0.5) color = texture(tex, uv); }",
        // A loop bounded by a varying; a sample after a loop left by a divergent break.
        "void main() { color = vec4(0.0); for (int i = 0; i < int(h * 8.0); i++) color += texture(tex, uv); }",
        "void main() { float d = 0.0; while (d < h) { d += 0.1; } color = texture(tex, uv * d); }",
        // A continue on a varying taints the rest of the body.
        "void main() { color = vec4(0.0); for (int i = 0; i < 4; i++) { if (h > 0.5) continue; color += texture(tex, uv); } }",
        // An early return on a varying.
        "void main() { color = vec4(0.0); if (h < 0.1) return; color = texture(tex, uv); }",
        // A helper branching on its parameter, called with a varying; a helper returning early.
        "vec4 f(float s) { if (s > 0.5) return texture(tex, uv); return vec4(0.0); }\nvoid main() { color = f(h); }",
        // An out parameter written from a varying decides the branch.
        "void g(out float x) { x = h; }\nvoid main() { float x; g(x); color = vec4(0.0); if (x > 0.5) color = texture(tex, uv); }",
        // A switch on a varying; a bias; derivatives.
        "void main() { switch (int(h * 3.0)) { case 1: color = texture(tex, uv); break; default: color = vec4(0.0); } }",
        "void main() { color = vec4(0.0); if (h > 0.5) color = texture(tex, uv, 1.0); }",
        "void main() { color = vec4(0.0); if (h > 0.5) color.r = dFdx(h) + fwidth(uv.x); }",
    ];
    for body in cases {
        let out = fragment(body);
        assert!(!w0030(&out).is_empty(), "no W0030 for: {body}");
        assert!(
            wgsl(&out).starts_with(DIRECTIVE),
            "no directive for: {body}"
        );
    }
}

#[test]
fn the_warning_points_at_the_sample_and_the_condition() {
    let out = fragment(
        "void main() {\n    color = vec4(0.0);\n    if (uv.x > 0.5) {\n        color = texture(tex, uv);\n    }\n}",
    );
    let warnings = w0030(&out);
    assert_eq!(warnings.len(), 1);
    let text = out.sources.render(&out.warnings, false);
    assert!(text.contains("s.frag:12:9"), "{text}");
    assert!(
        text.contains("this condition can differ between neighbouring pixels"),
        "{text}"
    );
    assert!(text.contains(DIRECTIVE), "{text}");
}

fn effect(dir: &Path, sampler: &str, uniformity: &str) -> PathBuf {
    write(
        dir,
        &[
            (
                "e.vert",
                "#version 150\nin vec3 position;\nin vec2 texcoord;\nout vec2 uv;\nout float h;\nvoid main() { uv = texcoord; h = position.y; gl_Position = vec4(position, 1.0); }\n",
            ),
            (
                "e.frag",
                "#version 150\nin vec2 uv;\nin float h;\nout vec4 color;\nuniform sampler2D tex;\nvoid main() { color = vec4(0.0); if (h > 0.5) color = texture(tex, uv); }\n",
            ),
            (
                "e.ron",
                &format!(
                    "Effect(name: \"e\", vertex: File(\"e.vert\"), fragment: File(\"e.frag\"), textures: {{ \"tex\": (unit: 0, {sampler}) }}, attributes: {{ \"position\": Position, \"texcoord\": TexCoord }}{uniformity})"
                ),
            ),
        ],
    );
    dir.join("e.ron")
}

#[test]
fn a_base_level_texture_is_sampled_at_level_zero_instead() {
    at_root();
    let dir = tempfile::tempdir().expect("temp dir");
    // No mip chain and one filter: level 0 is what any level of detail would read.
    for sampler in [
        "mipmaps: false, sampler: (min: Linear, mag: Linear)",
        "mipmaps: true, sampler: (min: Nearest, mag: Nearest)",
    ] {
        let out = compile_effect(&effect(dir.path(), sampler, ""), &Options::default())
            .unwrap_or_else(|f| panic!("{}", f.sources.render(&f.diagnostics, false)));
        validate_outputs(&out.files, sampler);
        assert!(w0030(&out).is_empty(), "{sampler}");
        let text = wgsl(&out);
        assert!(!text.contains(DIRECTIVE), "{sampler}");
        assert!(text.contains("textureSampleLevel("), "{sampler}:\n{text}");
        assert!(!text.contains("textureSample("), "{sampler}:\n{text}");
    }
    // Minification and magnification filters differ: the level decides which applies, so a
    // rewrite would change the result.
    let out = compile_effect(
        &effect(
            dir.path(),
            "mipmaps: false, sampler: (min: Nearest, mag: Linear)",
            "",
        ),
        &Options::default(),
    )
    .unwrap_or_else(|f| panic!("{}", f.sources.render(&f.diagnostics, false)));
    assert_eq!(w0030(&out).len(), 1);
    assert!(wgsl(&out).contains(DIRECTIVE));
}

#[test]
fn strict_uniformity_makes_it_an_error() {
    at_root();
    let dir = tempfile::tempdir().expect("temp dir");
    let mipmapped = "sampler: (min: LinearMipmapLinear)";
    let strict = effect(dir.path(), mipmapped, ", uniformity: Strict");
    let f = compile_effect(&strict, &Options::default()).expect_err("strict effect");
    assert!(
        f.diagnostics
            .iter()
            .any(|d| d.code == "W0030" && d.is_error()),
        "{}",
        f.sources.render(&f.diagnostics, false)
    );
    let relaxed = effect(dir.path(), mipmapped, "");
    assert!(compile_effect(&relaxed, &Options::default()).is_ok());
    let options = Options {
        strict_uniformity: true,
        ..Options::default()
    };
    assert!(compile_effect(&relaxed, &options).is_err());
}

#[test]
fn a_wgsl_stage_keeps_its_own_directive() {
    at_root();
    let dir = tempfile::tempdir().expect("temp dir");
    let source = "diagnostic(off, derivative_uniformity);\n@group(1) @binding(0) var t: texture_2d<f32>;\n@group(1) @binding(1) var s: sampler;\n@fragment fn main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {\n    if (uv.x > 0.5) { return textureSample(t, s, uv); }\n    return vec4<f32>(0.0);\n}\n";
    write(dir.path(), &[("s.frag.wgsl", source)]);
    let out = compile_shader(&dir.path().join("s.frag.wgsl"), None, &Options::default())
        .unwrap_or_else(|f| panic!("{}", f.sources.render(&f.diagnostics, false)));
    assert!(w0030(&out).is_empty());
    assert!(wgsl(&out).starts_with(DIRECTIVE));
}

#[test]
fn vertex_stage_texture_reads_take_the_base_level() {
    at_root();
    let path = Path::new("tests/acceptance/gl150_terrain_heightmap.vert");
    let out = compile_shader(path, None, &Options::default())
        .unwrap_or_else(|f| panic!("{}", f.sources.render(&f.diagnostics, false)));
    validate_outputs(&out.files, "terrain");
    let text = wgsl(&out);
    assert!(text.contains("textureSampleLevel("), "{text}");
    assert!(!text.contains(DIRECTIVE));
}

/// The acceptance corpus and the library: W0030 fires on exactly the shaders whose control flow
/// diverges before a derivative (each checked by hand, and by Chrome in `browser.rs`), and the
/// other lints only on the shaders that break their rule on purpose.
#[test]
fn w0030_fires_exactly_on_the_divergent_shaders() {
    at_root();
    let expected = [
        "es100_distance_detail.frag",
        "es100_projective_decal.frag",
        "es300_derivative_branch.frag",
        "gl120_early_return.frag",
        "gl120_loop_break_raymarch.frag",
        "gl120_projective_texture.frag",
        "gl130_detail_branch.frag",
        "gl140_lod_fade_branch.frag",
        "gl150_triplanar_branch.frag",
        "gl330_divergent_control_flow.frag",
        "gl330_relief_mapping.frag",
        "gl420_parallax.frag",
        "gl430_grid_fwidth_branch.frag",
        "noversion_divergent_lookup.frag",
    ];
    let mut fired = Vec::new();
    let files = crate::acceptance::corpus();
    for path in &files {
        let out = compile_shader(path, None, &Options::default())
            .unwrap_or_else(|f| panic!("{}", f.sources.render(&f.diagnostics, false)));
        // The numeric and domain lints fire only where their rule holds: the built-in tests
        // that call asin/acos of an unclamped product and atan of a quotient, on purpose.
        let others: Vec<&str> = out
            .warnings
            .iter()
            .filter(|d| d.code != "W0030")
            .map(|d| d.code.as_str())
            .collect();
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let expected_lints: &[&str] = match name.as_str() {
            "es100_atan_quadrants.frag" => &["W0021"],
            "es100_trig_builtins.frag" | "gl110_conf_builtin_trig.frag" => &["W0020"],
            "gl330_trig_hyperbolic.frag" => &["W0020", "W0021"],
            _ => &[],
        };
        let mut distinct = others.clone();
        distinct.dedup();
        assert_eq!(distinct, expected_lints, "{}", path.display());
        if !w0030(&out).is_empty() {
            fired.push(
                path.file_name()
                    .map(|n| n.to_string_lossy().into_owned())
                    .unwrap_or_default(),
            );
        }
    }
    assert_eq!(fired, expected);
    for entry in std::fs::read_dir("effects").expect("effects") {
        let path = entry.expect("entry").path();
        if path.extension().is_some_and(|x| x == "ron") {
            let out = compile_effect(&path, &Options::default())
                .unwrap_or_else(|f| panic!("{}", f.sources.render(&f.diagnostics, false)));
            assert!(w0030(&out).is_empty(), "{}", path.display());
        }
    }
}
