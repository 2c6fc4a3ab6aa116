//! A WGSL or SPIR-V stage's resources matched to the effect and moved onto the binding model.
//!
//! A texture global belongs to the effect texture that names it (`names: (texture: "…")`) or,
//! by the convention effectc itself writes, to `NAME` when it is called `NAME_texture`. A
//! sampler belongs to the effect texture that names it, to `NAME` when it is called
//! `NAME_sampler`, or else to the texture it samples. The stage's one uniform buffer is the
//! shared block. [`claim`] reports what belongs to nothing and describes the stage to the plan
//! in the terms every language shares; [`remap`] then moves the globals to their unit's slots,
//! as the GLSL legalizer writes them.

use std::collections::{BTreeMap, BTreeSet};

use naga::{GlobalVariable, Handle, Module, ResourceBinding, TypeInner};

use super::facts::{StageFacts, array_of, glsl_type_name};
use crate::binding::{
    TEXTURE_GROUP, UNIFORM_BINDING, UNIFORM_GROUP, sampler_binding, texture_binding,
};
use crate::diag::{Code, Diagnostic, FileId, Span};
use crate::effect::Effect;
use crate::glsl::analyze::{SamplerDecl, SamplerType, StageInfo, UniformDecl, Varying};
use crate::glsl::parse::Version;

/// A texture's globals in a stage: (its texture, its sampler).
pub type Pair = (
    Option<Handle<GlobalVariable>>,
    Option<Handle<GlobalVariable>>,
);

/// A stage's globals, by the effect texture they belong to.
#[derive(Clone, Debug, Default)]
pub struct Claimed {
    /// Effect texture → its globals.
    pub textures: BTreeMap<String, Pair>,
    /// The uniform buffer that is the shared block.
    pub uniforms: Option<Handle<GlobalVariable>>,
}

/// Where a stage's text is, for spans: a file (WGSL), or none (SPIR-V has no text).
#[derive(Clone, Debug)]
pub struct Text<'a> {
    pub file: Option<FileId>,
    /// The text naga read, to place what naga keeps no span for (entry-point inputs and outputs).
    pub source: Option<&'a str>,
    /// How the stage is named in messages: `the fragment stage`.
    pub stage: crate::Stage,
    /// Where a stage without text (SPIR-V) is named in the effect file: its entry.
    pub entry: Option<Span>,
}

impl Text<'_> {
    fn span(&self, r: &Option<std::ops::Range<usize>>) -> Option<Span> {
        match self.file {
            Some(f) => Some(Span::new(f, r.clone()?)),
            None => self.entry.clone(),
        }
    }

    /// The declaration `@location(N) … name` of an input or output, by its text: searched from
    /// `start` (the entry point, for its parameters), else from the top (a struct's members).
    fn io_span(&self, location: u32, name: &str, start: Option<usize>) -> Option<Span> {
        start
            .and_then(|s| self.io_span_from(location, name, s))
            .or_else(|| self.io_span_from(location, name, 0))
            .or_else(|| self.file.is_none().then(|| self.entry.clone()).flatten())
    }

    fn io_span_from(&self, location: u32, name: &str, start: usize) -> Option<Span> {
        let text = self.source?;
        let mut from = start;
        while let Some(at) = text.get(from..)?.find("@location(") {
            let start = from + at;
            from = start + 1;
            let rest = text.get(start + "@location(".len()..)?;
            let Some(close) = rest.find(')') else { break };
            if rest[..close].trim() != location.to_string() {
                continue;
            }
            // The declared name is the last identifier before the `:` that follows.
            let after = &rest[close + 1..];
            let Some(colon) = after.find(':') else {
                continue;
            };
            let decl = &after[..colon];
            let decl = decl.trim_end();
            let word_start = decl
                .char_indices()
                .rev()
                .find(|(_, c)| !(c.is_alphanumeric() || *c == '_'))
                .map_or(0, |(i, c)| i + c.len_utf8());
            let word = decl.get(word_start..).unwrap_or_default();
            if word == name {
                let abs = start + "@location(".len() + close + 1 + word_start;
                return Some(Span::new(self.file?, abs..abs + word.len()));
            }
        }
        None
    }
}

/// The effect texture `var` belongs to, by name: the effect's `names`, or `NAME_texture` /
/// `NAME_sampler` (`suffix`). Without an effect, the convention alone, or the name itself.
pub fn owner(var: &str, effect: Option<&Effect>, sampler: bool) -> Option<String> {
    let suffix = if sampler { "_sampler" } else { "_texture" };
    match effect {
        Some(e) => e
            .textures
            .iter()
            .find(|(n, t)| {
                let named = if sampler {
                    t.names.sampler.as_deref()
                } else {
                    t.names.texture.as_deref()
                };
                match named {
                    Some(given) => given == var,
                    None => var.strip_suffix(suffix) == Some(n.as_str()),
                }
            })
            .map(|(n, _)| n.clone()),
        None => Some(var.strip_suffix(suffix).unwrap_or(var).to_string()),
    }
}

/// Claims the stage's globals for the effect's textures and the shared block, and describes
/// the stage for the plan. Errors go to `diags`.
pub fn claim(
    module: &Module,
    facts: &StageFacts,
    effect: Option<&Effect>,
    features: &BTreeSet<String>,
    text: Text,
    diags: &mut Vec<Diagnostic>,
) -> (Claimed, StageInfo) {
    let mut claimed = Claimed::default();
    let mut info = StageInfo::described(
        text.stage,
        Version {
            number: 450,
            es: false,
        },
    );
    info.links_by_location = true;
    let stage = text.stage.name();

    for t in facts
        .textures
        .iter()
        .filter(|t| facts.used.contains(&t.handle))
    {
        let Some(name) = owner(&t.name, effect, false) else {
            diags.push(unowned(&text, "texture", &t.name, &t.span));
            continue;
        };
        // A texture of a feature the variant leaves out cannot be sampled in it.
        let feature = effect
            .and_then(|e| e.textures.get(&name))
            .and_then(|d| d.feature.as_ref())
            .filter(|f| !crate::effect::feature_active(&Some(f.to_string()), features));
        if let Some(f) = feature {
            diags.push(
                Diagnostic::error(
                    Code::SamplerWithoutTexture,
                    format!(
                        "the {stage} stage samples `{}`, the texture `{name}`, which this variant leaves out (`feature: \"{f}\"`)",
                        t.name
                    ),
                )
                .with_primary(text.span(&t.span), "sampled in every variant")
                .with_note(format!(
                    "sample it only where the stage's `override {}: bool = false;` is {}, so this variant does not",
                    crate::effect::feature_name(f),
                    if f.starts_with('!') { "false" } else { "true" }
                )),
            );
            continue;
        }
        let Some(kind) = t.kind else {
            diags.push(
                Diagnostic::error(
                    Code::SamplerType,
                    format!(
                        "the texture `{}` of the {stage} stage is a `{}`, which no effect texture kind holds",
                        t.name, t.written
                    ),
                )
                .with_primary(text.span(&t.span), "this type")
                .with_note("effects bind Tex2D, Cube, Tex2DArray and the depth kinds (texture_2d<f32>, texture_cube<f32>, texture_2d_array<f32>, texture_depth_*)"),
            );
            continue;
        };
        claimed.textures.entry(name.clone()).or_default().0 = Some(t.handle);
        info.samplers.push(SamplerDecl {
            name,
            ty: SamplerType::of_kind(kind),
            written: Some(t.written.clone()),
            global: Some(t.name.clone()),
            span: text.span(&t.span),
        });
    }

    for s in facts
        .samplers
        .iter()
        .filter(|s| facts.used.contains(&s.handle))
    {
        // By name, else by the textures it samples.
        let by_name = owner(&s.name, effect, true)
            .filter(|n| effect.is_some() || claimed.textures.contains_key(n));
        let owners: Vec<String> = match by_name {
            Some(n) => vec![n],
            None => {
                let mut v: Vec<String> = facts
                    .sampled
                    .iter()
                    .filter(|(_, smp)| *smp == s.handle)
                    .filter_map(|(tex, _)| {
                        claimed
                            .textures
                            .iter()
                            .find(|(_, (t, _))| *t == Some(*tex))
                            .map(|(n, _)| n.clone())
                    })
                    .collect();
                v.sort();
                v.dedup();
                v
            }
        };
        // A sampler of a texture already reported as belonging to nothing is not reported again.
        let of_unclaimed = facts.sampled.iter().any(|(tex, smp)| {
            *smp == s.handle && !claimed.textures.values().any(|(t, _)| *t == Some(*tex))
        });
        match owners.as_slice() {
            [] if of_unclaimed => {}
            [] => diags.push(unowned(&text, "sampler", &s.name, &s.span)),
            [one] => {
                let entry = claimed.textures.entry(one.clone()).or_default();
                entry.1 = Some(s.handle);
                let kind = info
                    .samplers
                    .iter()
                    .find(|d| &d.name == one)
                    .map(|d| d.ty.kind());
                if let Some(kind) = kind
                    && kind.is_depth() != s.comparison
                {
                    diags.push(
                        Diagnostic::error(
                            Code::KindMismatch,
                            if s.comparison {
                                format!("texture `{one}` is a {kind:?} texture but the {stage} stage samples it with the comparison sampler `{}`", s.name)
                            } else {
                                format!("texture `{one}` is a depth texture but the {stage} stage samples it with `{}`, which is no `sampler_comparison`", s.name)
                            },
                        )
                        .with_primary(text.span(&s.span), "this sampler")
                        .with_note("depth kinds are sampled with a comparison (sampler_comparison, textureSampleCompare); the others with a plain sampler"),
                    );
                }
            }
            _ => diags.push(
                Diagnostic::error(
                    Code::SamplerOnTwoUnits,
                    format!(
                        "the sampler `{}` of the {stage} stage samples the textures {}",
                        s.name,
                        owners
                            .iter()
                            .map(|n| format!("`{n}`"))
                            .collect::<Vec<_>>()
                            .join(" and ")
                    ),
                )
                .with_primary(text.span(&s.span), "this sampler")
                .with_note(
                    "each texture unit has its own sampler state: declare one sampler per texture",
                ),
            ),
        }
    }

    // The uniforms: one buffer of struct type, the shared block.
    let used: Vec<_> = facts
        .uniforms
        .iter()
        .filter(|u| facts.used.contains(&u.handle))
        .collect();
    if let [u] = used.as_slice()
        && let TypeInner::Struct { members, .. } =
            &module.types[module.global_variables[u.handle].ty].inner
    {
        claimed.uniforms = Some(u.handle);
        for m in members {
            let (element, array) = match array_of(&module.types[m.ty].inner) {
                Some((base, n)) => (base, Some(n)),
                None => (m.ty, None),
            };
            info.uniforms.push(UniformDecl {
                name: m.name.clone().unwrap_or_default(),
                ty: glsl_type_name(&module.types[element].inner),
                array,
                struct_name: None,
                default: None,
                span: text.span(&u.span),
            });
        }
    } else if let Some(u) = used.first() {
        diags.push(
            Diagnostic::error(
                Code::UniformBuffers,
                format!(
                    "the {stage} stage has {} uniform buffer{}; an effect's uniforms are one buffer of struct type",
                    used.len(),
                    if used.len() == 1 { " that is not a struct" } else { "s" }
                ),
            )
            .with_primary(text.span(&u.span), "a uniform buffer")
            .with_note("declare one `var<uniform>` of a struct holding every uniform; the effect names its members"),
        );
    }

    // An input is declared among the entry point's parameters, or in a struct they take.
    let entry_at = text
        .source
        .and_then(|t| t.find(&format!("fn {}(", facts.entry)));
    let varying = |v: &super::facts::IoVar, start: Option<usize>| Varying {
        name: v.name.clone(),
        ty: v.ty.clone(),
        array: None,
        interpolation: v.interpolation.clone(),
        location: Some(v.location),
        span: text.io_span(v.location, &v.name, start),
    };
    info.inputs = facts.inputs.iter().map(|v| varying(v, entry_at)).collect();
    info.outputs = facts.outputs.iter().map(|v| varying(v, None)).collect();
    (claimed, info)
}

impl Claimed {
    /// The claimed globals' names, as the GLSL legalizer reports its renames (reflection reads
    /// which stages sample each texture from them).
    pub fn renames(&self, module: &Module) -> crate::glsl::rewrite::Renames {
        let name = |h: &Option<Handle<GlobalVariable>>| {
            h.and_then(|h| module.global_variables[h].name.clone())
                .unwrap_or_default()
        };
        crate::glsl::rewrite::Renames {
            samplers: self
                .textures
                .iter()
                .map(|(n, (t, s))| (n.clone(), (name(t), name(s))))
                .collect(),
            ..Default::default()
        }
    }
}

/// E0101 for a texture or sampler global (`what`) that belongs to no effect texture.
fn unowned(
    text: &Text,
    what: &str,
    var: &str,
    span: &Option<std::ops::Range<usize>>,
) -> Diagnostic {
    if var.is_empty() {
        return Diagnostic::error(
            Code::SamplerWithoutTexture,
            format!(
                "the {} stage has an unnamed {what}, which no effect texture can name",
                text.stage.name()
            ),
        )
        .with_primary(text.span(span), "declared here")
        .with_note("effectc binds textures and samplers by name: keep the SPIR-V module's debug names (glslangValidator without -g0, DXC without -Qstrip_debug)");
    }
    Diagnostic::error(
        Code::SamplerWithoutTexture,
        format!(
            "the {what} `{var}` of the {} stage has no texture in the effect file",
            text.stage.name()
        ),
    )
    .with_primary(text.span(span), "declared here")
    .with_note(no_owner_note(var, &format!("_{what}")))
}

fn no_owner_note(var: &str, suffix: &str) -> String {
    match var.strip_suffix(suffix) {
        Some(base) => format!(
            "the effect has no texture `{base}`: add `\"{base}\": (unit: N, kind: …)` to `textures`, or name the variable after one (`NAME{suffix}`)"
        ),
        None => format!(
            "name it `NAME{suffix}` after the effect texture `NAME`, or give that texture `names: (texture: \"…\", sampler: \"…\")`"
        ),
    }
}

/// Moves the claimed globals to the binding model: each texture and sampler to its unit's slots
/// (`units`: effect texture → unit), the uniform buffer to the shared block's.
pub fn remap(module: &mut Module, claimed: &Claimed, units: &BTreeMap<String, u32>) {
    let mut set = |h: Handle<GlobalVariable>, group: u32, binding: u32| {
        module.global_variables[h].binding = Some(ResourceBinding { group, binding });
    };
    for (name, (tex, smp)) in &claimed.textures {
        let Some(unit) = units.get(name) else {
            continue;
        };
        if let Some(t) = tex {
            set(*t, TEXTURE_GROUP, texture_binding(*unit));
        }
        if let Some(s) = smp {
            set(*s, TEXTURE_GROUP, sampler_binding(*unit));
        }
    }
    if let Some(u) = claimed.uniforms {
        set(u, UNIFORM_GROUP, UNIFORM_BINDING);
    }
}
