//! An effect's features in a WGSL or SPIR-V stage, which have no preprocessor: a feature is the
//! stage's `override` constant of the same name (`override GLOSS: bool = false;`; in SPIR-V a
//! specialization constant named so, `layout(constant_id = 0) const bool GLOSS = false;`),
//! true in the variants that enable it. The overrides are replaced by their values, the branches a constant
//! condition turns off are dropped, and what only they used is compacted away, so a texture
//! only a feature samples is bound only in that feature's variants — as `#ifdef` does in GLSL.

use std::collections::{BTreeMap, BTreeSet};

use naga::valid::ModuleInfo;
use naga::{Block, Expression, Function, Literal, Module, Statement};

use crate::diag::{Code, Diagnostic, FileId, Span};

/// The stage specialized for the enabled features; the module as it was when it has no
/// overrides.
///
/// # Errors
/// An override that is no feature and has no default, or one naga cannot set.
pub fn specialize(
    module: Module,
    info: ModuleInfo,
    features: &BTreeMap<String, String>,
    enabled: &BTreeSet<String>,
    file: Option<FileId>,
    validate: impl Fn(&Module) -> Result<ModuleInfo, Vec<Diagnostic>>,
) -> Result<(Module, ModuleInfo), Vec<Diagnostic>> {
    if module.overrides.is_empty() {
        return Ok((module, info));
    }
    let mut constants = naga::back::PipelineConstants::default();
    for (h, o) in module.overrides.iter() {
        let Some(name) = &o.name else { continue };
        if features.contains_key(name) {
            let on = if enabled.contains(name) { 1.0 } else { 0.0 };
            // naga keys an override with an id (a SPIR-V specialization constant) by the id.
            let key = o.id.map_or_else(|| name.clone(), |id| id.to_string());
            constants.insert(key, on);
        } else if o.init.is_none() {
            let span = module.overrides.get_span(h).to_range();
            return Err(vec![
                Diagnostic::error(
                    Code::UnsetOverride,
                    format!("the override `{name}` has no default and is no feature of the effect"),
                )
                .with_primary(file.zip(span).map(|(f, r)| Span::new(f, r)), "declared here")
                .with_note("effectc sets an override only for a feature of the same name: give it a default, or declare the feature in `features`"),
            ]);
        }
    }
    let (specialized, _) =
        naga::back::pipeline_constants::process_overrides(&module, &info, None, &constants)
            .map_err(|e| {
                vec![Diagnostic::error(
                    Code::UnsetOverride,
                    format!("the stage's overrides cannot be set: {e}"),
                )]
            })?;
    let mut module = specialized.into_owned();
    let live_constants = constant_bools(&module);
    let mut functions: Vec<&mut Function> = module.functions.iter_mut().map(|(_, f)| f).collect();
    functions.extend(module.entry_points.iter_mut().map(|e| &mut e.function));
    for f in functions {
        drop_dead_branches(f, &live_constants);
    }
    naga::compact::compact(&mut module, naga::compact::KeepUnused::No);
    let info = validate(&module)?;
    Ok((module, info))
}

/// The value of each boolean constant, by handle.
fn constant_bools(module: &Module) -> BTreeMap<naga::Handle<naga::Constant>, bool> {
    module
        .constants
        .iter()
        .filter_map(|(h, c)| match module.global_expressions[c.init] {
            Expression::Literal(Literal::Bool(b)) => Some((h, b)),
            _ => None,
        })
        .collect()
}

/// Replaces each `if` on a constant with the branch taken, and forgets the names of the
/// expressions only the dropped branches computed (so compaction can remove them).
fn drop_dead_branches(f: &mut Function, constants: &BTreeMap<naga::Handle<naga::Constant>, bool>) {
    let mut dropped = Vec::new();
    let body = std::mem::take(&mut f.body);
    f.body = prune(body, &f.expressions, constants, &mut dropped);
    if dropped.is_empty() {
        return;
    }
    let mut gone = BTreeSet::new();
    for block in &dropped {
        emitted(block, &mut gone);
    }
    f.named_expressions.retain(|h, _| !gone.contains(h));
}

fn prune(
    block: Block,
    exprs: &naga::Arena<Expression>,
    constants: &BTreeMap<naga::Handle<naga::Constant>, bool>,
    dropped: &mut Vec<Block>,
) -> Block {
    let mut out = Block::with_capacity(block.len());
    for (stmt, span) in block.span_into_iter() {
        let stmt = match stmt {
            Statement::If {
                condition,
                accept,
                reject,
            } => {
                let value = match exprs[condition] {
                    Expression::Literal(Literal::Bool(b)) => Some(b),
                    Expression::Constant(c) => constants.get(&c).copied(),
                    _ => None,
                };
                match value {
                    Some(taken) => {
                        let (live, dead) = if taken {
                            (accept, reject)
                        } else {
                            (reject, accept)
                        };
                        dropped.push(dead);
                        Statement::Block(prune(live, exprs, constants, dropped))
                    }
                    None => Statement::If {
                        condition,
                        accept: prune(accept, exprs, constants, dropped),
                        reject: prune(reject, exprs, constants, dropped),
                    },
                }
            }
            Statement::Block(b) => Statement::Block(prune(b, exprs, constants, dropped)),
            Statement::Loop {
                body,
                continuing,
                break_if,
            } => Statement::Loop {
                body: prune(body, exprs, constants, dropped),
                continuing: prune(continuing, exprs, constants, dropped),
                break_if,
            },
            Statement::Switch { selector, cases } => Statement::Switch {
                selector,
                cases: cases
                    .into_iter()
                    .map(|c| naga::SwitchCase {
                        body: prune(c.body, exprs, constants, dropped),
                        ..c
                    })
                    .collect(),
            },
            other => other,
        };
        out.push(stmt, span);
    }
    out
}

/// Every expression a block (and the blocks inside it) emits.
fn emitted(block: &Block, out: &mut BTreeSet<naga::Handle<Expression>>) {
    crate::ir::for_each_statement(block, &mut |s| {
        if let Statement::Emit(range) = s {
            out.extend(range.clone());
        }
    });
}
