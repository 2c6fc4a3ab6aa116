//! The generated Rust: `effects.rs`, one module per effect.
//!
//! Consumes compiled bundles and their WGSL; produces the text of `effects.rs`. Each effect's
//! module holds:
//! - `Uniforms`: the uniform block as a `#[repr(C)]` struct (bytemuck `Pod` and `Zeroable`)
//!   with explicit padding fields, a `Default` holding the effect file's defaults, compile-time
//!   assertions of its size and every offset, and `UNIFORM_FIELDS` (each field's offset as the
//!   compiled struct has it, for tests); `UNIFORM_SLOT` and `UNIFORM_SIZE`;
//! - `textures`: one `TextureUnit` constant per texture (its unit, texture and sampler slots,
//!   and with wgpu its view dimension, sample type and `SamplerDescriptor`), and `ALL`;
//! - `Vertex`: the vertex inputs interleaved in location order (`#[repr(C)]`, `Pod`), and with
//!   wgpu `VERTEX_ATTRIBUTES`, `VERTEX_LAYOUT` and `VERTEX_BUFFERS`;
//! - with wgpu, `BIND_GROUPS` (each group's `BindGroupLayoutEntry`s, by group number) and the
//!   render state (`CULL_MODE`, `DEPTH_WRITE`, `DEPTH_COMPARE`, `BLEND`);
//! - each stage's WGSL and entry point (`VERTEX_WGSL`, `VERTEX_ENTRY`, …).
//!
//! Names follow Rust's conventions (`lightPosition0` → `light_position0`, the texture
//! `diffuseMap` → `DIFFUSE_MAP`); the GLSL name is in each item's doc comment and in
//! `UNIFORM_FIELDS`. The same bundles always give the same bytes.

use std::collections::HashSet;
use std::fmt::Write as _;
use std::path::PathBuf;

use effectc_compiler::Stage;
use effectc_compiler::bundle::{Bundle, TextureBinding, UniformBlock, VertexFormat};
use effectc_compiler::effect::{
    BlendMode, ClipDepth, CompareFunction, CullMode, FramebufferSrgb, TextureKind, Value, ViewMode,
    WrapMode,
};

use crate::layout::{self, Field, Shape};
use crate::{Effect, Error};

/// The generated file's name in `OUT_DIR/effectc/`.
pub const FILE: &str = "effects.rs";

/// Rust's keywords, strict and reserved: names that must change to be identifiers.
const KEYWORDS: &[&str] = &[
    "as", "async", "await", "break", "const", "continue", "crate", "dyn", "else", "enum", "extern",
    "false", "fn", "for", "gen", "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut",
    "pub", "ref", "return", "self", "static", "struct", "super", "trait", "true", "type", "unsafe",
    "use", "where", "while", "abstract", "become", "box", "do", "final", "macro", "override",
    "priv", "try", "typeof", "unsized", "virtual", "yield",
];

/// `lightPosition0` → `light_position0`; `lights[1].color` → `lights_1_color`; a keyword
/// gets a trailing `_`, a leading digit a leading `_`.
pub fn snake(name: &str) -> String {
    let mut out = String::new();
    let mut after_lower = false;
    for c in name.chars() {
        if c.is_ascii_uppercase() {
            if after_lower {
                out.push('_');
            }
            out.push(c.to_ascii_lowercase());
            after_lower = false;
        } else if c.is_ascii_alphanumeric() || (c == '_' && out.is_empty()) {
            out.push(c);
            after_lower = c.is_ascii_lowercase() || c.is_ascii_digit();
        } else {
            if !out.is_empty() && !out.ends_with('_') {
                out.push('_');
            }
            after_lower = false;
        }
    }
    while out.len() > 1 && out.ends_with('_') {
        out.pop();
    }
    if out.is_empty() || out == "_" {
        out = "value".into();
    }
    if out.starts_with(|c: char| c.is_ascii_digit()) {
        out.insert(0, '_');
    }
    if KEYWORDS.contains(&out.as_str()) {
        out.push('_');
    }
    out
}

/// `diffuseMap` → `DIFFUSE_MAP`.
fn screaming(name: &str) -> String {
    snake(name).to_ascii_uppercase()
}

/// `light_position` → `LightPosition`; `_2x` → `Field2x` (a type name cannot start with a digit).
fn camel(snake: &str) -> String {
    let camel: String = snake
        .split('_')
        .filter(|p| !p.is_empty())
        .map(|p| {
            let mut c = p.chars();
            c.next().map_or(String::new(), |f| {
                f.to_ascii_uppercase().to_string() + c.as_str()
            })
        })
        .collect();
    if camel.starts_with(|c: char| c.is_ascii_digit()) {
        format!("Field{camel}")
    } else {
        camel
    }
}

/// The module an effect named `name` gets.
pub fn module_name(name: &str) -> String {
    snake(name)
}

/// Identifiers unique within one scope.
struct Names(HashSet<String>);

impl Names {
    fn new(taken: &[&str]) -> Names {
        Names(taken.iter().map(|s| s.to_string()).collect())
    }
    fn unique(&mut self, base: String) -> String {
        let mut name = base.clone();
        let mut i = 2;
        while !self.0.insert(name.clone()) {
            name = format!("{base}_{i}");
            i += 1;
        }
        name
    }
}

/// A Rust string literal for any text: raw, with enough `#`s that the text cannot end it.
fn raw_str(text: &str) -> String {
    let mut hashes = 1;
    while text.contains(&format!("\"{}", "#".repeat(hashes))) {
        hashes += 1;
    }
    let h = "#".repeat(hashes);
    format!("r{h}\"{text}\"{h}")
}

/// An `f32` literal that reads back to the same bits.
fn float(f: f32) -> String {
    if f.is_nan() {
        "f32::NAN".into()
    } else if f.is_infinite() {
        if f > 0.0 {
            "f32::INFINITY"
        } else {
            "f32::NEG_INFINITY"
        }
        .into()
    } else {
        let s = format!("{f:?}");
        if s.contains(['.', 'e']) {
            s
        } else {
            format!("{s}.0")
        }
    }
}

/// Escapes text for a `//` or `///` comment line.
fn comment(text: &str) -> String {
    text.replace(['\n', '\r'], " ")
}

/// The text of `effects.rs` for the compiled effects; `files` holds each one's output files.
///
/// # Errors
/// A uniform block no `#[repr(C)]` struct can mirror ([`Error::Layout`]).
pub fn effects_rs(
    effects: &[Effect],
    files: &[(String, Vec<u8>)],
    inputs: &[PathBuf],
    wgpu: bool,
) -> Result<String, Error> {
    let mut out = String::new();
    let from: Vec<String> = inputs.iter().map(|p| p.display().to_string()).collect();
    let _ = writeln!(
        out,
        "// @generated by effectc-build {} ({}) from {}.\n// Do not edit: every build writes it again from the effect files.\n",
        env!("CARGO_PKG_VERSION"),
        effectc_compiler::COMPILER_VERSION,
        comment(&from.join(", "))
    );
    out.push_str(&shared_types(wgpu));
    let names: Vec<String> = effects.iter().map(|e| format!("{:?}", e.module)).collect();
    let _ = writeln!(
        out,
        "/// The modules below, one per effect.\n#[allow(dead_code)]\npub const EFFECTS: &[&str] = &[{}];\n",
        names.join(", ")
    );
    for e in effects {
        out.push_str(&effect_module(e, files, wgpu)?);
    }
    Ok(out)
}

fn shared_types(wgpu: bool) -> String {
    let mut s = String::from(
        "/// Where a texture, a sampler or a uniform buffer binds: `@group(G) @binding(B)`.
#[allow(dead_code)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Slot {
    pub group: u32,
    pub binding: u32,
}

/// A uniform block field as the compiled Rust struct lays it out.
#[allow(dead_code)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UniformField {
    /// The uniform's GLSL name (`lightPosition0`, `lights[1].color`).
    pub glsl: &'static str,
    /// The struct field (`light_position0`).
    pub rust: &'static str,
    /// `offset_of!` the field in the struct.
    pub offset: usize,
    /// The field's size in the struct.
    pub size: usize,
}

/// A texture unit, as `glActiveTexture(GL_TEXTURE0 + unit)` and `glUniform1i` set it, and where
/// its texture and sampler bind in WebGPU.
#[allow(dead_code)]
#[derive(Clone, Debug)]
pub struct TextureUnit {
    /// The sampler uniform's GLSL name.
    pub uniform: &'static str,
    pub unit: u32,
    pub texture: Slot,
    pub sampler: Slot,
    /// Whether the effect samples its mip levels.
    pub mipmaps: bool,
",
    );
    if wgpu {
        s.push_str(
            "    pub view_dimension: ::wgpu::TextureViewDimension,
    pub sample_type: ::wgpu::TextureSampleType,
    /// Its sampler state as WebGPU samples it (GL's rules applied: no mipmap filter, the base
    /// level only).
    pub sampler_descriptor: ::wgpu::SamplerDescriptor<'static>,
",
        );
    }
    s.push_str("}\n\n");
    s
}

fn effect_module(e: &Effect, files: &[(String, Vec<u8>)], wgpu: bool) -> Result<String, Error> {
    let b = &e.bundle;
    let mut m = String::new();
    let _ = writeln!(
        m,
        "/// `{}`{}",
        comment(&b.name),
        if b.description.is_empty() {
            String::new()
        } else {
            format!(": {}", comment(&b.description))
        }
    );
    let _ = writeln!(
        m,
        "#[allow(dead_code, clippy::all)]\npub mod {} {{",
        e.module
    );
    let _ = writeln!(m, "    pub const NAME: &str = {:?};", b.name);
    let _ = writeln!(
        m,
        "    /// SHA-256 of the compiler, the effect file, every source it read and the options.\n    pub const CONTENT_HASH: &str = {:?};",
        b.content_hash
    );
    let features: Vec<String> = b.features.iter().map(|f| format!("{f:?}")).collect();
    let _ = writeln!(
        m,
        "    /// The features this variant was compiled with.\n    pub const FEATURES: &[&str] = &[{}];",
        features.join(", ")
    );

    for s in &b.shaders {
        let stage = match s.stage {
            Stage::Vertex => "VERTEX",
            Stage::Fragment => "FRAGMENT",
        };
        let wgsl = files
            .iter()
            .find(|(n, _)| *n == s.wgsl)
            .map(|(_, bytes)| String::from_utf8_lossy(bytes).into_owned())
            .unwrap_or_default();
        let _ = writeln!(
            m,
            "    /// The {} stage's entry point in its WGSL.\n    pub const {stage}_ENTRY: &str = {:?};",
            s.stage.name(),
            s.entry_point
        );
        let _ = writeln!(
            m,
            "    /// The {} stage as WGSL (`{}`).\n    pub const {stage}_WGSL: &str = {};",
            s.stage.name(),
            s.wgsl,
            raw_str(&wgsl)
        );
    }

    if let Some(block) = &b.uniform_block {
        uniforms(&mut m, b, block).map_err(|message| Error::Layout {
            effect: b.name.clone(),
            message,
        })?;
    }
    textures(&mut m, &b.textures, wgpu);
    vertex(&mut m, b, wgpu);
    if wgpu {
        bind_groups(&mut m, b);
        render_state(&mut m, b);
    }
    let _ = writeln!(
        m,
        "    /// The vertex stage ends with GL's clip depth mapped to WebGPU's, so projection\n    /// matrices are GL-style (z from -w to w).\n    pub const GL_CLIP_DEPTH: bool = {};",
        b.clip_depth == ClipDepth::Gl
    );
    let _ = writeln!(
        m,
        "    /// The view matrix loses its translation (a skybox).\n    pub const ROTATION_ONLY_VIEW: bool = {};",
        b.view == ViewMode::RotationOnly
    );
    m.push_str("}\n\n");
    Ok(m)
}

/// `Uniforms`, its assertions, its defaults and its field table.
fn uniforms(m: &mut String, b: &Bundle, block: &UniformBlock) -> Result<(), String> {
    let fields = layout::fields(block)?;
    let mut names = Names::new(&[]);
    let mut types = Names::new(&["Uniforms", "Vertex", "Slot", "TextureUnit", "UniformField"]);
    let mut elements = String::new();
    let mut body = String::new();
    let mut asserts = String::new();
    let mut table = String::new();
    let mut defaults = String::new();
    let mut pads = 0;
    for f in &fields {
        match f {
            Field::Pad { offset, bytes } => {
                let name = names.unique(format!("_pad{pads}"));
                pads += 1;
                let _ = writeln!(
                    body,
                    "        /// std140 padding at byte {offset}.\n        pub {name}: [u8; {bytes}],"
                );
            }
            Field::Member {
                member,
                rust,
                value,
                element_pad,
                ..
            } => {
                let name = names.unique(snake(&member.name));
                let ty = match (member.array, value.shape) {
                    (Some(a), s) if s != Shape::Opaque => match element_pad {
                        None => format!("[{}; {}]", value.rust, a.count),
                        Some(pad) => {
                            let el = types.unique(format!("{}Element", camel(&name)));
                            let _ = writeln!(
                                elements,
                                "    /// An element of `{}`: a {} padded to its array's {}-byte stride.\n    #[repr(C)]\n    #[derive(Clone, Copy, Debug, PartialEq, ::bytemuck::Pod, ::bytemuck::Zeroable)]\n    pub struct {el} {{\n        pub value: {},\n        pub _pad: [u8; {pad}],\n    }}\n",
                                comment(&member.name),
                                comment(&member.ty),
                                a.stride,
                                value.rust
                            );
                            let _ = writeln!(
                                elements,
                                "    impl From<{0}> for {el} {{\n        fn from(value: {0}) -> {el} {{\n            {el} {{ value, _pad: [0; {pad}] }}\n        }}\n    }}\n",
                                value.rust
                            );
                            format!("[{el}; {}]", a.count)
                        }
                    },
                    _ => rust.clone(),
                };
                let mut doc = format!(
                    "`{}`: {}{} at byte {}",
                    comment(&member.name),
                    comment(&member.ty),
                    member
                        .array
                        .map(|a| format!("[{}] (stride {})", a.count, a.stride))
                        .unwrap_or_default(),
                    member.offset
                );
                if let Some(s) = &member.semantic {
                    let _ = write!(doc, "; semantic {s:?}");
                }
                if let Some(d) = &member.default {
                    let _ = write!(doc, "; default {d:?}");
                }
                let _ = writeln!(body, "        /// {doc}.\n        pub {name}: {ty},");
                let _ = writeln!(
                    asserts,
                    "        assert!(::core::mem::offset_of!(Uniforms, {name}) == {});",
                    member.offset
                );
                let _ = writeln!(
                    table,
                    "        super::UniformField {{ glsl: {:?}, rust: {:?}, offset: ::core::mem::offset_of!(Uniforms, {name}), size: ::core::mem::size_of::<{ty}>() }},",
                    member.name, name
                );
                if member.array.is_none()
                    && let Some(d) = &member.default
                    && let Some(lit) = literal(d, value)
                {
                    let _ = writeln!(defaults, "            u.{name} = {lit};");
                }
            }
        }
    }
    m.push_str(&elements);
    let _ = writeln!(
        m,
        "    /// The uniform block (std140, {} bytes) at `@group({}) @binding({})`.\n    pub const UNIFORM_SLOT: super::Slot = super::Slot {{ group: {}, binding: {} }};\n    pub const UNIFORM_SIZE: u64 = {};",
        block.size,
        block.slot.group,
        block.slot.binding,
        block.slot.group,
        block.slot.binding,
        block.size
    );
    let _ = writeln!(
        m,
        "    /// The uniform block of `{}`, field for field (std140: explicit padding, no implicit).\n    #[repr(C)]\n    #[derive(Clone, Copy, Debug, PartialEq, ::bytemuck::Pod, ::bytemuck::Zeroable)]\n    pub struct Uniforms {{\n{body}    }}\n",
        comment(&b.name)
    );
    let _ = writeln!(
        m,
        "    const _: () = {{\n        assert!(::core::mem::size_of::<Uniforms>() == {});\n{asserts}    }};\n",
        block.size
    );
    let _ = writeln!(
        m,
        "    impl Default for Uniforms {{\n        /// The effect file's defaults; zero where it gives none.\n        fn default() -> Uniforms {{\n            #[allow(unused_mut)]\n            let mut u: Uniforms = ::bytemuck::Zeroable::zeroed();\n{defaults}            u\n        }}\n    }}\n"
    );
    let _ = writeln!(
        m,
        "    /// Every uniform's field, with its offset and size as compiled.\n    pub const UNIFORM_FIELDS: &[super::UniformField] = &[\n{table}    ];\n"
    );
    Ok(())
}

/// A default as a Rust literal of the field's type; `None` where the two disagree.
fn literal(v: &Value, field: &layout::Value) -> Option<String> {
    let floats = |xs: &[f32]| xs.iter().map(|x| float(*x)).collect::<Vec<_>>().join(", ");
    Some(match (v, field.shape, field.scalar) {
        (Value::Float(f), Shape::Scalar, "f32") => float(*f),
        (Value::Int(i), Shape::Scalar, "i32") => i.to_string(),
        (Value::UInt(u), Shape::Scalar, "u32") => u.to_string(),
        (Value::Bool(b), Shape::Scalar, "u32") => u32::from(*b).to_string(),
        (Value::Vec2((a, b)), Shape::Vector(2), "f32") => format!("[{}]", floats(&[*a, *b])),
        (Value::Vec3((a, b, c)), Shape::Vector(3), "f32") => {
            format!("[{}]", floats(&[*a, *b, *c]))
        }
        (Value::Vec4((a, b, c, d)), Shape::Vector(4), "f32") => {
            format!("[{}]", floats(&[*a, *b, *c, *d]))
        }
        (
            Value::Mat3(m),
            Shape::Matrix {
                columns: 3,
                rows: 3,
                stored: 4,
            },
            _,
        ) => {
            let cols: Vec<String> = m
                .chunks_exact(3)
                .map(|c| format!("[{}]", floats(&[c[0], c[1], c[2], 0.0])))
                .collect();
            format!("[{}]", cols.join(", "))
        }
        (
            Value::Mat4(m),
            Shape::Matrix {
                columns: 4,
                rows: 4,
                stored: 4,
            },
            _,
        ) => {
            let cols: Vec<String> = m
                .chunks_exact(4)
                .map(|c| format!("[{}]", floats(c)))
                .collect();
            format!("[{}]", cols.join(", "))
        }
        _ => return None,
    })
}

fn textures(m: &mut String, textures: &[TextureBinding], wgpu: bool) {
    let mut names = Names::new(&["ALL"]);
    let mut items = String::new();
    let mut all = Vec::new();
    for t in textures {
        let name = names.unique(screaming(&t.uniform));
        let _ = writeln!(
            items,
            "        /// `{}`: unit {}, {:?}, texture at `@group({}) @binding({})`, sampler at `@group({}) @binding({})`.",
            comment(&t.uniform),
            t.unit,
            t.kind,
            t.texture.group,
            t.texture.binding,
            t.sampler.group,
            t.sampler.binding
        );
        let _ = writeln!(
            items,
            "        pub const {name}: super::super::TextureUnit = super::super::TextureUnit {{\n            uniform: {:?},\n            unit: {},\n            texture: super::super::Slot {{ group: {}, binding: {} }},\n            sampler: super::super::Slot {{ group: {}, binding: {} }},\n            mipmaps: {},",
            t.uniform,
            t.unit,
            t.texture.group,
            t.texture.binding,
            t.sampler.group,
            t.sampler.binding,
            t.mipmaps
        );
        if wgpu {
            let _ = writeln!(
                items,
                "            view_dimension: ::wgpu::TextureViewDimension::{},\n            sample_type: {},\n            sampler_descriptor: {},",
                view_dimension(t.kind),
                sample_type(t.kind),
                sampler_descriptor(t)
            );
        }
        items.push_str("        };\n");
        all.push(name);
    }
    let _ = writeln!(
        m,
        "    /// The effect's texture units.\n    pub mod textures {{\n{items}        /// Every unit, in unit order.\n        pub const ALL: &[super::super::TextureUnit] = &[{}];\n    }}\n",
        all.join(", ")
    );
}

fn view_dimension(kind: TextureKind) -> &'static str {
    match kind {
        TextureKind::Tex2D | TextureKind::Depth2D => "D2",
        TextureKind::Cube | TextureKind::DepthCube => "Cube",
        TextureKind::Tex2DArray | TextureKind::Depth2DArray => "D2Array",
    }
}

fn sample_type(kind: TextureKind) -> &'static str {
    if kind.is_depth() {
        "::wgpu::TextureSampleType::Depth"
    } else {
        "::wgpu::TextureSampleType::Float { filterable: true }"
    }
}

fn compare(c: CompareFunction) -> &'static str {
    match c {
        CompareFunction::Never => "::wgpu::CompareFunction::Never",
        CompareFunction::Less => "::wgpu::CompareFunction::Less",
        CompareFunction::Equal => "::wgpu::CompareFunction::Equal",
        CompareFunction::LessEqual => "::wgpu::CompareFunction::LessEqual",
        CompareFunction::Greater => "::wgpu::CompareFunction::Greater",
        CompareFunction::NotEqual => "::wgpu::CompareFunction::NotEqual",
        CompareFunction::GreaterEqual => "::wgpu::CompareFunction::GreaterEqual",
        CompareFunction::Always => "::wgpu::CompareFunction::Always",
    }
}

/// The sampler state as wgpu's descriptor, through the rules the runtime applies
/// ([`effectc_compiler::sampling`]).
fn sampler_descriptor(t: &TextureBinding) -> String {
    let s = effectc_compiler::sampling::sampling(&t.sampler_state);
    let address = |w: WrapMode| match w {
        WrapMode::Repeat => "::wgpu::AddressMode::Repeat",
        WrapMode::MirroredRepeat => "::wgpu::AddressMode::MirrorRepeat",
        WrapMode::ClampToEdge => "::wgpu::AddressMode::ClampToEdge",
    };
    let filter = |linear: bool| {
        if linear {
            "::wgpu::FilterMode::Linear"
        } else {
            "::wgpu::FilterMode::Nearest"
        }
    };
    format!(
        "::wgpu::SamplerDescriptor {{
                label: Some({:?}),
                address_mode_u: {},
                address_mode_v: {},
                address_mode_w: {},
                mag_filter: {},
                min_filter: {},
                mipmap_filter: {},
                lod_min_clamp: {},
                lod_max_clamp: {},
                compare: {},
                anisotropy_clamp: {},
                border_color: None,
            }}",
        t.uniform,
        address(s.wrap[0]),
        address(s.wrap[1]),
        address(s.wrap[2]),
        filter(s.mag_linear),
        filter(s.min_linear),
        if s.mipmap_linear {
            "::wgpu::MipmapFilterMode::Linear"
        } else {
            "::wgpu::MipmapFilterMode::Nearest"
        },
        float(s.lod_min),
        float(s.lod_max),
        s.compare
            .map_or("None".to_string(), |c| format!("Some({})", compare(c))),
        s.anisotropy
    )
}

fn vertex_type(f: VertexFormat) -> &'static str {
    match f {
        VertexFormat::Float32 => "f32",
        VertexFormat::Float32x2 => "[f32; 2]",
        VertexFormat::Float32x3 => "[f32; 3]",
        VertexFormat::Float32x4 => "[f32; 4]",
        VertexFormat::Sint32 => "i32",
        VertexFormat::Sint32x2 => "[i32; 2]",
        VertexFormat::Sint32x3 => "[i32; 3]",
        VertexFormat::Sint32x4 => "[i32; 4]",
        VertexFormat::Uint32 => "u32",
        VertexFormat::Uint32x2 => "[u32; 2]",
        VertexFormat::Uint32x3 => "[u32; 3]",
        VertexFormat::Uint32x4 => "[u32; 4]",
    }
}

/// `Vertex` and, with wgpu, its buffer layout.
fn vertex(m: &mut String, b: &Bundle, wgpu: bool) {
    let mut inputs: Vec<_> = b.vertex_inputs.iter().collect();
    inputs.sort_by_key(|i| i.location);
    if inputs.is_empty() {
        if wgpu {
            m.push_str("    /// The vertex stage reads no vertex buffer.\n    pub const VERTEX_BUFFERS: &[::wgpu::VertexBufferLayout<'static>] = &[];\n\n");
        }
        return;
    }
    let mut names = Names::new(&[]);
    let mut fields = String::new();
    let mut attributes = String::new();
    for i in &inputs {
        let name = names.unique(snake(&i.name));
        let semantic = i
            .semantic
            .map(|s| format!("; semantic {s:?}"))
            .unwrap_or_default();
        let _ = writeln!(
            fields,
            "        /// `{}` at `@location({})`: {}{semantic}.\n        pub {name}: {},",
            comment(&i.name),
            i.location,
            i.format,
            vertex_type(i.format)
        );
        let _ = writeln!(
            attributes,
            "        ::wgpu::VertexAttribute {{ format: ::wgpu::VertexFormat::{}, offset: ::core::mem::offset_of!(Vertex, {name}) as u64, shader_location: {} }},",
            i.format, i.location
        );
    }
    let _ = writeln!(
        m,
        "    /// One vertex: every vertex input, interleaved in location order.\n    #[repr(C)]\n    #[derive(Clone, Copy, Debug, Default, PartialEq, ::bytemuck::Pod, ::bytemuck::Zeroable)]\n    pub struct Vertex {{\n{fields}    }}\n"
    );
    if wgpu {
        let _ = writeln!(
            m,
            "    pub const VERTEX_ATTRIBUTES: &[::wgpu::VertexAttribute] = &[\n{attributes}    ];\n    /// One buffer of [`Vertex`]es.\n    pub const VERTEX_LAYOUT: ::wgpu::VertexBufferLayout<'static> = ::wgpu::VertexBufferLayout {{\n        array_stride: ::core::mem::size_of::<Vertex>() as u64,\n        step_mode: ::wgpu::VertexStepMode::Vertex,\n        attributes: VERTEX_ATTRIBUTES,\n    }};\n    pub const VERTEX_BUFFERS: &[::wgpu::VertexBufferLayout<'static>] = &[VERTEX_LAYOUT];\n"
        );
    }
}

/// Each bind group's layout entries, by group number (a group with none is empty).
fn bind_groups(m: &mut String, b: &Bundle) {
    // (group, binding, entry text)
    let mut entries: Vec<(u32, u32, String)> = Vec::new();
    let entry = |binding: u32, ty: String| {
        format!(
            "::wgpu::BindGroupLayoutEntry {{ binding: {binding}, visibility: ::wgpu::ShaderStages::VERTEX_FRAGMENT, ty: {ty}, count: None }}"
        )
    };
    if let Some(u) = &b.uniform_block {
        entries.push((
            u.slot.group,
            u.slot.binding,
            entry(
                u.slot.binding,
                format!(
                    "::wgpu::BindingType::Buffer {{ ty: ::wgpu::BufferBindingType::Uniform, has_dynamic_offset: false, min_binding_size: ::wgpu::BufferSize::new({}) }}",
                    u.size
                ),
            ),
        ));
    }
    for t in &b.textures {
        entries.push((
            t.texture.group,
            t.texture.binding,
            entry(
                t.texture.binding,
                format!(
                    "::wgpu::BindingType::Texture {{ sample_type: {}, view_dimension: ::wgpu::TextureViewDimension::{}, multisampled: false }}",
                    sample_type(t.kind),
                    view_dimension(t.kind)
                ),
            ),
        ));
        entries.push((
            t.sampler.group,
            t.sampler.binding,
            entry(
                t.sampler.binding,
                format!(
                    "::wgpu::BindingType::Sampler(::wgpu::SamplerBindingType::{})",
                    if t.kind.is_depth() {
                        "Comparison"
                    } else {
                        "Filtering"
                    }
                ),
            ),
        ));
    }
    entries.sort_by_key(|(g, b, _)| (*g, *b));
    let groups = entries.iter().map(|(g, _, _)| g + 1).max().unwrap_or(0);
    let mut text = String::new();
    for g in 0..groups {
        let _ = writeln!(text, "        // @group({g})\n        &[");
        for (_, _, e) in entries.iter().filter(|(eg, _, _)| *eg == g) {
            let _ = writeln!(text, "            {e},");
        }
        text.push_str("        ],\n");
    }
    let _ = writeln!(
        m,
        "    /// Each bind group's layout entries, indexed by group number.\n    pub const BIND_GROUPS: &[&[::wgpu::BindGroupLayoutEntry]] = &[\n{text}    ];\n"
    );
}

/// The render state as wgpu's values (GL's rule applied: no depth test, no depth writes).
fn render_state(m: &mut String, b: &Bundle) {
    let r = &b.render;
    let (depth_compare, depth_write) = if r.depth_test {
        (compare(r.depth_compare), r.depth_write)
    } else {
        ("::wgpu::CompareFunction::Always", false)
    };
    let cull = match r.cull {
        CullMode::None => "None",
        CullMode::Front => "Some(::wgpu::Face::Front)",
        CullMode::Back => "Some(::wgpu::Face::Back)",
    };
    let blend = match r.blend {
        BlendMode::Opaque => "None",
        BlendMode::Alpha => "Some(::wgpu::BlendState::ALPHA_BLENDING)",
        BlendMode::Premultiplied => "Some(::wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING)",
        BlendMode::Additive => {
            "Some(::wgpu::BlendState { color: ::wgpu::BlendComponent { src_factor: ::wgpu::BlendFactor::One, dst_factor: ::wgpu::BlendFactor::One, operation: ::wgpu::BlendOperation::Add }, alpha: ::wgpu::BlendComponent::OVER })"
        }
    };
    let _ = writeln!(
        m,
        "    /// Which faces are culled (front faces wind counter-clockwise).\n    pub const CULL_MODE: Option<::wgpu::Face> = {cull};\n    pub const DEPTH_WRITE: bool = {depth_write};\n    pub const DEPTH_COMPARE: ::wgpu::CompareFunction = {depth_compare};\n    pub const BLEND: Option<::wgpu::BlendState> = {blend};"
    );
    // Only an effect that switches it says so: the others draw as the program's frame is set.
    let switched = match r.framebuffer_srgb {
        FramebufferSrgb::Scene => None,
        FramebufferSrgb::Enabled => Some(true),
        FramebufferSrgb::Disabled => Some(false),
    };
    if let Some(on) = switched {
        let _ = writeln!(
            m,
            "    /// `GL_FRAMEBUFFER_SRGB` while this effect draws: draw it through an `…UnormSrgb` view\n    /// of the frame when `true`, a plain `…Unorm` view when `false` (view formats).\n    pub const FRAMEBUFFER_SRGB: bool = {on};"
        );
    }
}
