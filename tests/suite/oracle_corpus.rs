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
    /// `invariant` or `sample` varyings (or `#pragma STDGL invariant(all)`), which the other
    /// stage must declare alike to link (ESSL); the generated partner declares plain ones.
    QualifiedVaryings,
    /// `#version 460`: Mesa 22.3's OpenGL reads GLSL up to 4.50.
    Glsl460,
}

/// The dialect of a shader, read from its `#version` line.
struct Dialect {
    /// The `#version` line as written (empty: none, GLSL 1.10).
    version: String,
    /// `in`/`out` rather than `attribute`/`varying`/`gl_FragColor`.
    modern: bool,
    /// ESSL: the fragment stage needs a default float precision.
    es: bool,
    /// The version number (110 without a `#version`).
    number: u32,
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
        number,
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

/// A procedural source with distinct texels for a texture of `kind` on `unit`. Each unit gets
/// another picture: with one picture on every unit, a shader that combines two textures (an
/// SSAO kernel's noise with its normals) may compute `normalize(a - a)`, which GLSL leaves
/// undefined.
fn texture_source(kind: TextureKind, unit: u32) -> String {
    let pictures = [
        "Procedural(UvTest(size: 64, cells: 4))",
        "Procedural(Checker(size: 64, squares: 8, a: (0.8, 0.55, 0.25), b: (0.15, 0.35, 0.6)))",
        "Procedural(Bumps(size: 64, count: 5))",
        "Procedural(Grid(size: 64, cells: 4))",
    ];
    let picture = pictures[unit as usize % pictures.len()];
    let other = pictures[(unit as usize + 1) % pictures.len()];
    match kind {
        TextureKind::Tex2D => picture.to_string(),
        TextureKind::Cube => "Procedural(CubeTest(size: 32))".into(),
        TextureKind::Tex2DArray => format!("Layers([{picture}, {other}])"),
        TextureKind::Depth2D => format!("Depth({picture})"),
        TextureKind::DepthCube => "Depth(Procedural(CubeTest(size: 32)))".into(),
        TextureKind::Depth2DArray => format!("Depth(Layers([{picture}, {other}]))"),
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

/// A corpus shader, read and compiled on its own.
struct Shader {
    name: String,
    text: String,
    /// The text without comments.
    code: String,
    stage: Stage,
    dialect: Dialect,
    bundle: Bundle,
    /// W0030: a derivative in non-uniform control flow.
    divergent: bool,
}

fn load(shader: &Path) -> Shader {
    let name = shader
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let text = std::fs::read_to_string(shader).expect("corpus shader");
    let out = effectc_compiler::compile_shader(shader, None, &Default::default())
        .unwrap_or_else(|f| panic!("{name}: {}", f.sources.render(&f.diagnostics, false)));
    Shader {
        stage: effectc_compiler::stage_from_path(shader).expect("a stage"),
        code: without_comments(&text),
        dialect: dialect(&text),
        divergent: out.warnings.iter().any(|w| w.code == "W0030"),
        bundle: out.bundle,
        name,
        text,
    }
}

/// What keeps a shader from being drawn, alone or with its own partner.
fn obstacle(s: &Shader) -> Option<NotDriven> {
    if s.name.starts_with("vk") {
        return Some(NotDriven::VulkanGlsl);
    }
    if s.code.replace(' ', "").contains("[gl_VertexID]") {
        return Some(NotDriven::VertexIdArray);
    }
    if s.stage == Stage::Fragment && several_outputs(&s.code) {
        return Some(NotDriven::SeveralOutputs);
    }
    if s.divergent {
        return Some(NotDriven::DivergentDerivatives);
    }
    if s.dialect.number == 460 {
        return Some(NotDriven::Glsl460);
    }
    None
}

/// Whether a stage declares varyings the generated partner cannot match: `invariant` or
/// `sample` ones, or all of them invariant by `#pragma STDGL invariant(all)`.
fn qualified_varyings(code: &str) -> bool {
    code.contains("invariant(all)")
        || code.lines().any(|l| {
            let words: Vec<&str> = l.split_whitespace().collect();
            let qualified = words.iter().any(|w| *w == "invariant" || *w == "sample");
            let varying = words
                .iter()
                .any(|w| ["in", "out", "varying", "centroid"].contains(w));
            qualified && varying && !l.contains("gl_Position")
        })
}

/// The corpus's own partner of a shader: the other stage of the same name (`phong.vert` and
/// `phong.frag`), a program as its tutorial wrote it.
fn own_partner(shader: &Path) -> Option<std::path::PathBuf> {
    let other = match shader.extension()?.to_str()? {
        "vert" => "frag",
        "vs" => "fs",
        _ => return None,
    };
    let p = shader.with_extension(other);
    p.exists().then_some(p)
}

/// Writes the effect and scene that drive `shader` on its own, with a generated partner stage,
/// into `dir`; the scene's path, or why the shader cannot be driven.
fn drive(shader: &Shader, dir: &Path) -> Result<std::path::PathBuf, NotDriven> {
    if let Some(why) = obstacle(shader) {
        return Err(why);
    }
    if has_interface_block(&shader.code) {
        return Err(NotDriven::InterfaceBlock);
    }
    if qualified_varyings(&shader.code) {
        return Err(NotDriven::QualifiedVaryings);
    }
    let d = &shader.dialect;
    let stage = shader.stage;
    let partner = partner(
        stage,
        d,
        &shader.bundle,
        // Varyings take locations from GLSL 4.10 and ESSL 3.10.
        (d.number >= 410 || (d.es && d.number >= 310)) && places_varyings(&shader.code, stage),
    )?;
    let (vertex, fragment) = match stage {
        Stage::Vertex => (shader.name.as_str(), "partner.frag"),
        Stage::Fragment => ("partner.vert", shader.name.as_str()),
    };
    std::fs::write(dir.join(&shader.name), &shader.text).expect("write the shader");
    std::fs::write(
        dir.join(if stage == Stage::Vertex {
            fragment
        } else {
            vertex
        }),
        partner,
    )
    .expect("write the partner");
    let corpus_vertex = (stage == Stage::Vertex).then_some(&shader.bundle);
    write_scene(dir, (vertex, corpus_vertex), fragment, &[&shader.bundle])
}

/// Writes the effect and scene that draw a corpus vertex shader with its own fragment shader.
fn drive_pair(
    vertex: &Shader,
    fragment: &Shader,
    dir: &Path,
) -> Result<std::path::PathBuf, NotDriven> {
    if let Some(why) = obstacle(vertex).or(obstacle(fragment)) {
        return Err(why);
    }
    for s in [vertex, fragment] {
        std::fs::write(dir.join(&s.name), &s.text).expect("write the shader");
    }
    write_scene(
        dir,
        (&vertex.name, Some(&vertex.bundle)),
        &fragment.name,
        &[&vertex.bundle, &fragment.bundle],
    )
}

/// Writes `effect.ron` and `scene.ron` for the stages `vertex` and `fragment` in `dir`: the
/// attributes of a corpus vertex stage (else the generated one's), and the textures and
/// uniforms of every stage's `bundles` (a texture both stages name is one unit; units the
/// stages share for different textures are moved apart).
fn write_scene(
    dir: &Path,
    (vertex, corpus_vertex): (&str, Option<&Bundle>),
    fragment: &str,
    bundles: &[&Bundle],
) -> Result<std::path::PathBuf, NotDriven> {
    // Attributes: the partner's by name; a corpus vertex stage's by its standard names, else
    // by type in turn (any mapping will do: both renderers read the same streams).
    let mut attributes = String::new();
    match corpus_vertex {
        None => attributes.push_str(r#""effectc_position": Position, "effectc_uv": TexCoord,"#),
        Some(bundle) => {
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
    }
    let mut units: BTreeMap<&str, (u32, TextureKind)> = BTreeMap::new();
    for t in bundles.iter().flat_map(|b| &b.textures) {
        if units.contains_key(t.uniform.as_str()) {
            continue;
        }
        let mut unit = t.unit;
        while units.values().any(|(u, _)| *u == unit) {
            unit += 1;
        }
        units.insert(&t.uniform, (unit, t.kind));
    }
    let mut textures = String::new();
    let mut sources = String::new();
    for (uniform, (unit, kind)) in &units {
        let _ = write!(textures, r#""{uniform}": (unit: {unit}, kind: {kind:?}), "#);
        let _ = write!(sources, "{unit}: {}, ", texture_source(*kind, *unit));
    }
    let mut values = BTreeMap::new();
    for block in bundles.iter().filter_map(|b| b.uniform_block.as_ref()) {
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
                        values.entry(format!("{}[{i}]", m.name)).or_insert_with(|| {
                            uniform_value(&m.ty, k + i as usize).unwrap_or(v.clone())
                        });
                    }
                }
                None => {
                    values.entry(m.name.clone()).or_insert(v);
                }
            }
        }
    }
    let mut uniforms = String::new();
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
        textures: {{ {sources} }},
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
        // levels), which it reaches; measured 26.7 % of channels, largest 12 (24.9 % before
        // triangles were drawn from GL's provoking vertex: the interpolation's last bits moved).
        "gl330_uniform_initialisers.frag" => 0.3,
        // SSAO: it counts 16 threshold comparisons of depths sampled at computed positions, so a
        // last-bit difference flips a step of 16 levels; and its TBN normalises `randomVec -
        // normal * dot(randomVec, normal)`, zero (undefined) where the noise and normal texels
        // are parallel. Measured 2.45 % (7 % of the pixels' red; OpenGL and effectc both
        // write 0 to the green and blue a `float` output leaves undefined).
        "es300_uniform_loop_ssao.frag" => 0.03,
        _ => 0.01,
    }
}

/// Shaders not driven, by reason, as measured: a change in these counts fails the test.
const NOT_DRIVEN: &[(NotDriven, usize)] = &[
    (NotDriven::VulkanGlsl, 13),
    (NotDriven::CompatibilityVaryings, 3),
    (NotDriven::BlockOrIntegerVarying, 3),
    (NotDriven::IntegerAttribute, 4),
    (NotDriven::InterfaceBlock, 7),
    (NotDriven::SeveralOutputs, 3),
    (NotDriven::VertexIdArray, 1),
    (NotDriven::DivergentDerivatives, 14),
    (NotDriven::Glsl460, 1),
];

/// What the oracle found that effectc does not yet do as OpenGL does, program by program: each
/// is an open finding of issue 26, to be fixed in the compiler or the runtime and then removed
/// here. The test fails when a program differs that is not listed, and when a listed one stops
/// differing (so the list only shrinks).
const FINDINGS: &[(&str, &str)] = &[
    // Accepted by glslang and effectc, refused by Mesa: portability warnings (issue 27).
    (
        "gl140_std140_nested.frag",
        "Mesa refuses a uniform block with an instance name in GLSL 1.40 (1.50 or ESSL 3.00 needed)",
    ),
    ("gl140_uniform_block_instance.vert", "as above"),
    (
        "es100_shader_texture_lod.frag",
        "Mesa refuses GL_EXT_shader_texture_lod in an ESSL 1.00 fragment shader",
    ),
    (
        "gl440_block_member_location.vert+gl440_block_member_location.frag",
        "Mesa refuses a location on a member of an interface block (`in VS_OUT { layout(location = 2) vec3 n; }`)",
    ),
    // effectc draws another picture than OpenGL.
    (
        "gl130_clip_distance.vert+gl130_clip_distance.frag",
        "`gl_ClipDistance` (and `gl_CullDistance`) are written as plain varyings, so nothing is clipped (WebGPU's clip-distances feature: issue 27)",
    ),
    (
        "gl130_conf_clip_distance.vert+gl130_conf_clip_distance.frag",
        "as above",
    ),
    (
        "gl450_clip_cull_distance.vert+gl450_clip_cull_distance.frag",
        "as above",
    ),
    // effectc cannot draw what OpenGL draws.
    (
        "gl330_instance_matrix_attribute.vert",
        "a `mat4` attribute is reflected as four columns `aInstanceMatrix[0]`…`[3]`, which an effect file cannot name (E0130)",
    ),
];

#[test]
fn every_corpus_shader_that_opengl_runs_draws_as_opengl_draws_it() {
    let Some(gpu) = gpu() else { return };
    if !gl_available() {
        return;
    }
    // `EFFECTC_CORPUS_ONLY=a,b` draws only the shaders whose file names contain `a` or `b` (for
    // writing new corpus shaders) and then checks no counts: the full run is CI's.
    let only: Option<Vec<String>> = std::env::var("EFFECTC_CORPUS_ONLY")
        .ok()
        .map(|v| v.split(',').map(str::to_string).collect());
    let corpus: Vec<_> = crate::acceptance::corpus()
        .into_iter()
        .filter(|p| {
            only.as_ref().is_none_or(|only| {
                let name = p.file_name().map(|n| n.to_string_lossy().into_owned());
                only.iter()
                    .any(|o| name.as_ref().is_some_and(|n| n.contains(o.as_str())))
            })
        })
        .collect();
    let shaders: BTreeMap<String, Shader> = corpus
        .iter()
        .map(|p| {
            let s = load(p);
            (s.name.clone(), s)
        })
        .collect();
    // Each shader alone, then each vertex shader with its own fragment shader: a shader is
    // driven when either draws it.
    // `EFFECTC_CORPUS_KEEP=DIR` keeps each program's effect and scene in DIR/NAME, to draw again
    // with `effectc render DIR/NAME/scene.ron --via gl --compare`.
    let keep = std::env::var_os("EFFECTC_CORPUS_KEEP").map(std::path::PathBuf::from);
    let mut temporary = Vec::new();
    let mut folder = |name: &str| match &keep {
        Some(keep) => {
            let dir = keep.join(name);
            std::fs::create_dir_all(&dir).expect("the kept folder");
            dir
        }
        None => {
            let dir = tempfile::tempdir().expect("temp dir");
            let path = dir.path().to_path_buf();
            temporary.push(dir);
            path
        }
    };
    let mut programs: Vec<(String, Vec<&str>, Result<std::path::PathBuf, NotDriven>)> = Vec::new();
    for s in shaders.values() {
        let dir = folder(&s.name);
        let drawn = drive(s, &dir).map(|_| dir);
        programs.push((s.name.clone(), vec![s.name.as_str()], drawn));
    }
    for path in &corpus {
        let Some(other) = own_partner(path) else {
            continue;
        };
        let name = |p: &Path| p.file_name().map(|n| n.to_string_lossy().into_owned());
        let (Some(v), Some(f)) = (
            name(path).and_then(|n| shaders.get(&n)),
            name(&other).and_then(|n| shaders.get(&n)),
        ) else {
            continue;
        };
        let name = format!("{}+{}", v.name, f.name);
        let dir = folder(&name);
        let drawn = drive_pair(v, f, &dir).map(|_| dir);
        programs.push((name, vec![v.name.as_str(), f.name.as_str()], drawn));
    }
    let mut failures = Vec::new();
    let mut driven = Vec::new();
    let mut reasons: BTreeMap<&str, NotDriven> = BTreeMap::new();
    let mut drawn_shaders = std::collections::BTreeSet::new();
    for (name, members, drawn) in &programs {
        let dir = match drawn {
            Ok(dir) => dir,
            Err(why) => {
                // A pair's reason is the more telling one: even its own partner cannot draw it.
                for m in members {
                    reasons.insert(m, *why);
                }
                continue;
            }
        };
        let path = dir.join("scene.ron");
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
        if d.over_two > bound(name) {
            failures.push(format!(
                "{name}: {:.3}% of channels more than two levels from OpenGL's, largest {}",
                d.over_two * 100.0,
                d.max
            ));
        }
        drawn_shaders.extend(members.iter().copied());
        driven.push((name.clone(), d));
    }
    let mut not_driven: BTreeMap<NotDriven, Vec<String>> = BTreeMap::new();
    for (shader, why) in reasons {
        if !drawn_shaders.contains(shader) {
            not_driven.entry(why).or_default().push(shader.to_string());
        }
    }
    let worst = driven
        .iter()
        .map(|(_, d)| d.over_two)
        .fold(0.0f64, f64::max);
    for f in &failures {
        eprintln!("finding: {f}");
    }
    eprintln!(
        "corpus against OpenGL: {} of {} shaders driven ({} programs, {} of them the corpus's own pairs), worst {:.3}% of channels more than two levels apart; not driven: {:?}",
        drawn_shaders.len(),
        corpus.len(),
        driven.len(),
        driven.iter().filter(|(n, _)| n.contains('+')).count(),
        worst * 100.0,
        not_driven
            .iter()
            .map(|(k, v)| (k, v.len()))
            .collect::<Vec<_>>()
    );
    if only.is_some() {
        for (why, names) in &not_driven {
            eprintln!("not driven ({why:?}): {names:?}");
        }
        for (name, d) in &driven {
            eprintln!(
                "driven: {name}: {:.3}% over two levels, largest {}",
                d.over_two * 100.0,
                d.max
            );
        }
        assert!(failures.is_empty(), "{} differ from OpenGL", failures.len());
        return;
    }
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
