//! The pipeline: an effect (or one shader) in, an [`Output`] or a [`Failure`] out. Stages are
//! loaded ([`crate::load`]) and described (a GLSL stage from its declarations, a WGSL or SPIR-V
//! stage from its naga module); what they share is decided ([`plan::link`]); each GLSL stage is
//! legalized, read by naga and described from its module ([`layer::legalized`]); the effect rules
//! judge every stage's IR description ([`plan::check`]); then each stage is written
//! ([`crate::backend`]), linted and reflected on the IR, and the files and the bundle assembled.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use sha2::{Digest, Sha256};

use crate::Stage;
use crate::backend::CompiledStage;
use crate::bundle::Bundle;
use crate::diag::{self, Code, Diagnostic, Severity, Sources};
use crate::effect::{self, Effect, Locator, StageSource};
use crate::glsl::analyze::StageInfo;
use crate::load::{StageInput, load_stage, read_text, stage_from_path, stage_origin};
use crate::{
    COMPILER_VERSION, Failure, Options, Output, backend, binding, bundle, confine, glsl, layer,
    limits, numeric, plan, reflect, uniformity,
};

/// A stage described for the plan, waiting for it.
enum Described {
    /// A GLSL stage, parsed and analyzed; legalized once the plan is made.
    Glsl(Stage, crate::glsl::parse::Parsed),
    /// A stage read by naga's frontend and validated, its globals claimed for the effect.
    Ir(Box<IrStage>),
}

impl Described {
    fn stage(&self) -> Stage {
        match self {
            Described::Glsl(s, _) => *s,
            Described::Ir(ir) => ir.stage,
        }
    }
}

/// A stage read by naga's frontend and validated, its globals claimed for the effect.
struct IrStage {
    stage: Stage,
    module: naga::Module,
    info: naga::valid::ModuleInfo,
    claimed: layer::bind::Claimed,
    /// Its entry point's name.
    entry: String,
    file: diag::FileId,
}

/// A stage naga has read and validated, waiting for the effect rules before it is written.
struct Validated {
    stage: Stage,
    entry: String,
    module: naga::Module,
    info: naga::valid::ModuleInfo,
    /// A GLSL stage's legalized text.
    legalized: Option<crate::glsl::show::Printed>,
    file: diag::FileId,
    renames: crate::glsl::rewrite::Renames,
}

/// A stage's inputs and outputs named by location: (is an output, location) → name.
type IoNames = BTreeMap<(bool, u32), String>;

/// What describing a WGSL or SPIR-V stage needs of the compile.
struct IrContext<'a> {
    effect: Option<(&'a Effect, &'a Locator)>,
    options: &'a Options,
    features: &'a BTreeSet<String>,
    strict: bool,
}

/// A stage naga has read (WGSL, SPIR-V): its entry point chosen, the uniformity policy and the
/// options applied, validated, specialized for the features, and its globals claimed for the
/// effect; with its description for the plan.
fn describe_ir(
    mut m: naga::Module,
    stage: Stage,
    file: diag::FileId,
    source: Option<&str>,
    io_names: &IoNames,
    cx: &IrContext,
    diags: &mut Vec<Diagnostic>,
) -> Result<(IrStage, StageInfo), Vec<Diagnostic>> {
    let the_effect = cx.effect.map(|(e, _)| e);
    // A stage with text (WGSL) has spans into it; one without (SPIR-V) is shown at its entry.
    let text_file = source.map(|_| file);
    let wanted = the_effect.and_then(|e| e.entry_points.of(stage));
    let entry = layer::entry::select(&mut m, stage, wanted, text_file, source)?;
    let locate = |r: std::ops::Range<usize>| text_file.map(|f| diag::Span::new(f, r));
    let base_level_only = |g: &naga::GlobalVariable| base_level_texture(g, cx.effect, None);
    let policy = uniformity::Policy {
        stage,
        glsl: false,
        strict: cx.strict,
        base_level_only: &base_level_only,
        locate: &locate,
    };
    diags.extend(uniformity::apply(&mut m, &policy));
    if cx.options.affine_varyings {
        layer::interpolation::affine(&mut m, stage);
    }
    let info = backend::validate(&m, None, file)?;
    let no_features = BTreeMap::new();
    let (module, info) = layer::features::specialize(
        m,
        info,
        the_effect.map_or(&no_features, |e| &e.features),
        cx.features,
        text_file,
        |m| backend::validate(m, None, file),
    )?;
    let Some(mut facts) = layer::facts::StageFacts::read(&module, &info, 0) else {
        return Err(vec![lost_entry(stage)]);
    };
    facts.name_io(io_names);
    let text = layer::bind::Text {
        file: text_file,
        source,
        stage,
        entry: entry_span(cx.effect, stage),
    };
    let (claimed, stage_info) =
        layer::bind::claim(&module, &facts, the_effect, cx.features, text, diags);
    Ok((
        IrStage {
            stage,
            module,
            info,
            claimed,
            entry,
            file,
        },
        stage_info,
    ))
}

/// A source that went into the content hash: (name relative to the effect, text, the path it
/// was read from — none for inline code).
type HashInput = (String, Vec<u8>, Option<PathBuf>);

pub(crate) fn compile_effect_inner(path: &Path, options: &Options) -> Result<Output, Failure> {
    let mut sources = Sources::new();
    let text = match read_text(path, limits::MAX_EFFECT_BYTES) {
        Ok(t) => t,
        Err(d) => return Err(Failure::one(d, sources)),
    };
    let file = sources.add(path.display().to_string(), text.clone());
    let effect = match effect::parse(&text, file) {
        Ok(e) => e,
        Err(d) => return Err(Failure::one(d, sources)),
    };
    let locator = Locator::new(&text, file);
    if let Some((key, span)) = locator.duplicates().first() {
        return Err(Failure::one(
            Diagnostic::error(
                Code::InvalidEffect,
                format!("invalid effect file: `{key}` is given twice"),
            )
            .with_primary(Some(span.clone()), "given again here")
            .with_secondary(locator.key(key), "first given here")
            .with_note("RON would silently keep the last one"),
            sources,
        ));
    }
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_else(|| effect.name.clone());
    let folder = confine::Folder::of_file(path, &options.access);
    let dir = path.parent().unwrap_or(Path::new(".")).to_path_buf();

    let mut diags = Vec::new();
    let features: BTreeSet<String> = options.features.iter().cloned().collect();
    for f in &features {
        if !effect.features.contains_key(f) {
            diags.push(
                Diagnostic::error(
                    Code::NoSuchFeature,
                    format!("the effect has no feature `{f}`"),
                )
                .with_primary(
                    locator.first(&["features", "name"]),
                    "features are declared here",
                )
                .with_note(format!(
                    "available: {}",
                    if effect.features.is_empty() {
                        "none".to_string()
                    } else {
                        effect
                            .features
                            .keys()
                            .cloned()
                            .collect::<Vec<_>>()
                            .join(", ")
                    }
                )),
            );
        }
    }
    if !diags.is_empty() {
        return Err(Failure {
            diagnostics: diags,
            sources,
        });
    }
    let defines: Vec<String> = features.iter().cloned().collect();

    let mut stages = Vec::new();
    for (stage, key, src) in [
        (Stage::Vertex, "vertex", &effect.vertex),
        (Stage::Fragment, "fragment", &effect.fragment),
    ] {
        let origin = stage_origin(&locator, &text, key, src);
        match load_stage(
            src,
            &folder,
            &name,
            stage,
            &defines,
            &mut sources,
            Some(&origin),
        ) {
            Ok(s) => stages.push((stage, s)),
            Err(d) => diags.push(d),
        }
    }
    if !diags.is_empty() {
        return Err(Failure {
            diagnostics: diags,
            sources,
        });
    }
    let mut hash_inputs: Vec<HashInput> = vec![(
        relative(path, &dir),
        text.clone().into_bytes(),
        Some(path.to_path_buf()),
    )];
    compile_stages(
        &name,
        Some((&effect, &locator)),
        stages,
        options,
        &features,
        sources,
        &mut hash_inputs,
        &dir,
        false,
    )
}

pub(crate) fn compile_shader_inner(
    path: &Path,
    stage: Option<Stage>,
    options: &Options,
) -> Result<Output, Failure> {
    let mut sources = Sources::new();
    let name = path
        .file_name()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_else(|| "shader".into());
    let stage = match stage {
        Some(s) => s,
        None => {
            // `x.frag.wgsl`, `x.vert.spv`: the stage is named before the language.
            let stem = name
                .strip_suffix(".wgsl")
                .or_else(|| name.strip_suffix(".spv"))
                .unwrap_or(&name);
            match stage_from_path(Path::new(stem)) {
                Ok(s) => s,
                Err(d) => return Err(Failure::one(d, sources)),
            }
        }
    };
    let dir = path.parent().unwrap_or(Path::new(".")).to_path_buf();
    let folder = confine::Folder::of_file(path, &options.access);
    let source = StageSource::File(name.clone());
    let input = match load_stage(
        &source,
        &folder,
        &name,
        stage,
        &options.features,
        &mut sources,
        None,
    ) {
        Ok(i) => i,
        Err(d) => return Err(Failure::one(d, sources)),
    };
    let features: BTreeSet<String> = options.features.iter().cloned().collect();
    let mut hash_inputs = Vec::new();
    compile_stages(
        &name,
        None,
        vec![(stage, input)],
        options,
        &features,
        sources,
        &mut hash_inputs,
        &dir,
        true,
    )
}

#[allow(clippy::too_many_arguments)]
fn compile_stages(
    name: &str,
    effect: Option<(&Effect, &Locator)>,
    stages: Vec<(Stage, StageInput)>,
    options: &Options,
    features: &BTreeSet<String>,
    mut sources: Sources,
    hash_inputs: &mut Vec<HashInput>,
    dir: &Path,
    single: bool,
) -> Result<Output, Failure> {
    let mut diags = Vec::new();
    let strict = options.strict_uniformity
        || effect.is_some_and(|(e, _)| e.uniformity == effect::Uniformity::Strict);

    // Each stage described for the plan: a GLSL stage from its syntax (its compatibility-profile
    // built-ins made ordinary declarations first); a WGSL stage from its validated naga module.
    let mut described: Vec<Described> = Vec::new();
    let mut infos: Vec<StageInfo> = Vec::new();
    // Stages naga reads itself (WGSL, SPIR-V): (stage, file, has text, the module and the
    // names of its inputs and outputs by location).
    type IrRead = Result<(naga::Module, IoNames), Vec<Diagnostic>>;
    let mut ir_stages: Vec<(Stage, diag::FileId, bool, IrRead)> = Vec::new();
    for (stage, input) in stages {
        match input {
            StageInput::Glsl(mut parsed) => {
                parsed.struct_pads = glsl::layout::pad_structs(&mut parsed);
                let implicit = match glsl::compat::lower(&mut parsed, stage) {
                    Ok(i) => i,
                    Err(mut e) => {
                        diags.append(&mut e);
                        continue;
                    }
                };
                match glsl::analyze::analyze(&parsed, stage) {
                    Ok(mut info) => {
                        info.implicit = implicit;
                        infos.push(info);
                        described.push(Described::Glsl(stage, parsed));
                    }
                    Err(mut e) => diags.append(&mut e),
                }
            }
            StageInput::Wgsl { text, file, inputs } => {
                for (p, t) in &inputs {
                    hash_inputs.push((relative(p, dir), t.clone().into_bytes(), Some(p.clone())));
                }
                if inputs.is_empty() {
                    hash_inputs.push((
                        format!("inline {}", stage.short()),
                        text.clone().into_bytes(),
                        None,
                    ));
                }
                let read = backend::parse_wgsl(&text, file);
                ir_stages.push((stage, file, true, read.map(|m| (m, BTreeMap::new()))));
            }
            StageInput::Spirv { bytes, file, path } => {
                // A shader compiled alone is named by its file: its messages have no span.
                let what = if single {
                    format!("`{name}` (the {} stage)", stage.name())
                } else {
                    format!("the {} stage", stage.name())
                };
                let read = crate::spirv::read(&bytes, &what).map(|r| (r.module, r.io_names));
                hash_inputs.push((relative(&path, dir), bytes, Some(path)));
                ir_stages.push((stage, file, false, read));
            }
        }
    }
    for (stage, file, has_text, read) in ir_stages {
        let context = IrContext {
            effect,
            options,
            features,
            strict,
        };
        let at_entry = |mut e: Vec<Diagnostic>| {
            // A stage without text (SPIR-V) is shown where the effect names it.
            for d in &mut e {
                if !has_text && !d.labels.iter().any(|l| l.primary) {
                    let span = entry_span(effect, stage);
                    *d = d
                        .clone()
                        .with_primary(span, format!("the {} stage", stage.name()));
                }
            }
            e
        };
        let described_ir = read.and_then(|(m, names)| {
            describe_ir(
                m,
                stage,
                file,
                has_text.then(|| sources.text(file)),
                &names,
                &context,
                &mut diags,
            )
        });
        match described_ir.map_err(at_entry) {
            Ok((ir, info)) => {
                infos.push(info);
                described.push(Described::Ir(Box::new(ir)));
            }
            // A file both stages read reports its errors once.
            Err(e) => {
                for d in e {
                    if !diags.iter().any(|x| same(x, &d)) {
                        diags.push(d);
                    }
                }
            }
        }
    }
    // The plan, the outputs and the bundle take the stages in pipeline order.
    infos.sort_by_key(|i| i.stage);
    described.sort_by_key(Described::stage);
    if diags.iter().any(Diagnostic::is_error) {
        return Err(Failure {
            diagnostics: diags,
            sources,
        });
    }
    let info_refs: Vec<&StageInfo> = infos.iter().collect();
    let mut plan = plan::link(effect, &info_refs, features, &mut diags);
    let glsl_vertex = described
        .iter()
        .any(|d| matches!(d, Described::Glsl(Stage::Vertex, _)));
    let clip_depth = effect
        .and_then(|(e, _)| e.clip_depth)
        .unwrap_or(if glsl_vertex {
            effect::ClipDepth::Gl
        } else {
            effect::ClipDepth::WebGpu
        });
    plan.gl_clip_depth = clip_depth == effect::ClipDepth::Gl;
    if diags.iter().any(Diagnostic::is_error) {
        return Err(Failure {
            diagnostics: diags,
            sources,
        });
    }

    // Each GLSL stage legalized, read by naga and validated; every stage then described from its
    // module for the effect rules, and each other stage moved onto the binding model.
    let base_level_only = |g: &naga::GlobalVariable| base_level_texture(g, effect, Some(&plan));
    let mut ready: Vec<Validated> = Vec::new();
    let mut on_ir: Vec<StageInfo> = Vec::new();
    // The GLSL stages' uniformity warnings follow the effect rules' diagnostics.
    let mut uniformity_diags = Vec::new();
    for d in described {
        match d {
            Described::Glsl(stage, parsed) => {
                for (p, t) in &parsed.inputs {
                    hash_inputs.push((relative(p, dir), t.clone().into_bytes(), Some(p.clone())));
                }
                let Some(written) = infos.iter().find(|i| i.stage == stage) else {
                    continue;
                };
                let (printed, renames) = match glsl::rewrite::rewrite(parsed, written, &plan) {
                    Ok(r) => r,
                    Err(mut e) => {
                        diags.append(&mut e);
                        continue;
                    }
                };
                let file = sources.add(
                    format!("{name} ({} stage, legalized)", stage.short()),
                    printed.text.clone(),
                );
                let locate = |r: std::ops::Range<usize>| printed.origin(r.start);
                let result = backend::parse_glsl(&printed, stage, file).and_then(|mut m| {
                    let policy = uniformity::Policy {
                        stage,
                        glsl: true,
                        strict,
                        base_level_only: &base_level_only,
                        locate: &locate,
                    };
                    uniformity_diags.extend(uniformity::apply(&mut m, &policy));
                    if options.affine_varyings {
                        layer::interpolation::affine(&mut m, stage);
                    }
                    let info = backend::validate(&m, Some(&printed), file)?;
                    Ok((m, info))
                });
                let (module, info) = match result {
                    Ok(r) => r,
                    Err(mut e) => {
                        diags.append(&mut e);
                        continue;
                    }
                };
                let record = layer::legalized::Record {
                    written,
                    renames: &renames,
                };
                let variant = (effect.map(|(e, _)| e), features);
                let described =
                    layer::legalized::describe(&module, &info, record, &plan, variant, &mut diags);
                match described {
                    Some(d) => on_ir.push(d),
                    None => diags.push(lost_entry(stage)),
                }
                ready.push(Validated {
                    stage,
                    entry: "main".into(),
                    module,
                    info,
                    legalized: Some(printed),
                    file,
                    renames,
                });
            }
            Described::Ir(ir) => {
                let IrStage {
                    stage,
                    mut module,
                    info,
                    claimed,
                    entry,
                    file,
                } = *ir;
                if let Some(i) = infos.iter().find(|i| i.stage == stage) {
                    on_ir.push(i.clone());
                }
                if effect.is_none_or(|(e, _)| e.bindings == effect::Bindings::Model) {
                    layer::bind::remap(&mut module, &claimed, &plan.units);
                }
                let renames = claimed.renames(&module);
                ready.push(Validated {
                    stage,
                    entry,
                    module,
                    info,
                    legalized: None,
                    file,
                    renames,
                });
            }
        }
    }
    if !diags.iter().any(Diagnostic::is_error) {
        let on_ir_refs: Vec<&StageInfo> = on_ir.iter().collect();
        plan::check(effect, &on_ir_refs, features, &mut diags);
    }
    diags.append(&mut uniformity_diags);
    if diags.iter().any(Diagnostic::is_error) {
        return Err(Failure {
            diagnostics: diags,
            sources,
        });
    }
    let infos = on_ir;

    // Textures filtered by an elliptical weighted average: by their sampler state, or all of
    // them with the ladder's option. Every stage is on the binding model by now.
    let on_model = effect.is_none_or(|(e, _)| e.bindings == effect::Bindings::Model);
    let ewa_of = |group: u32, b: u32| -> Option<u32> {
        if group != binding::TEXTURE_GROUP || !on_model {
            return None;
        }
        let name = plan
            .units
            .iter()
            .find(|(_, u)| binding::texture_binding(**u) == b)
            .map(|(n, _)| n)?;
        let declared = effect.and_then(|(e, _)| e.textures.get(name));
        declared
            .and_then(|t| t.sampler.min.ewa_samples())
            .or(options.ewa)
    };
    let mut compiled: Vec<CompiledStage> = Vec::new();
    for mut v in ready {
        if v.stage == Stage::Fragment {
            match layer::ewa::apply(v.module, v.info, &ewa_of) {
                Ok((m, info)) => (v.module, v.info) = (m, info),
                Err(mut e) => {
                    diags.append(&mut e);
                    continue;
                }
            }
        }
        let result = backend::emit_located(
            v.module,
            v.info,
            v.stage,
            options.targets,
            options.read_back,
            v.legalized.as_ref(),
            v.file,
        );
        match result {
            Ok(out) => compiled.push(CompiledStage {
                stage: v.stage,
                entry: v.entry,
                out,
                legalized: v.legalized,
                file: v.file,
                renames: Some(v.renames),
            }),
            Err(mut e) => diags.append(&mut e),
        }
    }
    if diags.iter().any(Diagnostic::is_error) {
        return Err(Failure {
            diagnostics: diags,
            sources,
        });
    }

    numeric::lint(&compiled, &mut diags);

    let reflected = reflect::reflect(effect.map(|(e, _)| e), &plan, &infos, &compiled, &mut diags);
    // Slots kept as written that collide are shown at the effect's choice to keep them.
    if let Some((_, loc)) = effect {
        for d in diags
            .iter_mut()
            .filter(|d| d.code == Code::SlotsDisagree && d.labels.is_empty())
        {
            *d = d.clone().with_primary(
                loc.first(&["bindings"]),
                "bindings kept as the stages write them",
            );
        }
    }
    if options.deny_warnings {
        for d in &mut diags {
            if d.severity == Severity::Warning {
                d.severity = Severity::Error;
                d.notes.push("warnings are errors (--deny-warnings)".into());
            }
        }
    }
    if diags.iter().any(Diagnostic::is_error) {
        return Err(Failure {
            diagnostics: diags,
            sources,
        });
    }

    // Content hash of everything that went in.
    let mut hasher = Sha256::new();
    hasher.update(COMPILER_VERSION.as_bytes());
    for f in features {
        hasher.update(b"\0feature\0");
        hasher.update(f.as_bytes());
    }
    hasher.update(format!("{:?}", options.targets).as_bytes());
    for (p, t, _) in hash_inputs.iter() {
        hasher.update(b"\0file\0");
        hasher.update(p.as_bytes());
        hasher.update(b"\0");
        hasher.update(t);
    }
    let content_hash = hex(&hasher.finalize());

    let mut files = Vec::new();
    let file_name = |stage: Stage, ext: &str| {
        if single {
            format!("{name}.{ext}")
        } else {
            format!("{name}.{}.{ext}", stage.short())
        }
    };
    let mut shaders = Vec::new();
    for CompiledStage {
        stage,
        out: c,
        entry,
        ..
    } in &compiled
    {
        let wgsl = file_name(*stage, "wgsl");
        let spirv = file_name(*stage, "spv");
        if options.targets.wgsl {
            files.push((wgsl.clone(), c.wgsl.clone().into_bytes()));
        }
        if options.targets.spirv {
            files.push((
                spirv.clone(),
                c.spirv.iter().flat_map(|w| w.to_le_bytes()).collect(),
            ));
        }
        for (ext, text) in &c.extra {
            files.push((file_name(*stage, ext), text.clone().into_bytes()));
        }
        shaders.push(bundle::Shader {
            stage: *stage,
            entry_point: entry.clone(),
            wgsl,
            spirv,
        });
    }
    let (e_name, description, render, view, available) = match effect {
        Some((e, _)) => (
            e.name.clone(),
            e.description.clone(),
            e.render.clone(),
            e.view,
            e.features.clone(),
        ),
        None => (
            name.to_string(),
            String::new(),
            Default::default(),
            Default::default(),
            Default::default(),
        ),
    };
    let bundle = Bundle {
        name: e_name,
        description,
        compiler: COMPILER_VERSION.into(),
        content_hash,
        features: features.iter().cloned().collect(),
        available_features: available,
        shaders,
        textures: reflected.textures,
        uniform_block: reflected.uniform_block,
        vertex_inputs: reflected.vertex_inputs,
        varyings: reflected.varyings,
        render,
        view,
        clip_depth,
    };
    if !single {
        match bundle.to_ron() {
            Ok(text) => files.push((format!("{name}.bundle.ron"), text.into_bytes())),
            Err(e) => {
                return Err(Failure::one(
                    Diagnostic::error(
                        Code::Internal,
                        format!("internal error: the bundle could not be written as RON: {e}"),
                    ),
                    sources,
                ));
            }
        }
    }
    Ok(Output {
        name: name.to_string(),
        files,
        bundle,
        legalized: compiled
            .iter()
            .filter_map(|c| Some((c.stage, c.legalized.as_ref()?.text.clone())))
            .collect(),
        warnings: diags,
        sources,
        read: hash_inputs
            .iter()
            .filter_map(|(_, text, path)| path.clone().map(|p| (p, text.clone())))
            .collect(),
    })
}

/// The name of the effect texture bound at `g`, if its sampler reads only the base level (see
/// [`effect::TextureDecl::reads_base_level_only`]). With a plan, `g` is found by its binding (a
/// legalized GLSL stage); without, by its name (a stage not yet on the binding model).
fn base_level_texture(
    g: &naga::GlobalVariable,
    effect: Option<(&Effect, &Locator)>,
    plan: Option<&plan::Plan>,
) -> Option<String> {
    let (e, _) = effect?;
    let name = match plan {
        Some(plan) => {
            let b = g.binding.as_ref()?;
            if b.group != binding::TEXTURE_GROUP {
                return None;
            }
            let (name, _) = plan
                .units
                .iter()
                .find(|(_, u)| binding::texture_binding(**u) == b.binding)?;
            name.clone()
        }
        None => layer::bind::owner(g.name.as_deref()?, Some(e), false)?,
    };
    e.textures
        .get(&name)
        .filter(|t| t.reads_base_level_only())
        .map(|_| name)
}

/// The internal error of a stage whose module has no vertex or fragment entry point left.
fn lost_entry(stage: Stage) -> Diagnostic {
    Diagnostic::error(
        Code::Internal,
        format!(
            "internal error: the {} stage lost its entry point",
            stage.name()
        ),
    )
}

/// The span of a stage's entry (`fragment: Spirv("x.spv")`) in the effect file.
fn entry_span(effect: Option<(&Effect, &Locator)>, stage: Stage) -> Option<diag::Span> {
    effect.and_then(|(_, loc)| loc.value(stage.name()))
}

/// Whether two diagnostics say the same thing at the same places.
fn same(a: &Diagnostic, b: &Diagnostic) -> bool {
    a.code == b.code
        && a.message == b.message
        && a.labels.len() == b.labels.len()
        && a.labels
            .iter()
            .zip(&b.labels)
            .all(|(x, y)| x.span == y.span)
}

/// A source's name for the content hash: relative to the effect's folder, so the same effect
/// hashes the same wherever the checkout lives.
fn relative(p: &Path, dir: &Path) -> String {
    let canonical = crate::files::canonicalize(dir).unwrap_or_else(|_| dir.to_path_buf());
    p.strip_prefix(&canonical)
        .or_else(|_| p.strip_prefix(dir))
        .map(Path::to_path_buf)
        .unwrap_or_else(|_| p.file_name().map(PathBuf::from).unwrap_or_default())
        .display()
        .to_string()
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}
