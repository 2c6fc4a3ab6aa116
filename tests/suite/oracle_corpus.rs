//! The OpenGL oracle over the acceptance corpus: every shader that OpenGL can run is driven
//! with a generated partner stage and drawn by effectc (wgpu, lavapipe) and by OpenGL
//! (llvmpipe, the original GLSL), and the frames are held together.
//!
//! A vertex shader is paired with a fragment stage that writes out its varyings (each
//! component weighted and folded into the colour); a fragment shader is fed by a vertex stage
//! that writes its varyings as deterministic functions of the position and texture
//! coordinates. Both generated stages speak the corpus shader's dialect (its `#version` line,
//! `attribute`/`varying` or `in`/`out`, ES precision). Uniforms without a semantic get
//! deterministic values by type (identity matrices, so positions stay on screen), textures
//! procedural sources with distinct texels (a UV test pattern, the labelled test cube map,
//! depth from the pattern's red channel). The shaders that cannot be driven are counted by
//! reason, and the reasons are fixed: a new one fails the test.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use effectc_compiler::Stage;
use effectc_compiler::bundle::Bundle;
use effectc_compiler::effect::TextureKind;
use effectc_runtime::{Frame, Scene, scene};

use crate::oracle::{Difference, difference, gl_available};
use crate::render::gpu;

/// Why a corpus shader is not driven.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum NotDriven {
    /// Vulkan GLSL (`vk*`): separate texture and sampler objects and descriptor sets are not
    /// OpenGL's GLSL.
    VulkanGlsl,
    /// Reads or writes the compatibility profile's varyings (`gl_Color`, `gl_TexCoord[n]`,
    /// `gl_FrontColor`, `gl_FogFragCoord`): the generated partner stage does not speak them.
    CompatibilityVaryings,
    /// An interface block or an integer varying between the stages.
    BlockOrIntegerVarying,
    /// An integer vertex attribute (the meshes' streams are floats).
    IntegerAttribute,
    /// Inputs or outputs in an interface block (`in VS_OUT { … } fs_in;`): the generated
    /// partner stage declares loose varyings, which OpenGL does not link to a block.
    InterfaceBlock,
    /// Several fragment outputs (a G-buffer): a scene's frame is one colour target.
    SeveralOutputs,
    /// Positions from a constant array indexed by `gl_VertexID` (an attribute-less full-screen
    /// triangle): it needs a draw of its own three vertices, and the generated mesh has more,
    /// whose indices would read past the array (undefined in GLSL).
    VertexIdArray,
    /// A derivative (or an implicit-LOD lookup) in non-uniform control flow (W0030): GLSL
    /// leaves its value undefined there, so two drivers may differ and both be right.
    DivergentDerivatives,
}

/// The dialect of a shader, read from its `#version` line.
struct Dialect {
    /// The `#version` line as written (empty: none, GLSL 1.10).
    version: String,
    /// `in`/`out` rather than `attribute`/`varying`/`gl_FragColor`.
    modern: bool,
    /// ESSL: the fragment stage needs a default float precision.
    es: bool,
}

fn dialect(text: &str) -> Dialect {
    let version = text
        .lines()
        .map(str::trim)
        .find(|l| l.starts_with("#version"))
        .unwrap_or("")
        .to_string();
    let number: u32 = version
        .split_whitespace()
        .nth(1)
        .and_then(|n| n.parse().ok())
        .unwrap_or(110);
    let es = version.contains(" es") || number == 100;
    Dialect {
        modern: number >= 130 && number != 100,
        es,
        version,
    }
}

/// The deterministic value a generated vertex stage gives a varying of type `ty`, the `k`-th.
fn varying_value(ty: &str, k: usize) -> Option<String> {
    let c = |i: usize| {
        let a = 0.31 + 0.17 * ((k * 4 + i) % 7) as f32;
        let b = 0.23 + 0.11 * ((k * 4 + i) % 5) as f32;
        format!(
            "(0.5 + 0.45 * sin({a:.2} * effectc_uv.x * 6.0 + {b:.2} * effectc_uv.y * 6.0 + {i}.0))"
        )
    };
    Some(match ty {
        "float" => c(0),
        "vec2" => format!("vec2({}, {})", c(0), c(1)),
        "vec3" => format!("vec3({}, {}, {})", c(0), c(1), c(2)),
        "vec4" => format!("vec4({}, {}, {}, {})", c(0), c(1), c(2), c(3)),
        _ => return None,
    })
}

/// The colour a generated fragment stage folds a varying into: every component weighted.
fn folded(name: &str, ty: &str, k: usize) -> Option<String> {
    let w = |i: usize| 0.21 + 0.13 * ((k + i) % 6) as f32;
    Some(match ty {
        "float" => format!("vec3({name}) * {:.2}", w(0)),
        "vec2" => format!("vec3({name}, {name}.x - {name}.y) * {:.2}", w(1)),
        "vec3" => format!("{name} * {:.2}", w(2)),
        "vec4" => format!("({name}.xyz + {name}.w) * {:.2}", w(3)),
        _ => return None,
    })
}

/// The partner stage for a corpus shader of `stage`, or why there is none. With `locations`
/// (a corpus shader that places its varyings), the partner places them at the same locations.
fn partner(
    stage: Stage,
    d: &Dialect,
    bundle: &Bundle,
    locations: bool,
) -> Result<String, NotDriven> {
    let at = |location: u32| {
        if locations {
            format!("layout(location = {location}) ")
        } else {
            String::new()
        }
    };
    let mut s = String::new();
    if !d.version.is_empty() {
        let _ = writeln!(s, "{}", d.version);
    }
    if bundle
        .varyings
        .iter()
        .any(|v| v.name.starts_with("effectc_") || v.name.starts_with("gl_"))
    {
        return Err(NotDriven::CompatibilityVaryings);
    }
    if bundle.varyings.iter().any(|v| v.name.contains('.')) {
        return Err(NotDriven::BlockOrIntegerVarying);
    }
    let (vin, vout, fin) = if d.modern {
        ("in", "out", "in")
    } else {
        ("attribute", "varying", "varying")
    };
    match stage {
        // The corpus shader is a fragment stage: write its inputs.
        Stage::Fragment => {
            let _ = writeln!(s, "{vin} vec4 effectc_position;\n{vin} vec2 effectc_uv;");
            let mut body = String::new();
            for (k, v) in bundle.varyings.iter().enumerate() {
                let value = varying_value(&v.ty, k).ok_or(NotDriven::BlockOrIntegerVarying)?;
                let _ = writeln!(s, "{}{vout} {} {};", at(v.location), v.ty, v.name);
                let _ = writeln!(body, "    {} = {value};", v.name);
            }
            let _ = write!(
                s,
                "void main() {{\n{body}    gl_Position = vec4(effectc_position.xy, 0.0, 1.0);\n}}\n"
            );
        }
        // The corpus shader is a vertex stage: fold its outputs into the colour.
        Stage::Vertex => {
            if d.es {
                let _ = writeln!(s, "precision highp float;");
            }
            let mut sum = String::from("vec3(0.1)");
            for (k, v) in bundle.varyings.iter().enumerate() {
                let term = folded(&v.name, &v.ty, k).ok_or(NotDriven::BlockOrIntegerVarying)?;
                let _ = writeln!(s, "{}{fin} {} {};", at(v.location), v.ty, v.name);
                let _ = write!(sum, " + {term}");
            }
            let colour = format!("vec4(0.5 + 0.5 * sin({sum}), 1.0)");
            if d.modern {
                let _ = write!(
                    s,
                    "out vec4 effectc_colour;\nvoid main() {{\n    effectc_colour = {colour};\n}}\n"
                );
            } else {
                let _ = write!(s, "void main() {{\n    gl_FragColor = {colour};\n}}\n");
            }
        }
    }
    Ok(s)
}

/// The text without its comments.
fn without_comments(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while !rest.is_empty() {
        if let Some(r) = rest.strip_prefix("//") {
            rest = r.find('\n').map_or("", |i| &r[i..]);
        } else if let Some(r) = rest.strip_prefix("/*") {
            rest = r.find("*/").map_or("", |i| &r[i + 2..]);
        } else {
            let c = rest.chars().next().unwrap_or(' ');
            out.push(c);
            rest = &rest[c.len_utf8()..];
        }
    }
    out
}

/// Whether the text declares an `in` or `out` interface block (`out VS_OUT {`).
fn has_interface_block(code: &str) -> bool {
    let words: Vec<&str> = code
        .split(|c: char| !(c.is_alphanumeric() || c == '_' || c == '{'))
        .filter(|w| !w.is_empty())
        .collect();
    words.windows(3).any(|w| {
        let direction = w[0] == "in" || w[0] == "out";
        direction && (w[1].ends_with('{') || w[2].starts_with('{'))
    })
}

/// Whether the stage gives its varyings (a vertex stage's outputs, a fragment stage's inputs)
/// explicit locations.
fn places_varyings(code: &str, stage: Stage) -> bool {
    let varying = if stage == Stage::Vertex { "out" } else { "in" };
    code.lines().any(|l| {
        l.contains("location")
            && l.split(|c: char| !c.is_alphanumeric())
                .any(|w| w == varying)
    })
}

/// Whether a fragment stage writes more than one output.
fn several_outputs(code: &str) -> bool {
    let squashed: String = code.chars().filter(|c| !c.is_whitespace()).collect();
    squashed.contains("gl_FragData[1]") || squashed.contains("location=1)out")
}

/// A procedural source with distinct texels for a texture of `kind`.
fn texture_source(kind: TextureKind) -> &'static str {
    match kind {
        TextureKind::Tex2D => "Procedural(UvTest(size: 64, cells: 4))",
        TextureKind::Cube => "Procedural(CubeTest(size: 32))",
        TextureKind::Tex2DArray => {
            "Layers([Procedural(UvTest(size: 32, cells: 4)), Procedural(Grid(size: 32, cells: 4))])"
        }
        TextureKind::Depth2D => "Depth(Procedural(UvTest(size: 32, cells: 4)))",
        TextureKind::DepthCube => "Depth(Procedural(CubeTest(size: 32)))",
        TextureKind::Depth2DArray => {
            "Depth(Layers([Procedural(UvTest(size: 32, cells: 4)), Procedural(Grid(size: 32, cells: 4))]))"
        }
    }
}

/// A deterministic value of a uniform's type, in the scene format's spelling.
fn uniform_value(ty: &str, k: usize) -> Option<String> {
    let f = |i: usize| 0.25 + 0.125 * ((k + i) % 6) as f32;
    Some(match ty {
        "float" => format!("Float({})", f(0)),
        "vec2" => format!("Vec2(({}, {}))", f(0), f(1)),
        "vec3" => format!("Vec3(({}, {}, {}))", f(0), f(1), f(2)),
        "vec4" => format!("Vec4(({}, {}, {}, {}))", f(0), f(1), f(2), f(3)),
        "int" => format!("Int({})", 1 + k % 3),
        "uint" => format!("UInt({})", 1 + k % 3),
        "bool" => "Bool(true)".into(),
        "mat3" => "Mat3((1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0))".into(),
        "mat4" => {
            "Mat4((1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0))"
                .into()
        }
        _ => return None,
    })
}

/// Writes the effect and scene that drive `shader` into `dir`; the scene's path, or why the
/// shader cannot be driven.
fn drive(shader: &Path, dir: &Path) -> Result<std::path::PathBuf, NotDriven> {
    let name = shader
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    if name.starts_with("vk") {
        return Err(NotDriven::VulkanGlsl);
    }
    let text = std::fs::read_to_string(shader).expect("corpus shader");
    let out = effectc_compiler::compile_shader(shader, None, &Default::default())
        .unwrap_or_else(|f| panic!("{name}: {}", f.sources.render(&f.diagnostics, false)));
    let bundle = &out.bundle;
    let stage = effectc_compiler::stage_from_path(shader).expect("a stage");
    let code = without_comments(&text);
    if has_interface_block(&code) {
        return Err(NotDriven::InterfaceBlock);
    }
    if code.replace(' ', "").contains("[gl_VertexID]") {
        return Err(NotDriven::VertexIdArray);
    }
    if stage == Stage::Fragment && several_outputs(&code) {
        return Err(NotDriven::SeveralOutputs);
    }
    if out.warnings.iter().any(|w| w.code == "W0030") {
        return Err(NotDriven::DivergentDerivatives);
    }
    let d = dialect(&text);
    let number: u32 = d
        .version
        .split_whitespace()
        .nth(1)
        .and_then(|n| n.parse().ok())
        .unwrap_or(110);
    let partner = partner(
        stage,
        &d,
        bundle,
        number >= 410 && places_varyings(&code, stage),
    )?;
    let (vertex, fragment) = match stage {
        Stage::Vertex => (name.as_str(), "partner.frag"),
        Stage::Fragment => ("partner.vert", name.as_str()),
    };
    std::fs::write(dir.join(&name), &text).expect("write the shader");
    std::fs::write(
        dir.join(if stage == Stage::Vertex {
            "partner.frag"
        } else {
            "partner.vert"
        }),
        partner,
    )
    .expect("write the partner");

    // Attributes: the partner's by name; a corpus vertex stage's by its standard names, else
    // by type in turn (any mapping will do: both renderers read the same streams).
    let mut attributes = String::new();
    if stage == Stage::Fragment {
        attributes.push_str(r#""effectc_position": Position, "effectc_uv": TexCoord,"#);
    } else {
        let mut vectors = ["Position", "Normal", "Tangent", "Color"].into_iter();
        for v in &bundle.vertex_inputs {
            let semantic = match (v.semantic, v.format.name()) {
                (Some(s), _) => format!("{s:?}"),
                (None, f) if f.starts_with("Sint") || f.starts_with("Uint") => {
                    return Err(NotDriven::IntegerAttribute);
                }
                (None, "Float32x2") => "TexCoord".into(),
                (None, "Float32") => "FogCoord".into(),
                (None, _) => vectors.next().unwrap_or("Color").into(),
            };
            if !v.name.starts_with("gl_") && !v.name.starts_with("effectc_") {
                let _ = write!(attributes, r#""{}": {semantic}, "#, v.name);
            }
        }
    }
    let mut textures = String::new();
    let mut units = String::new();
    for t in &bundle.textures {
        let _ = write!(
            textures,
            r#""{}": (unit: {}, kind: {:?}), "#,
            t.uniform, t.unit, t.kind
        );
        let _ = write!(units, "{}: {}, ", t.unit, texture_source(t.kind));
    }
    let mut uniforms = String::new();
    let mut values = BTreeMap::new();
    if let Some(block) = &bundle.uniform_block {
        for (k, m) in block.members.iter().enumerate() {
            if m.semantic.is_some() || m.name.starts_with("effectc_") || m.name.contains('.') {
                continue;
            }
            // A frame-size uniform gets the frame's size, as a program passes it: with a
            // made-up small one, `1.0 / resolution` sends a blur's taps several texture widths
            // away, where the two drivers' sampling differs (measured: 23 levels on 8 % of the
            // channels of es300_preprocessor_quality.frag; within 1 level at 48 × 48).
            let lower = m.name.to_lowercase();
            let frame_size = ["resolution", "screensize", "viewport", "framesize"]
                .iter()
                .any(|w| lower.contains(w));
            let v = match uniform_value(&m.ty, k) {
                Some(_) if frame_size && m.ty == "vec2" => "Vec2((48.0, 48.0))".to_string(),
                Some(v) => v,
                None => continue,
            };
            match m.array {
                Some(a) => {
                    for i in 0..a.count.min(16) {
                        values.insert(
                            format!("{}[{i}]", m.name),
                            uniform_value(&m.ty, k + i as usize).unwrap_or(v.clone()),
                        );
                    }
                }
                None => {
                    values.insert(m.name.clone(), v);
                }
            }
        }
    }
    for (n, v) in &values {
        let _ = write!(uniforms, r#""{n}": {v}, "#);
    }
    let effect = format!(
        r#"Effect(
    name: "corpus",
    vertex: File("{vertex}"),
    fragment: File("{fragment}"),
    textures: {{ {textures} }},
    attributes: {{ {attributes} }},
    render: (cull: None),
)"#
    );
    std::fs::write(dir.join("effect.ron"), effect).expect("write the effect");
    let scene = format!(
        r#"Scene(
    output: (width: 48, height: 48),
    camera: (position: (0.3, 0.4, 2.5), target: (0.0, 0.0, 0.0)),
    lights: [(position: (1.0, 2.0, 3.0), color: (1.0, 0.9, 0.8))],
    objects: [(
        name: "plane",
        mesh: Plane(size: 1.6, repeat: 1.0, segments: 4),
        effect: "effect.ron",
        textures: {{ {units} }},
        uniforms: {{ {uniforms} }},
    )],
)"#
    );
    let path = dir.join("scene.ron");
    std::fs::write(&path, scene).expect("write the scene");
    Ok(path)
}

/// The share of channels more than two levels from OpenGL's a driven shader may reach: 1 %,
/// where the measured worst of the agreeing shaders is well below (most agree exactly).
fn bound(shader: &str) -> f64 {
    match shader {
        // Its atlas coordinates wrap with fract(): where a last-bit difference puts a pixel on
        // the other side of the wrap it reads a texel of the far edge. Measured 1.27 %.
        "es100_smooth_layout_identifiers.frag" => 0.02,
        // Film grain from `fract(sin(x) * 43758.5453)`: a last-bit difference in x gives another
        // grain value, so every pixel may differ by up to the grain's amplitude (0.05, 13
        // levels), which it reaches; measured 24.9 % of channels, largest 13.
        "gl330_uniform_initialisers.frag" => 0.3,
        _ => 0.01,
    }
}

/// Shaders not driven, by reason, as measured: a change in these counts fails the test.
const NOT_DRIVEN: &[(NotDriven, usize)] = &[
    (NotDriven::VulkanGlsl, 13),
    (NotDriven::CompatibilityVaryings, 15),
    (NotDriven::BlockOrIntegerVarying, 7),
    (NotDriven::InterfaceBlock, 18),
    (NotDriven::SeveralOutputs, 3),
    (NotDriven::VertexIdArray, 1),
    (NotDriven::DivergentDerivatives, 13),
];

/// What the oracle found that effectc does not yet do as OpenGL does, shader by shader: each is
/// an open finding of issue 26, to be fixed in the compiler or the runtime and then removed
/// here. The test fails when a shader differs that is not listed, and when a listed one stops
/// differing (so the list only shrinks).
const FINDINGS: &[(&str, &str)] = &[
    (
        "es300_uniform_loop_ssao.frag",
        "a `float` fragment output, drawn since the legalizer writes narrow outputs as vec4 (the rest 0, alpha 1); 8.8 % of channels still differ, largest 255: GL leaves an RGBA8 buffer's green and blue undefined for it, and its occlusion counts threshold comparisons, which a last-bit difference flips; not yet told apart",
    ),
    (
        "gl140_std140_nested.frag",
        "OpenGL (Mesa) refuses a uniform block with an instance name in GLSL 1.40 (1.50 or ES 3.00 needed); glslang and effectc accept it",
    ),
    ("gl140_uniform_block_instance.vert", "as above"),
];

#[test]
fn every_corpus_shader_that_opengl_runs_draws_as_opengl_draws_it() {
    let Some(gpu) = gpu() else { return };
    if !gl_available() {
        return;
    }
    let corpus = crate::acceptance::corpus();
    let mut not_driven: BTreeMap<NotDriven, Vec<String>> = BTreeMap::new();
    let mut failures = Vec::new();
    let mut driven = Vec::new();
    for shader in &corpus {
        let name = shader
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let dir = tempfile::tempdir().expect("temp dir");
        let path = match drive(shader, dir.path()) {
            Ok(p) => p,
            Err(why) => {
                not_driven.entry(why).or_default().push(name);
                continue;
            }
        };
        let gl = match effectc_gl::render(&path, &effectc_gl::Options::default()) {
            Ok(d) => d.frame,
            Err(e) => {
                failures.push(format!("{name}: OpenGL: {e}"));
                continue;
            }
        };
        let ours: Frame = match Scene::load(gpu, &path, &scene::Options::default())
            .and_then(|mut s| s.render(gpu))
        {
            Ok(f) => f,
            Err(e) => {
                failures.push(format!("{name}: effectc: {e}"));
                continue;
            }
        };
        let d: Difference = difference(&ours, &gl);
        if d.over_two > bound(&name) {
            failures.push(format!(
                "{name}: {:.3}% of channels more than two levels from OpenGL's, largest {}",
                d.over_two * 100.0,
                d.max
            ));
        }
        driven.push((name, d));
    }
    let worst = driven
        .iter()
        .map(|(_, d)| d.over_two)
        .fold(0.0f64, f64::max);
    for f in &failures {
        eprintln!("finding: {f}");
    }
    eprintln!(
        "corpus against OpenGL: {} of {} driven, worst {:.3}% of channels more than two levels apart; not driven: {:?}",
        driven.len(),
        corpus.len(),
        worst * 100.0,
        not_driven
            .iter()
            .map(|(k, v)| (k, v.len()))
            .collect::<Vec<_>>()
    );
    let known = |f: &String| {
        FINDINGS
            .iter()
            .any(|(n, _)| f.starts_with(&format!("{n}:")))
    };
    let new: Vec<&String> = failures.iter().filter(|f| !known(f)).collect();
    assert!(
        new.is_empty(),
        "{} shaders differ from OpenGL:\n{}",
        new.len(),
        new.iter()
            .map(|s| s.as_str())
            .collect::<Vec<_>>()
            .join("\n")
    );
    let fixed: Vec<&str> = FINDINGS
        .iter()
        .map(|(n, _)| *n)
        .filter(|n| !failures.iter().any(|f| f.starts_with(&format!("{n}:"))))
        .collect();
    assert!(
        fixed.is_empty(),
        "these agree with OpenGL now: remove them from FINDINGS: {fixed:?}"
    );
    let counts: Vec<(NotDriven, usize)> = not_driven.iter().map(|(k, v)| (*k, v.len())).collect();
    assert_eq!(
        counts, NOT_DRIVEN,
        "shaders not driven changed: {not_driven:#?}"
    );
}
