//! What a compiled stage declares and uses, read from its naga module: the same facts for a stage
//! of any language.
//!
//! Consumes a validated module (its [`ModuleInfo`] says which globals the entry point uses and
//! which texture is sampled with which sampler, through function calls too) and the stage's
//! entry point; produces [`StageFacts`].

use std::collections::BTreeSet;
use std::ops::Range;

use naga::valid::ModuleInfo;
use naga::{
    AddressSpace, ArraySize, Binding, GlobalVariable, Handle, ImageClass, ImageDimension,
    Interpolation, Module, ScalarKind, TypeInner,
};

use crate::Stage;
use crate::effect::TextureKind;

/// A texture global (`var t: texture_2d<f32>;`).
#[derive(Clone, Debug)]
pub struct TextureVar {
    pub handle: Handle<GlobalVariable>,
    pub name: String,
    /// The effect kind it can hold; `None` for a type no effect kind has (3D, multisampled,
    /// storage, integer textures).
    pub kind: Option<TextureKind>,
    /// Its type as WGSL writes it, for messages.
    pub written: String,
    pub binding: Option<naga::ResourceBinding>,
    /// Its declaration in the text naga read.
    pub span: Option<Range<usize>>,
}

/// A sampler global.
#[derive(Clone, Debug)]
pub struct SamplerVar {
    pub handle: Handle<GlobalVariable>,
    pub name: String,
    pub comparison: bool,
    pub binding: Option<naga::ResourceBinding>,
    pub span: Option<Range<usize>>,
}

/// A uniform buffer global.
#[derive(Clone, Debug)]
pub struct UniformVar {
    pub handle: Handle<GlobalVariable>,
    pub name: String,
    pub binding: Option<naga::ResourceBinding>,
    pub span: Option<Range<usize>>,
}

/// An entry-point input or output at a location.
#[derive(Clone, Debug)]
pub struct IoVar {
    pub name: String,
    pub location: u32,
    /// The GLSL spelling of its type (`vec2`), as the bundle writes types.
    pub ty: String,
    /// `flat` or `noperspective`; `None` for perspective-correct (GLSL's `smooth`).
    pub interpolation: Option<String>,
}

/// A stage's declarations and uses.
#[derive(Clone, Debug)]
pub struct StageFacts {
    pub stage: Stage,
    /// The stage's entry point in the module.
    pub entry: String,
    pub textures: Vec<TextureVar>,
    pub samplers: Vec<SamplerVar>,
    pub uniforms: Vec<UniformVar>,
    /// Globals the entry point (and what it calls) uses.
    pub used: BTreeSet<Handle<GlobalVariable>>,
    /// (texture, sampler) pairs the entry point samples with.
    pub sampled: BTreeSet<(Handle<GlobalVariable>, Handle<GlobalVariable>)>,
    pub inputs: Vec<IoVar>,
    pub outputs: Vec<IoVar>,
}

impl StageFacts {
    /// Reads the facts of entry point `entry` (an index into `module.entry_points`).
    pub fn read(module: &Module, info: &ModuleInfo, entry: usize) -> Option<StageFacts> {
        let ep = module.entry_points.get(entry)?;
        let stage = match ep.stage {
            naga::ShaderStage::Vertex => Stage::Vertex,
            naga::ShaderStage::Fragment => Stage::Fragment,
            _ => return None,
        };
        let ep_info = info.get_entry_point(entry);
        let mut facts = StageFacts {
            stage,
            entry: ep.name.clone(),
            textures: Vec::new(),
            samplers: Vec::new(),
            uniforms: Vec::new(),
            used: BTreeSet::new(),
            sampled: ep_info
                .sampling_set
                .iter()
                .map(|k| (k.image, k.sampler))
                .collect(),
            inputs: Vec::new(),
            outputs: Vec::new(),
        };
        for (h, g) in module.global_variables.iter() {
            if !ep_info[h].is_empty() {
                facts.used.insert(h);
            }
            let name = g.name.clone().unwrap_or_default();
            let span = module.global_variables.get_span(h).to_range();
            let binding = g.binding;
            match &module.types[g.ty].inner {
                TypeInner::Image {
                    dim,
                    arrayed,
                    class,
                } => facts.textures.push(TextureVar {
                    handle: h,
                    name,
                    kind: texture_kind(*dim, *arrayed, class),
                    written: wgsl_image_type(*dim, *arrayed, class),
                    binding,
                    span,
                }),
                TypeInner::Sampler { comparison } => facts.samplers.push(SamplerVar {
                    handle: h,
                    name,
                    comparison: *comparison,
                    binding,
                    span,
                }),
                _ if g.space == AddressSpace::Uniform => facts.uniforms.push(UniformVar {
                    handle: h,
                    name,
                    binding,
                    span,
                }),
                _ => {}
            }
        }
        let f = &ep.function;
        for a in &f.arguments {
            io(
                module,
                a.name.as_deref(),
                a.ty,
                a.binding.as_ref(),
                &mut facts.inputs,
            );
        }
        if let Some(r) = &f.result {
            io(module, None, r.ty, r.binding.as_ref(), &mut facts.outputs);
        }
        facts.inputs.sort_by_key(|v| v.location);
        facts.outputs.sort_by_key(|v| v.location);
        Some(facts)
    }
}

impl StageFacts {
    /// Names the inputs and outputs naga left unnamed from `names` ((is an output, location) →
    /// name; a SPIR-V module's debug names), and reduces the names a compiler mangled
    /// (`i.position`, `@entryPointOutput.uv`) to their last part.
    pub fn name_io(&mut self, names: &std::collections::BTreeMap<(bool, u32), String>) {
        for (output, list) in [(false, &mut self.inputs), (true, &mut self.outputs)] {
            for v in list.iter_mut() {
                if v.name.is_empty()
                    && let Some(n) = names.get(&(output, v.location))
                {
                    v.name = n.clone();
                }
                if let Some((_, last)) = v.name.rsplit_once('.') {
                    v.name = last.to_string();
                }
            }
        }
    }
}

/// Adds an argument or result (or, for a struct, each of its members) bound to a location.
fn io(
    module: &Module,
    name: Option<&str>,
    ty: Handle<naga::Type>,
    binding: Option<&Binding>,
    out: &mut Vec<IoVar>,
) {
    match binding {
        Some(Binding::Location {
            location,
            interpolation,
            ..
        }) => out.push(IoVar {
            name: name.unwrap_or_default().to_string(),
            location: *location,
            ty: glsl_type_name(&module.types[ty].inner),
            interpolation: match interpolation {
                Some(Interpolation::Flat) => Some("flat".into()),
                Some(Interpolation::Linear) => Some("noperspective".into()),
                _ => None,
            },
        }),
        Some(Binding::BuiltIn(_)) => {}
        None => {
            if let TypeInner::Struct { members, .. } = &module.types[ty].inner {
                for m in members {
                    io(module, m.name.as_deref(), m.ty, m.binding.as_ref(), out);
                }
            }
        }
    }
}

/// The effect kind of an image type, if it has one.
pub fn texture_kind(dim: ImageDimension, arrayed: bool, class: &ImageClass) -> Option<TextureKind> {
    let depth = match class {
        ImageClass::Sampled {
            kind: ScalarKind::Float,
            multi: false,
        } => false,
        ImageClass::Depth { multi: false } => true,
        _ => return None,
    };
    Some(match (dim, arrayed, depth) {
        (ImageDimension::D2, false, false) => TextureKind::Tex2D,
        (ImageDimension::Cube, false, false) => TextureKind::Cube,
        (ImageDimension::D2, true, false) => TextureKind::Tex2DArray,
        (ImageDimension::D2, false, true) => TextureKind::Depth2D,
        (ImageDimension::Cube, false, true) => TextureKind::DepthCube,
        (ImageDimension::D2, true, true) => TextureKind::Depth2DArray,
        _ => return None,
    })
}

/// An image type as WGSL spells it (`texture_cube<f32>`, `texture_depth_2d`).
pub fn wgsl_image_type(dim: ImageDimension, arrayed: bool, class: &ImageClass) -> String {
    let dim = match dim {
        ImageDimension::D1 => "1d",
        ImageDimension::D2 => "2d",
        ImageDimension::D3 => "3d",
        ImageDimension::Cube => "cube",
    };
    let array = if arrayed { "_array" } else { "" };
    match class {
        ImageClass::Sampled { kind, multi } => {
            let scalar = match kind {
                ScalarKind::Sint => "i32",
                ScalarKind::Uint => "u32",
                _ => "f32",
            };
            let ms = if *multi { "multisampled_" } else { "" };
            format!("texture_{ms}{dim}{array}<{scalar}>")
        }
        ImageClass::Depth { multi } => {
            let ms = if *multi { "multisampled_" } else { "" };
            format!("texture_depth_{ms}{dim}{array}")
        }
        ImageClass::Storage { .. } => format!("texture_storage_{dim}{array}"),
        ImageClass::External => "texture_external".into(),
    }
}

/// A naga type as GLSL spells it (`vec3`, `mat4`, `mat2x3`, `float[4]` is `float`).
pub fn glsl_type_name(t: &TypeInner) -> String {
    let prefix = |s: &naga::Scalar| match s.kind {
        ScalarKind::Sint => "i",
        ScalarKind::Uint => "u",
        ScalarKind::Bool => "b",
        ScalarKind::Float if s.width == 8 => "d",
        _ => "",
    };
    match t {
        TypeInner::Scalar(s) => match s.kind {
            ScalarKind::Sint => "int".into(),
            ScalarKind::Uint => "uint".into(),
            ScalarKind::Bool => "bool".into(),
            _ if s.width == 8 => "double".into(),
            _ => "float".into(),
        },
        TypeInner::Vector { size, scalar } => format!("{}vec{}", prefix(scalar), *size as u8),
        TypeInner::Matrix { columns, rows, .. } => {
            if columns == rows {
                format!("mat{}", *columns as u8)
            } else {
                format!("mat{}x{}", *columns as u8, *rows as u8)
            }
        }
        _ => "struct".into(),
    }
}

/// The element type and length of a fixed-size array type.
pub fn array_of(t: &TypeInner) -> Option<(Handle<naga::Type>, u32)> {
    match t {
        TypeInner::Array {
            base,
            size: ArraySize::Constant(n),
            ..
        } => Some((*base, n.get())),
        _ => None,
    }
}
