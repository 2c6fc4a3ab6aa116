//! The effect's decisions and rules, in two steps.
//!
//! [`link`] decides, from each stage's declarations, what the stages share: which unit each
//! texture is on, the members of the shared uniform block, the location of every attribute and
//! varying. The GLSL legalizer writes the stages with these decisions; WGSL and SPIR-V stages are
//! moved onto them. Its errors are the ones that stop the stages from being written together
//! (one uniform with two types, too many uniforms or units).
//!
//! [`check`] then judges the effect against the stages as naga compiled them, described in the
//! same terms whatever their language ([`crate::layer`]): units, kinds, sampler state, the stage
//! interface, attribute semantics and the texture-mapping lints.

use std::collections::{BTreeMap, BTreeSet};

mod interface;
use interface::{attributes, interface};

use crate::Stage;
use crate::binding::location_count;
use crate::diag::{Code, Diagnostic};
use crate::effect::{Effect, Locator, TextureKind, ViewMode, WrapMode};
use crate::glsl::analyze::{SeparateDecl, StageInfo, UniformDecl};
use crate::limits::{MAX_UNIFORMS, MAX_UNITS};

/// Decisions shared by the stages of one effect.
#[derive(Clone, Debug, Default)]
pub struct Plan {
    /// Sampler uniform (original name) → texture unit.
    pub units: BTreeMap<String, u32>,
    /// Members of the shared uniform block, in order.
    pub block: Vec<UniformDecl>,
    /// Struct definitions the block needs, by name.
    pub structs: BTreeMap<String, String>,
    /// Fields of every struct the stages define, for std140 layout.
    pub struct_fields: BTreeMap<String, Vec<(String, Option<u32>)>>,
    /// The names of those fields, in the same order.
    pub struct_field_names: BTreeMap<String, Vec<String>>,
    /// Block structs WebGPU cannot store as declared → the storage twin the block holds instead
    /// ([`crate::binding::twins`]); a stage reads a private copy of the user's type.
    pub twins: BTreeMap<String, String>,
    /// Varying name → first location.
    pub varyings: BTreeMap<String, u32>,
    /// Vertex input name → first location.
    pub attributes: BTreeMap<String, u32>,
    /// Fragment output name → location.
    pub frag_outputs: BTreeMap<String, u32>,
    /// The vertex stage maps GL's clip depth to WebGPU's before main returns.
    pub gl_clip_depth: bool,
    /// Vulkan-GLSL textures and samplers moved onto an effect unit: name → (set, binding).
    /// The others keep the bindings they were written with.
    pub separate: BTreeMap<String, (u32, u32)>,
}

/// Decides what the stages share; errors go to `diags`.
pub fn link(
    effect: Option<(&Effect, &Locator)>,
    stages: &[&StageInfo],
    features: &BTreeSet<String>,
    diags: &mut Vec<Diagnostic>,
) -> Plan {
    let mut plan = Plan::default();
    let vertex = stages.iter().find(|s| s.stage == Stage::Vertex);
    let fragment = stages.iter().find(|s| s.stage == Stage::Fragment);
    if let Some((e, loc)) = effect {
        effect_rules(e, loc, diags);
    }

    // Texture units.
    match effect {
        Some((e, _)) => units_from_effect(e, stages, features, &mut plan),
        None => {
            let mut next = 0;
            for s in stages.iter().flat_map(|s| &s.samplers) {
                if plan.units.contains_key(&s.name) {
                    continue;
                }
                if next == MAX_UNITS {
                    diags.push(
                        Diagnostic::error(
                            Code::TooManyUnits,
                            format!(
                                "`{}` is texture {}; WebGPU has {MAX_UNITS} textures per stage (MAX_UNITS)",
                                s.name,
                                next + 1
                            ),
                        )
                        .with_primary(s.span.clone(), "one texture too many"),
                    );
                    break;
                }
                plan.units.insert(s.name.clone(), next);
                next += 1;
            }
        }
    }

    // The shared uniform block: vertex stage's uniforms first, in declaration order.
    for s in stages {
        for u in &s.uniforms {
            match plan.block.iter().find(|b| b.name == u.name) {
                Some(b) if b.ty != u.ty || b.array != u.array => diags.push(
                    Diagnostic::error(
                        Code::UniformTwoTypes,
                        format!(
                            "uniform `{}` is declared with two types: `{}` and `{}`",
                            u.name,
                            type_text(&b.ty, b.array),
                            type_text(&u.ty, u.array)
                        ),
                    )
                    .with_primary(u.span.clone(), "declared here")
                    .with_secondary(b.span.clone(), "and here"),
                ),
                Some(_) => {}
                None if plan.block.len() == MAX_UNIFORMS => {
                    diags.push(
                        Diagnostic::error(
                            Code::TooManyUniforms,
                            format!(
                                "`{}` is uniform {}; an effect has at most {MAX_UNIFORMS} (MAX_UNIFORMS)",
                                u.name,
                                MAX_UNIFORMS + 1
                            ),
                        )
                        .with_primary(u.span.clone(), "one uniform too many")
                        .with_note("an array or a struct counts as one; group many values in arrays"),
                    );
                    return plan;
                }
                None => plan.block.push(u.clone()),
            }
        }
        for (name, fields) in &s.struct_fields {
            plan.struct_fields.insert(name.clone(), fields.clone());
        }
        for (name, names) in &s.struct_field_names {
            plan.struct_field_names.insert(name.clone(), names.clone());
        }
        for (name, text) in &s.structs {
            match plan.structs.get(name) {
                Some(existing) if existing != text => diags.push(Diagnostic::error(
                    Code::StructTwoDefinitions,
                    format!("struct `{name}` is defined differently in the two stages"),
                )),
                _ => {
                    plan.structs.insert(name.clone(), text.clone());
                }
            }
        }
    }
    // Only structs the block needs are copied between stages: its members' types, and the
    // struct types of their fields, nested to any depth.
    let mut needed: BTreeSet<String> = plan
        .block
        .iter()
        .filter_map(|u| u.struct_name.clone())
        .collect();
    let mut pending: Vec<String> = needed.iter().cloned().collect();
    while let Some(name) = pending.pop() {
        for (ty, _) in plan.struct_fields.get(&name).into_iter().flatten() {
            if plan.struct_fields.contains_key(ty) && needed.insert(ty.clone()) {
                pending.push(ty.clone());
            }
        }
    }
    plan.structs.retain(|k, _| needed.contains(k));
    plan.twins = crate::binding::twins(plan.structs.keys(), &plan.struct_fields);

    // Vertex inputs: explicit locations first, the rest in declaration order.
    if let Some(v) = vertex {
        assign(&v.inputs, &mut plan.attributes);
    }
    // Varyings: numbered from the vertex outputs; a fragment shader alone numbers its inputs.
    match (vertex, fragment) {
        (Some(v), Some(f)) => {
            let mut list = v.outputs.clone();
            if f.links_by_location && !v.links_by_location {
                // A GLSL vertex stage before a WGSL or SPIR-V one, which links by location as
                // WebGPU does: each output without a location of its own takes the location of
                // the fragment input of its name.
                for o in list.iter_mut().filter(|o| o.location.is_none()) {
                    o.location = f
                        .inputs
                        .iter()
                        .find(|i| i.name == o.name)
                        .and_then(|i| i.location);
                }
            }
            if !f.links_by_location {
                // A GLSL fragment input no vertex output has gets a location of its own, so the
                // stage can be written and `check` can say so.
                let unmatched = f
                    .inputs
                    .iter()
                    .filter(|i| !v.outputs.iter().any(|o| o.name == i.name));
                list.extend(unmatched.cloned());
            }
            assign(&list, &mut plan.varyings);
        }
        (Some(v), None) => assign(&v.outputs, &mut plan.varyings),
        (None, Some(f)) => assign(&f.inputs, &mut plan.varyings),
        _ => {}
    }
    if let Some(f) = fragment {
        assign(&f.outputs, &mut plan.frag_outputs);
    }

    plan
}

/// Every rule that needs the effect and the stages, on the stages as naga compiled them.
pub fn check(
    effect: Option<(&Effect, &Locator)>,
    stages: &[&StageInfo],
    features: &BTreeSet<String>,
    diags: &mut Vec<Diagnostic>,
) {
    let vertex = stages.iter().find(|s| s.stage == Stage::Vertex);
    let fragment = stages.iter().find(|s| s.stage == Stage::Fragment);
    if let Some((e, loc)) = effect {
        check_units(e, loc, stages, features, diags);
    }
    if let (Some(v), Some(f)) = (vertex, fragment) {
        interface(v, f, diags);
    }
    if let Some((e, loc)) = effect {
        attributes(e, loc, vertex.copied(), diags);
        lints(e, loc, stages, features, diags);
    }
}

fn type_text(ty: &str, array: Option<u32>) -> String {
    match array {
        Some(n) => format!("{ty}[{n}]"),
        None => ty.to_string(),
    }
}

fn assign(list: &[crate::glsl::analyze::Varying], out: &mut BTreeMap<String, u32>) {
    let mut used = BTreeSet::new();
    for v in list {
        if let Some(l) = v.location {
            out.insert(v.name.clone(), l);
            for i in 0..location_count(&v.ty, v.array) {
                used.insert(l + i);
            }
        }
    }
    let mut next = 0;
    for v in list {
        if v.location.is_some() || out.contains_key(&v.name) {
            continue;
        }
        let n = location_count(&v.ty, v.array);
        while (0..n).any(|i| used.contains(&(next + i))) {
            next += 1;
        }
        out.insert(v.name.clone(), next);
        for i in 0..n {
            used.insert(next + i);
        }
        next += n;
    }
}

/// The effect's textures in the order they are written, so "already taken" points at the
/// earlier entry.
fn in_written_order<'e>(
    e: &'e Effect,
    loc: Option<&Locator>,
) -> Vec<(&'e String, &'e crate::effect::TextureDecl)> {
    let mut ordered: Vec<_> = e.textures.iter().collect();
    if let Some(loc) = loc {
        ordered.sort_by_key(|(n, _)| {
            loc.key(&format!("textures/{n}"))
                .map_or(usize::MAX, |s| s.range.start)
        });
    }
    ordered
}

/// Each texture of the variant on its unit; a Vulkan-GLSL texture on a unit moves to the unit's
/// texture binding, and the sampler it is sampled with to the unit's sampler binding (the first
/// such texture's, where a sampler samples several: `check` reports that). A sampler the effect
/// has no texture for, and the second texture on a unit, get a unit past the last (`check`
/// reports both), so the stages can still be written and compiled.
fn units_from_effect(
    e: &Effect,
    stages: &[&StageInfo],
    features: &BTreeSet<String>,
    plan: &mut Plan,
) {
    use crate::binding::{TEXTURE_GROUP, sampler_binding, texture_binding};
    // Units past every unit the effect names, for what has none of its own.
    let mut next = e
        .textures
        .values()
        .map(|t| t.unit.saturating_add(1))
        .fold(MAX_UNITS, u32::max);
    let mut taken = BTreeSet::new();
    for (name, t) in in_written_order(e, None) {
        if !crate::effect::feature_active(&t.feature, features) {
            continue;
        }
        if taken.insert(t.unit) {
            plan.units.insert(name.clone(), t.unit);
        } else {
            // Two textures on one unit: `check` reports it; the second is written elsewhere.
            plan.units.insert(name.clone(), next);
            next = next.saturating_add(1);
        }
        if separate_texture(name, stages).is_none() {
            continue;
        }
        plan.separate
            .insert(name.clone(), (TEXTURE_GROUP, texture_binding(t.unit)));
        for smp in separate_samplers(name, stages) {
            plan.separate
                .entry(smp.clone())
                .or_insert((TEXTURE_GROUP, sampler_binding(t.unit)));
        }
    }
    // A sampler of a texture this variant leaves out is reported where the stage is described
    // (`layer::legalized`), one with no texture by `check`.
    for s in stages.iter().flat_map(|s| &s.samplers) {
        if !plan.units.contains_key(&s.name) {
            plan.units.insert(s.name.clone(), next);
            next = next.saturating_add(1);
        }
    }
}

/// The Vulkan-GLSL texture (not a combined sampler) called `name`, if a stage declares one.
fn separate_texture<'s>(name: &str, stages: &[&'s StageInfo]) -> Option<&'s SeparateDecl> {
    stages
        .iter()
        .flat_map(|s| &s.separate)
        .find(|d| d.name == name && d.texture.is_some())
}

/// The samplers a separate texture is sampled with, in any stage.
fn separate_samplers<'s>(name: &str, stages: &[&'s StageInfo]) -> BTreeSet<&'s String> {
    stages
        .iter()
        .flat_map(|s| &s.pairs)
        .filter(|(tex, _)| tex == name)
        .map(|(_, smp)| smp)
        .collect()
}

/// The rules of the effect file alone, before any stage is written: each texture's unit and
/// sampler state, and the features textures and uniforms name.
fn effect_rules(e: &Effect, loc: &Locator, diags: &mut Vec<Diagnostic>) {
    let mut by_unit: BTreeMap<u32, &str> = BTreeMap::new();
    for (name, t) in in_written_order(e, Some(loc)) {
        let key = format!("textures/{name}");
        unknown_feature(e, loc, ("texture", name, &key), &t.feature, diags);
        if t.unit >= MAX_UNITS {
            diags.push(
                Diagnostic::error(
                    Code::TooManyUnits,
                    format!(
                        "texture `{name}` is on unit {}, beyond WebGPU's {MAX_UNITS} textures per stage",
                        t.unit
                    ),
                )
                .with_primary(loc.first(&[&format!("{key}/unit")]), format!("units are 0 to {}", MAX_UNITS - 1)),
            );
        }
        if let Some(other) = by_unit.get(&t.unit) {
            diags.push(
                Diagnostic::error(
                    Code::UnitTaken,
                    format!(
                        "textures `{other}` and `{name}` are both on unit {}",
                        t.unit
                    ),
                )
                .with_primary(loc.value(&format!("{key}/unit")), "this unit")
                .with_secondary(
                    loc.value(&format!("textures/{other}/unit")),
                    "is already taken here",
                ),
            );
        } else {
            by_unit.insert(t.unit, name);
        }
        if t.sampler.min.uses_mipmaps() && !t.mipmaps {
            diags.push(
                Diagnostic::error(
                    Code::MipmapsMissing,
                    format!(
                        "texture `{name}` has the mipmapped min filter {:?} but is declared without mipmaps",
                        t.sampler.min
                    ),
                )
                .with_primary(loc.first(&[&format!("{key}/sampler/min"), &format!("{key}/mipmaps"), &key]), "needs mip levels")
                .with_note("set `mipmaps: true`, or use `min: Linear` (which aliases when minified)"),
            );
        }
        if let Some(n) = t.sampler.min.ewa_samples() {
            let range = crate::effect::MIN_EWA_SAMPLES..=crate::effect::MAX_EWA_SAMPLES;
            let why = if !range.contains(&n) {
                Some(format!(
                    "takes {n} probes, outside {} to {}",
                    range.start(),
                    range.end()
                ))
            } else if t.kind != TextureKind::Tex2D {
                Some(format!(
                    "is a {:?} texture; EWA filters 2D textures only",
                    t.kind
                ))
            } else if t.sampler.anisotropy > 1 {
                Some("also asks for hardware anisotropy; EWA replaces it".into())
            } else {
                None
            };
            if let Some(why) = why {
                diags.push(
                    Diagnostic::error(
                        Code::EwaSampler,
                        format!("the elliptical weighted average of texture `{name}` {why}"),
                    )
                    .with_primary(loc.first(&[&format!("{key}/sampler/min"), &key]), "here")
                    .with_note("write `min: Ewa(samples: 8)` (2 to 32 probes) on a `Tex2D` texture with `anisotropy: 1`"),
                );
            }
        }
        let a = t.sampler.anisotropy;
        if !(1..=16).contains(&a) {
            diags.push(
                Diagnostic::error(
                    Code::AnisotropyRange,
                    format!("anisotropy {a} of texture `{name}` is outside 1 to 16"),
                )
                .with_primary(
                    loc.first(&[&format!("{key}/sampler/anisotropy"), &key]),
                    "here",
                ),
            );
        } else if a > 1
            && (t.sampler.mag != crate::effect::MagFilter::Linear
                || t.sampler.min != crate::effect::MinFilter::LinearMipmapLinear)
            && t.sampler.min.ewa_samples().is_none()
        {
            diags.push(
                Diagnostic::error(
                    Code::AnisotropyFilters,
                    format!("texture `{name}` asks for anisotropy {a} with non-linear filters"),
                )
                .with_primary(loc.first(&[&format!("{key}/sampler/anisotropy"), &key]), "here")
                .with_note("WebGPU allows anisotropy above 1 only with mag: Linear and min: LinearMipmapLinear"),
            );
        }
        if t.sampler.compare.is_some() && !t.kind.is_depth() {
            diags.push(
                Diagnostic::error(
                    Code::CompareOnColor,
                    format!(
                        "texture `{name}` gives its sampler a comparison, but it is a {:?} texture",
                        t.kind
                    ),
                )
                .with_primary(loc.first(&[&format!("{key}/sampler/compare"), &key]), "here")
                .with_note("only depth kinds (Depth2D, DepthCube, Depth2DArray) are sampled with a comparison"),
            );
        }
        let lod = t.sampler.lod;
        if !(lod.min >= 0.0 && lod.max >= lod.min) {
            diags.push(
                Diagnostic::error(
                    Code::LodClamp,
                    format!(
                        "texture `{name}` has the LOD clamp {} to {}",
                        lod.min, lod.max
                    ),
                )
                .with_primary(loc.first(&[&format!("{key}/sampler/lod"), &key]), "here")
                .with_note("WebGPU needs 0 <= min <= max"),
            );
        }
    }
    for (name, u) in &e.uniforms {
        let key = format!("uniforms/{name}");
        unknown_feature(e, loc, ("uniform", name, &key), &u.feature, diags);
    }
}

/// E0150 where a texture's or a uniform's (`what`, its name and its effect-file key) `feature`
/// is none of the effect's.
fn unknown_feature(
    e: &Effect,
    loc: &Locator,
    (what, name, key): (&str, &str, &str),
    feature: &Option<String>,
    diags: &mut Vec<Diagnostic>,
) {
    if let Some(f) = feature
        && !e.features.contains_key(crate::effect::feature_name(f))
    {
        diags.push(
            Diagnostic::error(
                Code::UnknownFeature,
                format!("{what} `{name}` names the unknown feature `{f}`"),
            )
            .with_primary(loc.value(&format!("{key}/feature")), "not in `features`"),
        );
    }
}

/// The stages' use of the effect's textures: kinds, samplers shared between units, textures no
/// stage samples, samplers with no texture.
fn check_units(
    e: &Effect,
    loc: &Locator,
    stages: &[&StageInfo],
    features: &BTreeSet<String>,
    diags: &mut Vec<Diagnostic>,
) {
    // The slot each separate sampler took, to tell one that samples textures on two units.
    let mut sampler_units: BTreeMap<&String, u32> = BTreeMap::new();
    for (name, t) in in_written_order(e, Some(loc)) {
        let key = format!("textures/{name}");
        let at = loc.key(&key);
        if !crate::effect::feature_active(&t.feature, features) {
            continue;
        }
        let declared: Vec<_> = stages
            .iter()
            .flat_map(|st| st.samplers.iter().map(move |s| (st.stage, s)))
            .filter(|(_, s)| &s.name == name)
            .collect();
        if let Some(decl) = separate_texture(name, stages) {
            separate_rules(name, t, decl, stages, &mut sampler_units, diags);
            continue;
        }
        if declared.is_empty() {
            diags.push(
                Diagnostic::error(
                    Code::TextureNotSampled,
                    format!("texture `{name}` is declared but no stage samples it"),
                )
                .with_primary(at.clone(), "declared here")
                .with_note(if stages.iter().any(|s| s.links_by_location) {
                    format!(
                        "no GLSL stage declares `uniform {} {name};`, and no WGSL or SPIR-V stage samples a texture `{name}_texture` (or the one `names` gives)",
                        t.kind.glsl_sampler()
                    )
                } else {
                    format!(
                        "no stage declares `uniform {} {name};`",
                        t.kind.glsl_sampler()
                    )
                }),
            );
        }
        for (stage, s) in declared {
            if s.ty.kind() != t.kind {
                let message = match &s.global {
                    // A WGSL or SPIR-V stage: its global, by name.
                    Some(global) => format!(
                        "texture `{name}` is declared {:?} but the {} stage's `{global}` is a `{}`",
                        t.kind,
                        stage.name(),
                        s.type_text()
                    ),
                    None => format!(
                        "texture `{name}` is declared {:?} but the shader samples it as `{}`",
                        t.kind,
                        s.type_text()
                    ),
                };
                diags.push(
                    Diagnostic::error(Code::KindMismatch, message)
                        .with_primary(s.span.clone(), format!("a `{}`", s.type_text()))
                        .with_secondary(
                            loc.first(&[&format!("{key}/kind"), &key]),
                            format!("declared {:?}", t.kind),
                        ),
                );
            }
        }
    }
    for s in stages.iter().flat_map(|s| &s.samplers) {
        if !e.textures.contains_key(&s.name) {
            diags.push(
                Diagnostic::error(
                    Code::SamplerWithoutTexture,
                    format!(
                        "the sampler uniform `{}` has no texture in the effect file",
                        s.name
                    ),
                )
                .with_primary(s.span.clone(), "sampled here")
                .with_note(format!(
                    "add `\"{}\": (unit: N, kind: {:?}),` to `textures`",
                    s.name,
                    s.ty.kind()
                )),
            );
        }
    }
}

/// A Vulkan-GLSL texture the effect puts on a unit: its kind, and each sampler it is sampled
/// with serving this unit alone.
fn separate_rules<'s>(
    name: &str,
    t: &crate::effect::TextureDecl,
    decl: &SeparateDecl,
    stages: &[&'s StageInfo],
    sampler_units: &mut BTreeMap<&'s String, u32>,
    diags: &mut Vec<Diagnostic>,
) {
    // A separate texture's kind, without its sampler: depth textures pair with samplerShadow
    // (naga makes a texture sampled with one a depth texture).
    let base = |k: TextureKind| match k {
        TextureKind::Depth2D => TextureKind::Tex2D,
        TextureKind::DepthCube => TextureKind::Cube,
        TextureKind::Depth2DArray => TextureKind::Tex2DArray,
        k => k,
    };
    if decl.texture.map(|t| base(t.kind())) != Some(base(t.kind)) {
        diags.push(
            Diagnostic::error(
                Code::KindMismatch,
                format!(
                    "texture `{name}` is declared {:?} but the shader declares another kind",
                    t.kind
                ),
            )
            .with_primary(decl.span.clone(), "declared here"),
        );
    }
    for smp in separate_samplers(name, stages) {
        match sampler_units.get(smp) {
            Some(other) if *other != t.unit => {
                let span = stages
                    .iter()
                    .flat_map(|s| &s.separate)
                    .find(|d| &d.name == smp)
                    .and_then(|d| d.span.clone());
                diags.push(
                    Diagnostic::error(
                        Code::SamplerOnTwoUnits,
                        format!("the sampler `{smp}` samples textures on two units"),
                    )
                    .with_primary(span, "this sampler")
                    .with_note(
                        "each texture unit has its own sampler state: declare one sampler per unit",
                    ),
                );
            }
            _ => {
                sampler_units.insert(smp, t.unit);
            }
        }
    }
}

fn lints(
    e: &Effect,
    loc: &Locator,
    stages: &[&StageInfo],
    features: &BTreeSet<String>,
    diags: &mut Vec<Diagnostic>,
) {
    let skybox = e.view == ViewMode::RotationOnly;
    if skybox && e.render.depth_test && e.render.depth_write {
        diags.push(
            Diagnostic::warning(
                Code::SkyboxDepth,
                "a RotationOnly (skybox) effect draws with depth test and depth write on",
            )
            .with_primary(loc.first(&["render/depth_test", "render", "view"]), "depth test on")
            .with_note("a sky drawn at the far plane should not hide or be hidden by the scene: set `depth_test: false`, or `depth_compare: LessEqual` with `depth_write: false`"),
        );
    }
    if skybox {
        for name in e
            .uniforms
            .iter()
            .filter(|(_, u)| u.semantic.is_some_and(|s| s.is_lighting()))
            .map(|(n, _)| n)
        {
            diags.push(
                Diagnostic::warning(
                    Code::SkyboxLit,
                    format!("the skybox effect takes the lighting input `{name}`"),
                )
                .with_primary(loc.key(&format!("uniforms/{name}")), "a lighting input")
                .with_note("a sky is seen, not lit: light it in the texture"),
            );
        }
        for (name, sem) in &e.attributes {
            if sem.is_lighting() {
                diags.push(
                    Diagnostic::warning(
                        Code::SkyboxLit,
                        format!("the skybox effect takes the lighting input `{name}` ({sem:?})"),
                    )
                    .with_primary(loc.key(&format!("attributes/{name}")), "a lighting input")
                    .with_note(
                        "a sky is seen, not lit: the cube map is sampled by direction alone",
                    ),
                );
            }
        }
    }
    for (name, t) in &e.textures {
        let key = format!("textures/{name}");
        let wrap_at = loc.first(&[
            &format!("{key}/sampler/wrap"),
            &format!("{key}/sampler"),
            &key,
        ]);
        if skybox && t.sampler.wrap.any(WrapMode::Repeat) {
            diags.push(
                Diagnostic::warning(Code::SkyboxRepeat, format!("the skybox texture `{name}` wraps with Repeat"))
                    .with_primary(wrap_at.clone(), "Repeat")
                    .with_note("filtering across the wrap blends the opposite edge in: seams show at the cube edges; use ClampToEdge"),
            );
        }
        if t.kind == TextureKind::Cube && !t.sampler.wrap.all(WrapMode::ClampToEdge) && !skybox {
            diags.push(
                Diagnostic::warning(Code::CubeNotClamped, format!("the cube map `{name}` is not clamped to edge"))
                    .with_primary(wrap_at.clone(), "not ClampToEdge on every axis")
                    .with_note("cube faces meet at their edges; any other wrap blends in the wrong texels and shows seams"),
            );
        }
        // A texture only the vertex stage samples reads its base level (GLSL's rule there):
        // minification does not apply.
        let vertex_only = stages
            .iter()
            .filter(|s| {
                s.samplers.iter().any(|d| &d.name == name)
                    || s.separate.iter().any(|d| &d.name == name)
            })
            .all(|s| s.stage == Stage::Vertex);
        // A depth texture is compared, not filtered across levels: a shadow map has none.
        if !t.sampler.min.uses_mipmaps() && !vertex_only && !t.kind.is_depth() {
            diags.push(
                Diagnostic::warning(Code::NoMipmaps, format!("texture `{name}` is minified without mipmaps"))
                    .with_primary(loc.first(&[&format!("{key}/sampler/min"), &key]), format!("min: {:?}", t.sampler.min))
                    .with_note("far away, many texels fall into one pixel and the texture aliases (moiré, shimmering): use LinearMipmapLinear"),
            );
        }
    }
    // Uniform declarations that no stage has.
    for (name, u) in &e.uniforms {
        let key = format!("uniforms/{name}");
        let found = stages
            .iter()
            .flat_map(|s| &s.uniforms)
            .find(|d| &d.name == name);
        match found {
            None if crate::effect::feature_active(&u.feature, features) => diags.push(
                Diagnostic::warning(
                    Code::UniformNotDeclared,
                    format!("the uniform `{name}` is not declared by any stage"),
                )
                .with_primary(loc.key(&key), "declared here"),
            ),
            None => {}
            Some(d) => {
                let ty = type_text(&d.ty, d.array);
                if let Some(s) = u.semantic
                    && s.glsl_type() != ty
                {
                    diags.push(
                        Diagnostic::error(
                            Code::UniformType,
                            format!(
                                "uniform `{name}` is `{ty}` but its semantic {s:?} fills a `{}`",
                                s.glsl_type()
                            ),
                        )
                        .with_primary(d.span.clone(), format!("declared `{ty}`"))
                        .with_secondary(loc.value(&format!("{key}/semantic")), "semantic"),
                    );
                }
                if let Some(v) = &u.default
                    && v.glsl_type() != ty
                {
                    diags.push(
                        Diagnostic::error(
                            Code::UniformType,
                            format!(
                                "uniform `{name}` is `{ty}` but its default is a `{}`",
                                v.glsl_type()
                            ),
                        )
                        .with_primary(d.span.clone(), format!("declared `{ty}`"))
                        .with_secondary(loc.value(&format!("{key}/default")), "default"),
                    );
                }
            }
        }
    }
}
