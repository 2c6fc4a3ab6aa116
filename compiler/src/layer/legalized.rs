//! A GLSL stage described from its naga module, in the user's terms.
//!
//! The legalizer wrote the stage's samplers as texture and sampler pairs at their units' slots,
//! its loose uniforms as members of the shared block and its varyings at planned locations (a
//! matrix as its columns). [`describe`] reads what naga made of them — which textures exist and
//! their kinds, which sampler each is sampled with, which block members and locations are there,
//! each location's type and interpolation — and names each as the user declared it, with the
//! declaration's span, through the legalizer's record ([`Renames`] and the declarations the
//! legalizer was given). The effect rules then judge it as they judge a WGSL or SPIR-V stage.
//!
//! What stays the user's: names and spans, and a uniform's declared type (the block stores a
//! `bool` as `uint` and pads a `float` array to `vec4`s: the semantics and defaults the effect
//! gives are checked against what the user wrote).

use std::collections::BTreeSet;

use naga::valid::ModuleInfo;
use naga::{Handle, Module};

use super::facts::{IoVar, StageFacts};
use crate::Stage;
use crate::binding::{BLOCK_NAME, location_count, matrix_columns};
use crate::diag::{Code, Diagnostic, Span};
use crate::effect::{Effect, TextureKind};
use crate::glsl::analyze::{SamplerDecl, SamplerType, SeparateDecl, StageInfo, Varying};
use crate::glsl::rewrite::Renames;
use crate::plan::Plan;

/// The legalizer's record of a stage: the declarations it was given (names, spans, declared
/// types) and the names it wrote them under.
pub struct Record<'a> {
    pub written: &'a StageInfo,
    pub renames: &'a Renames,
}

/// Describes a legalized GLSL stage from its validated module, for the effect's variant (its
/// `features`); `None` where the module has no vertex or fragment entry point. A texture the
/// variant leaves out that the stage samples is an error, in `diags`.
pub fn describe(
    module: &Module,
    info: &ModuleInfo,
    record: Record,
    plan: &Plan,
    variant: (Option<&Effect>, &BTreeSet<String>),
    diags: &mut Vec<Diagnostic>,
) -> Option<StageInfo> {
    let Record { written, renames } = record;
    let (effect, features) = variant;
    let facts = StageFacts::read(module, info, 0)?;
    let name_of = |h: Handle<naga::GlobalVariable>| {
        module.global_variables[h].name.clone().unwrap_or_default()
    };
    let mut out = StageInfo {
        implicit: written.implicit.clone(),
        structs: written.structs.clone(),
        struct_fields: written.struct_fields.clone(),
        ..StageInfo::described(written.stage, written.version)
    };

    // Combined samplers: the texture global the legalizer wrote for each, of the kind naga
    // gives it (a depth kind where it is sampled with a comparison sampler).
    for d in &written.samplers {
        let Some((tex, smp)) = renames.samplers.get(&d.name) else {
            continue; // no unit in this variant: not written
        };
        let Some(t) = facts.textures.iter().find(|t| &t.name == tex) else {
            continue;
        };
        // A texture of a known feature this variant leaves out: an error where it is sampled
        // (an unknown feature is reported with the effect's rules).
        let left_out = effect
            .and_then(|e| Some((e, e.textures.get(&d.name)?.feature.as_ref()?)))
            .filter(|(e, f)| {
                e.features.contains_key(crate::effect::feature_name(f))
                    && !crate::effect::feature_active(&Some(f.to_string()), features)
            });
        if let Some((_, f)) = left_out {
            if facts.used.contains(&t.handle) {
                diags.push(left_out_sampled(written.stage, &d.name, f, d.span.clone()));
            }
            continue;
        }
        let comparison = facts
            .samplers
            .iter()
            .any(|s| &s.name == smp && s.comparison);
        let Some(kind) = t.kind.map(|k| with_comparison(k, comparison)) else {
            continue;
        };
        out.samplers.push(SamplerDecl {
            ty: SamplerType::of_kind(kind),
            ..d.clone()
        });
    }

    // Vulkan-GLSL textures and samplers, kept as separate globals; the pairs naga saw sampled.
    for d in &written.separate {
        let texture = facts.textures.iter().find(|t| t.name == d.name);
        let sampler = facts.samplers.iter().any(|s| s.name == d.name);
        let texture = match texture {
            Some(t) => Some(t.kind.map(SamplerType::of_kind).or(d.texture)),
            None if sampler => None,
            None => continue,
        };
        out.separate.push(SeparateDecl {
            texture: texture.flatten(),
            ..d.clone()
        });
    }
    let separate = |n: &String| written.separate.iter().any(|d| &d.name == n);
    out.pairs = facts
        .sampled
        .iter()
        .map(|(t, s)| (name_of(*t), name_of(*s)))
        .filter(|(t, s)| separate(t) && separate(s))
        .collect();

    // The uniforms the stage declared, where the block naga read has their members.
    let members = facts.uniforms.iter().find_map(|u| {
        let ty = &module.types[module.global_variables[u.handle].ty];
        match &ty.inner {
            naga::TypeInner::Struct { members, .. } if ty.name.as_deref() == Some(BLOCK_NAME) => {
                Some(members)
            }
            _ => None,
        }
    });
    for u in &written.uniforms {
        let member = renames.uniforms.get(&u.name);
        let present = members.is_some_and(|ms| {
            ms.iter()
                .any(|m| m.name.is_some() && m.name.as_ref() == member)
        });
        if present {
            out.uniforms.push(u.clone());
        }
    }

    // Inputs and outputs, at the locations the legalizer wrote them.
    let stage = written.stage;
    out.inputs = io(&written.inputs, &facts.inputs, stage, true, plan);
    out.outputs = io(&written.outputs, &facts.outputs, stage, false, plan);
    Some(out)
}

/// E0101 for a stage that samples a texture the variant leaves out.
fn left_out_sampled(stage: Stage, name: &str, feature: &str, span: Option<Span>) -> Diagnostic {
    let define = crate::effect::feature_name(feature);
    Diagnostic::error(
        Code::SamplerWithoutTexture,
        format!(
            "the {} stage samples `{name}`, a texture this variant leaves out (`feature: \"{feature}\"`)",
            stage.name()
        ),
    )
    .with_primary(span, "sampled in every variant")
    .with_note(format!(
        "declare and sample it only under `{} {define}`, the define the variant sets",
        if feature.starts_with('!') { "#ifndef" } else { "#ifdef" }
    ))
}

/// A texture kind as sampled: a 2D, cube or 2D-array texture sampled with a comparison sampler
/// is a depth texture (GLSL's `sampler2DShadow`).
fn with_comparison(kind: TextureKind, comparison: bool) -> TextureKind {
    match (kind, comparison) {
        (TextureKind::Tex2D, true) => TextureKind::Depth2D,
        (TextureKind::Cube, true) => TextureKind::DepthCube,
        (TextureKind::Tex2DArray, true) => TextureKind::Depth2DArray,
        (k, _) => k,
    }
}

/// The user's inputs or outputs found at their planned locations in the entry point: the type
/// naga has there (a matrix put back together from its columns, an array from its elements) and
/// its interpolation.
fn io(
    written: &[Varying],
    ir: &[IoVar],
    stage: Stage,
    is_input: bool,
    plan: &Plan,
) -> Vec<Varying> {
    let mut out = Vec::new();
    for v in written {
        let Some(first) = crate::glsl::rewrite::location_for(stage, is_input, &v.name, plan) else {
            continue;
        };
        let n = location_count(&v.ty, v.array);
        let at: Vec<&IoVar> = (first..first + n)
            .filter_map(|l| ir.iter().find(|x| x.location == l))
            .collect();
        let Some(head) = at.first() else { continue };
        if at.len() as u32 != n || at.iter().any(|x| x.ty != head.ty) {
            continue;
        }
        let ty = match (matrix_columns(&v.ty), v.array) {
            (Some(_), None) => matrix_of(n, &head.ty).unwrap_or_else(|| head.ty.clone()),
            _ => head.ty.clone(),
        };
        out.push(Varying {
            ty,
            location: Some(first),
            interpolation: match &head.interpolation {
                // naga's perspective-correct default is GLSL's `smooth`, however it was spelled.
                None => v.interpolation.clone().filter(|i| i == "smooth"),
                i => i.clone(),
            },
            ..v.clone()
        });
    }
    out
}

/// `matC` or `matCxR` from C columns of `vecR` (or `dvecR`).
fn matrix_of(columns: u32, column: &str) -> Option<String> {
    let (prefix, rows) = column.split_once("vec")?;
    let prefix = match prefix {
        "" => "",
        "d" => "d",
        _ => return None,
    };
    Some(if rows == columns.to_string() {
        format!("{prefix}mat{columns}")
    } else {
        format!("{prefix}mat{columns}x{rows}")
    })
}
