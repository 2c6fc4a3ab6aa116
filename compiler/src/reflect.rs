//! Reflection: reads the compiled naga modules back into the bundle's tables — which stages
//! sample each texture, the uniform block's std140 layout as naga laid it out, vertex inputs and
//! varyings with their locations.
//!
//! Consumes the plan, the stage infos, the compiled modules and the legalizer's renames;
//! produces the bundle's binding tables (and the error for a texture no stage really samples).

use std::collections::BTreeMap;

use naga::{AddressSpace, ArraySize, Module, TypeInner};

use crate::Stage;
use crate::backend::CompiledStage;
use crate::binding;
use crate::bundle::{self, ArrayLayout, Slot, TextureBinding, UniformBlock, UniformMember};
use crate::diag::{Code, Diagnostic};
use crate::effect::{Effect, TextureKind};
use crate::glsl::analyze::StageInfo;
use crate::glsl::compat::Implicit;
use crate::glsl::rewrite::Renames;
use crate::plan::Plan;

pub struct Reflected {
    pub textures: Vec<TextureBinding>,
    pub uniform_block: Option<UniformBlock>,
    pub vertex_inputs: Vec<bundle::VertexInput>,
    pub varyings: Vec<bundle::Varying>,
}

/// Names of the globals the module's entry points use.
fn used_globals(module: &Module, info: &naga::valid::ModuleInfo) -> Vec<String> {
    let mut out = Vec::new();
    for (i, _) in module.entry_points.iter().enumerate() {
        let ep = info.get_entry_point(i);
        for (h, g) in module.global_variables.iter() {
            if !ep[h].is_empty()
                && let Some(n) = &g.name
            {
                out.push(n.clone());
            }
        }
    }
    out
}

pub fn reflect(
    effect: Option<&Effect>,
    plan: &Plan,
    infos: &[StageInfo],
    compiled: &[CompiledStage],
    diags: &mut Vec<Diagnostic>,
) -> Reflected {
    let renames: Vec<(Stage, &Renames)> = compiled
        .iter()
        .filter_map(|c| Some((c.stage, c.renames.as_ref()?)))
        .collect();
    // Textures.
    let mut textures = Vec::new();
    let used: Vec<(Stage, Vec<String>)> = compiled
        .iter()
        .map(|c| (c.stage, used_globals(&c.out.module, &c.out.info)))
        .collect();
    let mut units: Vec<(&String, &u32)> = plan.units.iter().collect();
    units.sort_by_key(|(n, u)| (**u, (*n).clone()));
    for (name, unit) in units {
        let mut stages = Vec::new();
        let mut declared_ty = None;
        for (stage, names) in &renames {
            if let Some((tex, _)) = names.samplers.get(name)
                && used.iter().any(|(s, u)| s == stage && u.contains(tex))
            {
                stages.push(*stage);
            }
        }
        for info in infos {
            if let Some(s) = info.samplers.iter().find(|s| &s.name == name) {
                declared_ty = Some((s.ty, s.span.clone()));
            }
        }
        let decl = effect.and_then(|e| e.textures.get(name));
        if stages.is_empty() && effect.is_some() {
            diags.push(
                Diagnostic::error(
                    Code::TextureNotSampled,
                    format!("texture `{name}` is declared but no stage samples it"),
                )
                .with_primary(
                    declared_ty.as_ref().and_then(|(_, s)| s.clone()),
                    "declared here, never sampled",
                ),
            );
        }
        let kind = match (decl, declared_ty.as_ref().map(|(t, _)| *t)) {
            (Some(d), _) => d.kind,
            (None, Some(t)) => t.kind(),
            (None, None) => TextureKind::Tex2D,
        };
        // The slots as the stages' modules have them: the unit's, unless an effect keeps a WGSL
        // or SPIR-V stage's own bindings.
        let model = (
            Slot {
                group: binding::TEXTURE_GROUP,
                binding: binding::texture_binding(*unit),
            },
            Slot {
                group: binding::TEXTURE_GROUP,
                binding: binding::sampler_binding(*unit),
            },
        );
        let texture =
            slot_in_stages(compiled, &renames, name, |(t, _)| t, diags).unwrap_or(model.0);
        let sampler =
            slot_in_stages(compiled, &renames, name, |(_, s)| s, diags).unwrap_or(model.1);
        textures.push(TextureBinding {
            uniform: name.clone(),
            unit: *unit,
            kind,
            mipmaps: decl.is_none_or(|d| d.mipmaps),
            srgb: decl.is_some_and(|d| d.srgb),
            texture,
            sampler,
            // A depth kind's comparison is written out (GL's LessEqual where none is given).
            sampler_state: {
                let mut s = decl.map(|d| d.sampler.clone()).unwrap_or_default();
                s.compare = s.comparison(kind);
                s
            },
            stages,
        });
    }

    // The uniform block, as naga laid it out: one buffer every stage reads its part of.
    let mut uniform_block: Option<UniformBlock> = None;
    for c in compiled {
        if let Some(b) = uniform_layout(&c.out.module, effect, plan, infos, &renames) {
            uniform_block = Some(match uniform_block {
                None => b,
                Some(shared) => merge_blocks(shared, b, c.stage, diags),
            });
        }
    }

    slots_apart(&textures, uniform_block.as_ref(), diags);
    if let Some(b) = &uniform_block
        && b.size > crate::limits::MAX_UNIFORM_BYTES
    {
        let first = infos.iter().flat_map(|i| &i.uniforms).next();
        diags.push(
            Diagnostic::error(
                Code::UniformsTooLarge,
                format!(
                    "the uniforms take {} bytes; WebGPU guarantees {} bytes for a uniform buffer (MAX_UNIFORM_BYTES)",
                    b.size,
                    crate::limits::MAX_UNIFORM_BYTES
                ),
            )
            .with_primary(first.and_then(|u| u.span.clone()), "the uniform block starts here"),
        );
    }

    // Vertex inputs and varyings.
    let mut vertex_inputs = Vec::new();
    let mut varyings = Vec::new();
    if let Some(v) = infos.iter().find(|i| i.stage == Stage::Vertex) {
        for input in &v.inputs {
            let Some(location) = plan.attributes.get(&input.name) else {
                continue;
            };
            let semantic = effect
                .and_then(|e| e.attributes.get(&input.name).copied())
                .or_else(|| match v.implicit.get(&input.name) {
                    Some(Implicit::Attribute(s)) => Some(*s),
                    _ => None,
                });
            match bundle::vertex_format(&input.ty) {
                Some(f) => vertex_inputs.push(bundle::VertexInput {
                    name: input.name.clone(),
                    semantic,
                    location: *location,
                    format: f,
                }),
                None => {
                    // A matrix attribute: one vec input per column.
                    let cols = binding::location_count(&input.ty, None);
                    let col_format = match input.ty.chars().last() {
                        Some('2') => bundle::VertexFormat::Float32x2,
                        Some('3') => bundle::VertexFormat::Float32x3,
                        _ => bundle::VertexFormat::Float32x4,
                    };
                    for c in 0..cols {
                        vertex_inputs.push(bundle::VertexInput {
                            name: format!("{}[{c}]", input.name),
                            semantic,
                            location: location + c,
                            format: col_format,
                        });
                    }
                }
            }
        }
        vertex_inputs.sort_by_key(|i| i.location);
    }
    let varying_source = infos
        .iter()
        .find(|i| i.stage == Stage::Vertex)
        .map(|v| &v.outputs)
        .or_else(|| {
            infos
                .iter()
                .find(|i| i.stage == Stage::Fragment)
                .map(|f| &f.inputs)
        });
    if let Some(list) = varying_source {
        for v in list {
            if let Some(location) = plan.varyings.get(&v.name) {
                varyings.push(bundle::Varying {
                    name: v.name.clone(),
                    ty: match v.array {
                        Some(n) => format!("{}[{n}]", v.ty),
                        None => v.ty.clone(),
                    },
                    location: *location,
                    interpolation: v.interpolation.clone(),
                });
            }
        }
        varyings.sort_by_key(|v| v.location);
    }

    Reflected {
        textures,
        uniform_block,
        vertex_inputs,
        varyings,
    }
}

/// The slot of effect texture `name`'s texture or sampler global (`pick` chooses which of the
/// pair of names), as the stages that have it bind it; an error if two stages disagree.
fn slot_in_stages(
    compiled: &[CompiledStage],
    renames: &[(Stage, &Renames)],
    name: &str,
    pick: impl Fn(&(String, String)) -> &String,
    diags: &mut Vec<Diagnostic>,
) -> Option<Slot> {
    let mut found: Option<(Stage, Slot)> = None;
    for c in compiled {
        let Some((_, names)) = renames.iter().find(|(s, _)| *s == c.stage) else {
            continue;
        };
        let Some(var) = names.samplers.get(name).map(&pick) else {
            continue;
        };
        let Some(b) = c
            .out
            .module
            .global_variables
            .iter()
            .find(|(_, g)| g.name.as_ref() == Some(var))
            .and_then(|(_, g)| g.binding)
        else {
            continue;
        };
        let slot = Slot {
            group: b.group,
            binding: b.binding,
        };
        match found {
            Some((other, s)) if s != slot => diags.push(
                Diagnostic::error(
                    Code::SlotsDisagree,
                    format!(
                        "`{var}` of texture `{name}` is at @group({}) @binding({}) in the {} stage but @group({}) @binding({}) in the {} stage",
                        slot.group, slot.binding, c.stage.name(), s.group, s.binding, other.name()
                    ),
                )
                .with_note("the stages share one bind group layout: bind the texture at one slot (or let effectc bind it: `bindings: Model`)"),
            ),
            Some(_) => {}
            None => found = Some((c.stage, slot)),
        }
    }
    found.map(|(_, s)| s)
}

/// Every slot holds one resource (the block, a texture, a sampler): an error for two in one,
/// which bindings kept as written can give.
fn slots_apart(
    textures: &[TextureBinding],
    block: Option<&UniformBlock>,
    diags: &mut Vec<Diagnostic>,
) {
    let mut taken: Vec<(Slot, String)> = Vec::new();
    let listed = block
        .map(|b| (b.slot, "the uniform block".to_string()))
        .into_iter()
        .chain(textures.iter().flat_map(|t| {
            [
                (t.texture, format!("texture `{}`", t.uniform)),
                (t.sampler, format!("the sampler of texture `{}`", t.uniform)),
            ]
        }));
    for (slot, what) in listed {
        if let Some((_, other)) = taken.iter().find(|(s, _)| *s == slot) {
            diags.push(
                Diagnostic::error(
                    Code::SlotsDisagree,
                    format!(
                        "{what} and {other} are both at @group({}) @binding({})",
                        slot.group, slot.binding
                    ),
                )
                .with_note("each resource needs a slot of its own: change one binding (or let effectc bind them: `bindings: Model`)"),
            );
        } else {
            taken.push((slot, what));
        }
    }
}

/// Adds a stage's view of the uniform block to the shared one. Stages written apart (WGSL,
/// SPIR-V) must agree where they overlap: a member of one name at one offset with one type.
fn merge_blocks(
    mut shared: UniformBlock,
    stage: UniformBlock,
    which: Stage,
    diags: &mut Vec<Diagnostic>,
) -> UniformBlock {
    for m in stage.members {
        let end = m.offset + m.size;
        if let Some(same) = shared.members.iter().find(|s| s.name == m.name) {
            if same.offset != m.offset || same.ty != m.ty || same.array != m.array {
                diags.push(Diagnostic::error(
                    Code::UniformTwoTypes,
                    format!(
                        "the uniform `{}` is `{}` at byte {} for the {} stage but `{}` at byte {} for the other",
                        m.name,
                        m.ty,
                        m.offset,
                        which.name(),
                        same.ty,
                        same.offset
                    ),
                )
                .with_note("the stages share one uniform buffer: declare the members in the same order with the same types"));
            }
            continue;
        }
        if let Some(other) = shared
            .members
            .iter()
            .find(|s| s.offset < end && m.offset < s.offset + s.size)
        {
            diags.push(Diagnostic::error(
                Code::UniformTwoTypes,
                format!(
                    "the uniform `{}` of the {} stage (bytes {}..{end}) overlaps `{}` (bytes {}..{}) of the other",
                    m.name,
                    which.name(),
                    m.offset,
                    other.name,
                    other.offset,
                    other.offset + other.size
                ),
            )
            .with_note("the stages share one uniform buffer: declare the members in the same order with the same types"));
            continue;
        }
        shared.members.push(m);
    }
    shared.members.sort_by_key(|m| m.offset);
    shared.size = shared.size.max(stage.size);
    shared
}

fn uniform_layout(
    module: &Module,
    effect: Option<&Effect>,
    plan: &Plan,
    infos: &[StageInfo],
    renames: &[(Stage, &Renames)],
) -> Option<UniformBlock> {
    // The block at the binding model's slot; else (bindings kept as written) the stage's one
    // uniform buffer of struct type.
    let uniform_structs = || {
        module.global_variables.iter().filter(|(_, g)| {
            g.space == AddressSpace::Uniform
                && matches!(module.types[g.ty].inner, TypeInner::Struct { .. })
        })
    };
    let (_, global) = uniform_structs()
        .find(|(_, g)| {
            g.binding.as_ref().is_some_and(|b| {
                b.group == binding::UNIFORM_GROUP && b.binding == binding::UNIFORM_BINDING
            })
        })
        .or_else(|| uniform_structs().next())?;
    let slot = global.binding.map_or(
        Slot {
            group: binding::UNIFORM_GROUP,
            binding: binding::UNIFORM_BINDING,
        },
        |b| Slot {
            group: b.group,
            binding: b.binding,
        },
    );
    let mut layouter = naga::proc::Layouter::default();
    layouter.update(module.to_ctx()).ok()?;
    let TypeInner::Struct { members, span } = &module.types[global.ty].inner else {
        return None;
    };
    // Block member (GLSL name) → original uniform name.
    let mut original: BTreeMap<String, String> = BTreeMap::new();
    for (_, r) in renames {
        for (orig, glsl) in &r.uniforms {
            original.insert(glsl.clone(), orig.clone());
        }
    }
    let mut out = Vec::new();
    for m in members {
        let Some(glsl_name) = &m.name else { continue };
        // std140 padding the legalizer added before a struct member is no uniform of the user's.
        if decl_is_padding(glsl_name, plan) {
            continue;
        }
        let name = original
            .get(glsl_name)
            .cloned()
            .unwrap_or_else(|| glsl_name.clone());
        let decl = plan.block.iter().find(|u| u.name == name);
        let e_decl = effect.and_then(|e| e.uniforms.get(&name));
        let semantic = e_decl.and_then(|u| u.semantic).or_else(|| {
            infos.iter().find_map(|i| match i.implicit.get(&name) {
                Some(Implicit::Uniform(s)) => Some(*s),
                _ => None,
            })
        });
        let default = e_decl
            .and_then(|u| u.default.clone())
            .or_else(|| decl.and_then(|d| d.default.clone()));
        let declared_ty = decl.map(|d| d.ty.clone());
        flatten(
            module,
            &layouter,
            plan,
            m.ty,
            m.offset,
            name,
            declared_ty,
            semantic,
            default,
            &mut out,
            0,
        );
    }
    Some(UniformBlock {
        slot,
        size: *span,
        members: out,
    })
}

/// Lists a member, expanding structs (and arrays of structs) into their fields.
#[allow(clippy::too_many_arguments)]
fn flatten(
    module: &Module,
    layouter: &naga::proc::Layouter,
    plan: &Plan,
    ty: naga::Handle<naga::Type>,
    offset: u32,
    name: String,
    declared_ty: Option<String>,
    semantic: Option<crate::effect::UniformSemantic>,
    default: Option<crate::effect::Value>,
    out: &mut Vec<UniformMember>,
    depth: usize,
) {
    if depth > 8 {
        return;
    }
    match &module.types[ty].inner {
        TypeInner::Struct { members, .. } => {
            // A storage twin's fields are listed as the user's struct declares them (`bool`,
            // not the `uint` that holds it; `float w[2]`, with the 16-byte stride of its
            // elements).
            let type_name = module.types[ty].name.as_deref();
            let declared = plan
                .twins
                .iter()
                .find(|(_, twin)| Some(twin.as_str()) == type_name)
                .and_then(|(user, _)| plan.struct_fields.get(user))
                .filter(|fields| fields.len() == members.len());
            for (i, m) in members.iter().enumerate() {
                let field = m.name.clone().unwrap_or_default();
                // std140 padding the legalizer put into the struct (see `glsl::layout`).
                if crate::glsl::layout::is_padding(&field) {
                    continue;
                }
                let declared_ty = declared
                    .and_then(|f| f.get(i))
                    .map(|(ty, _)| ty.clone())
                    .filter(|ty| !plan.struct_fields.contains_key(ty));
                flatten(
                    module,
                    layouter,
                    plan,
                    m.ty,
                    offset + m.offset,
                    format!("{name}.{field}"),
                    declared_ty,
                    None,
                    None,
                    out,
                    depth + 1,
                );
            }
        }
        TypeInner::Array {
            base,
            size: ArraySize::Constant(n),
            stride,
        } if matches!(module.types[*base].inner, TypeInner::Struct { .. }) => {
            for i in 0..n.get() {
                flatten(
                    module,
                    layouter,
                    plan,
                    *base,
                    offset + i * stride,
                    format!("{name}[{i}]"),
                    None,
                    None,
                    None,
                    out,
                    depth + 1,
                );
            }
        }
        inner => {
            let (element, array) = match inner {
                TypeInner::Array {
                    base,
                    size: ArraySize::Constant(n),
                    stride,
                } => (
                    *base,
                    Some(ArrayLayout {
                        count: n.get(),
                        stride: *stride,
                    }),
                ),
                _ => (ty, None),
            };
            out.push(UniformMember {
                name,
                ty: declared_ty.unwrap_or_else(|| {
                    crate::layer::facts::glsl_type_name(&module.types[element].inner)
                }),
                offset,
                size: layouter[ty].size,
                array,
                semantic,
                default,
            });
        }
    }
}

/// A block member that is only the legalizer's std140 padding, not a uniform of the user's.
fn decl_is_padding(name: &str, plan: &Plan) -> bool {
    crate::glsl::layout::is_padding(name) && !plan.block.iter().any(|u| u.name == name)
}
