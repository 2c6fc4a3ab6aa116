//! Elliptical weighted average (EWA) filtering in the shader: a texture's implicit-derivative
//! lookups replaced by an injected function (Heckbert 1989, "Fundamentals of Texture Mapping
//! and Image Warping"; Mavridis and Papaioannou 2011, "High Quality Elliptical Texture
//! Filtering on GPU").
//!
//! The function takes the pixel footprint's ellipse from the texture-coordinate derivatives
//! (the eigenvalues of J Jᵀ are its squared semi-axes, in texels), chooses a level from the
//! minor axis, and averages N trilinear probes with explicit level along the major axis,
//! Gaussian-weighted. The derivatives are taken where the lookup was, so the uniformity
//! of the stage is what it was; inside, nothing needs derivatives.
//!
//! Consumes a fragment stage's naga module; produces the same module with each plain
//! `textureSample(t, s, uv)` of a chosen global `texture_2d<f32>` made a call
//! `effectc_ewa_N_probes(t, s, uv, dpdx(uv), dpdy(uv))`, on the IR: the function is written in
//! WGSL ([`function`]), parsed alone and moved into the module first (naga validates a call only
//! to an earlier function), the lookup's expression becomes the call's result, and the emit that
//! covered it is split around the call. Every target (WGSL, SPIR-V, the extra ones) then carries
//! the same function, and every name and span of the stage stays as it was. A lookup through a
//! function parameter (a texture passed to a helper) is not changed.

use std::collections::{BTreeMap, BTreeSet};

use naga::Module;
use naga::valid::ModuleInfo;

use crate::diag::{Code, Diagnostic};

/// Which textures to filter: (group, binding) of a `texture_2d<f32>` → probes, or none.
pub type Pick<'a> = &'a dyn Fn(u32, u32) -> Option<u32>;

/// Prefix of the injected functions' names (`effectc_ewa_8_probes`), lengthened with `_` while the
/// stage already uses it.
pub const PREFIX: &str = "effectc_ewa";

/// The injected function for `samples` probes, in WGSL, named `{prefix}_{samples}_probes`.
pub fn function(prefix: &str, samples: u32) -> String {
    // The probes' spacing along the major axis, in pixels; they span ±SPAN.
    let spacing = 2.0 * SPAN / samples as f32;
    format!(
        "
// Elliptical weighted average over the pixel footprint, {samples} probes (effectc).
fn {prefix}_{samples}_probes(ewa_texture: texture_2d<f32>, ewa_sampler: sampler, ewa_uv: vec2<f32>, ewa_ddx: vec2<f32>, ewa_ddy: vec2<f32>) -> vec4<f32> {{
    let size = vec2<f32>(textureDimensions(ewa_texture, 0));
    let top = f32(textureNumLevels(ewa_texture) - 1u);
    // The footprint's Jacobian columns in texels, and J Jt = [a b; b c]: its eigenvalues are
    // the ellipse's squared semi-axes (texels per pixel along each).
    let dx = ewa_ddx * size;
    let dy = ewa_ddy * size;
    let a = dx.x * dx.x + dy.x * dy.x;
    let b = dx.x * dx.y + dy.x * dy.y;
    let c = dx.y * dx.y + dy.y * dy.y;
    let mid = 0.5 * (a + c);
    let r = sqrt(max(0.25 * (a - c) * (a - c) + b * b, 0.0));
    let major2 = mid + r;
    let major = sqrt(major2);
    // The major axis' direction, from the better-conditioned of the two eigenvector forms; a
    // circle (or no footprint at all) has none, and any direction does.
    let v = select(vec2<f32>(b, major2 - a), vec2<f32>(major2 - c, b), a >= c);
    let len = length(v);
    let dir = select(vec2<f32>(1.0, 0.0), v / max(len, 1e-20), len > 1e-6 * major);
    // The minor axis, raised to the probes' spacing so that their footprints meet; its level
    // half a step finer, since a trilinear probe blurs about a texel of its level each way.
    let minor = max(sqrt(max(mid - r, 0.0)), major * {spacing:?});
    let lod = clamp(log2(max(minor, 1e-8)) {BIAS:+?}, 0.0, top);
    // One pixel along the major axis, in texture coordinates.
    let step = dir * (major / max(size, vec2<f32>(1.0)));
    var sum = vec4<f32>(0.0);
    var weights = 0.0;
    for (var i = 0u; i < {samples}u; i++) {{
        // Pixels from the centre, within ±{SPAN:?}; Gaussian weights of σ = {SIGMA:?} pixels.
        let d = (f32(i) + 0.5) * {spacing:?} - {SPAN:?};
        let w = exp({falloff:?} * d * d);
        sum += w * textureSampleLevel(ewa_texture, ewa_sampler, ewa_uv + step * d, lod);
        weights += w;
    }}
    return sum / weights;
}}
",
        falloff = -1.0 / (2.0 * SIGMA * SIGMA),
    )
}

/// How far the probes reach along the major axis, in pixels each way.
const SPAN: f32 = 0.7;
/// The Gaussian's standard deviation, in pixels.
const SIGMA: f32 = 0.4;
/// The level's offset from the minor axis' (a negative bias sharpens).
const BIAS: f32 = -0.5;

/// The stage with its chosen lookups filtered by EWA; unchanged (and not revalidated) when
/// none are chosen.
///
/// # Errors
/// The injected function does not parse, or the stage does not validate with it (internal
/// errors).
pub fn apply(
    mut module: Module,
    info: ModuleInfo,
    pick: Pick,
) -> Result<(Module, ModuleInfo), Vec<Diagnostic>> {
    let internal = |what: String| {
        vec![Diagnostic::error(
            Code::Internal,
            format!("internal error: EWA filtering: {what}"),
        )]
    };
    let chosen = chosen_textures(&module, pick);
    // Each lookup: (its function's index among the module's functions, then its entry points;
    // the expression; the probes).
    let mut sites: Vec<(usize, naga::Handle<naga::Expression>, u32)> = Vec::new();
    let functions = module.functions.iter().map(|(_, f)| f);
    let entries = module.entry_points.iter().map(|e| &e.function);
    for (i, f) in functions.chain(entries).enumerate() {
        for (h, e) in f.expressions.iter() {
            if let Some(n) = implicit_lookup(e, f, &chosen) {
                sites.push((i, h, n));
            }
        }
    }
    if sites.is_empty() {
        return Ok((module, info));
    }
    // The functions, each once, first in the module: naga validates a call only to a function
    // before the caller.
    let wanted: BTreeSet<u32> = sites.iter().map(|(_, _, n)| *n).collect();
    let mut prefix = PREFIX.to_string();
    while module
        .functions
        .iter()
        .any(|(_, f)| f.name.as_deref().is_some_and(|n| n.starts_with(&prefix)))
    {
        prefix.push('_');
    }
    let mut injected = Vec::new();
    for n in &wanted {
        let source = function(&prefix, *n);
        let small = naga::front::wgsl::parse_str(&source)
            .map_err(|e| internal(format!("the injected WGSL does not parse: {}", e.message())))?;
        let Some((_, f)) = small.functions.iter().next() else {
            return Err(internal("the injected WGSL has no function".into()));
        };
        injected.push((*n, import(&small, f, &mut module.types).map_err(internal)?));
    }
    let old = std::mem::take(&mut module.functions);
    let mut by_probes = BTreeMap::new();
    for (n, f) in injected {
        by_probes.insert(n, module.functions.append(f, naga::Span::UNDEFINED));
    }
    let mut moved = Vec::new();
    for (h, f) in old.iter() {
        moved.push(module.functions.append(f.clone(), old.get_span(h)));
    }
    let new_handle = |old: naga::Handle<naga::Function>| moved.get(old.index()).copied();
    for h in &moved {
        renumber_calls(&mut module.functions[*h], &new_handle);
    }
    for e in &mut module.entry_points {
        renumber_calls(&mut e.function, &new_handle);
    }
    for (function, expression, n) in sites {
        let callee = by_probes[&n];
        let f = match moved.get(function) {
            Some(h) => &mut module.functions[*h],
            None => &mut module.entry_points[function - moved.len()].function,
        };
        call_instead(f, expression, callee);
    }
    let info = crate::backend::validate_plain(&module)
        .map_err(|e| internal(format!("the stage does not validate with it: {e}")))?;
    Ok((module, info))
}

/// The chosen `texture_2d<f32>` globals → probes.
fn chosen_textures(
    module: &Module,
    pick: Pick,
) -> BTreeMap<naga::Handle<naga::GlobalVariable>, u32> {
    module
        .global_variables
        .iter()
        .filter_map(|(h, g)| {
            let b = g.binding.as_ref()?;
            let sampled_2d = matches!(
                module.types[g.ty].inner,
                naga::TypeInner::Image {
                    dim: naga::ImageDimension::D2,
                    arrayed: false,
                    class: naga::ImageClass::Sampled {
                        kind: naga::ScalarKind::Float,
                        multi: false
                    },
                }
            );
            sampled_2d
                .then(|| pick(b.group, b.binding))
                .flatten()
                .map(|n| (h, n))
        })
        .collect()
}

/// The probes, if `e` is a plain lookup of a chosen global texture whose footprint the
/// hardware would derive: from implicit derivatives, or from the gradients of a `textureGrad`.
fn implicit_lookup(
    e: &naga::Expression,
    f: &naga::Function,
    chosen: &BTreeMap<naga::Handle<naga::GlobalVariable>, u32>,
) -> Option<u32> {
    let naga::Expression::ImageSample {
        image,
        gather: None,
        array_index: None,
        offset: None,
        level: naga::SampleLevel::Auto | naga::SampleLevel::Gradient { .. },
        depth_ref: None,
        clamp_to_edge: false,
        ..
    } = *e
    else {
        return None;
    };
    match f.expressions[image] {
        naga::Expression::GlobalVariable(g) => chosen.get(&g).copied(),
        _ => None,
    }
}

/// A function of another module, its types moved into `types`.
fn import(
    from: &Module,
    f: &naga::Function,
    types: &mut naga::UniqueArena<naga::Type>,
) -> Result<naga::Function, String> {
    let mut map = BTreeMap::new();
    for (h, ty) in from.types.iter() {
        let inner = match ty.inner.clone() {
            naga::TypeInner::Pointer { base, space } => naga::TypeInner::Pointer {
                base: *map.get(&base).ok_or("a pointer to an unknown type")?,
                space,
            },
            inner @ (naga::TypeInner::Scalar(_)
            | naga::TypeInner::Vector { .. }
            | naga::TypeInner::Image { .. }
            | naga::TypeInner::Sampler { .. }) => inner,
            other => return Err(format!("a type it cannot move: {other:?}")),
        };
        let new = types.insert(
            naga::Type {
                name: ty.name.clone(),
                inner,
            },
            naga::Span::UNDEFINED,
        );
        map.insert(h, new);
    }
    let ty = |h: naga::Handle<naga::Type>| map.get(&h).copied().ok_or("an unknown type");
    let mut g = f.clone();
    for a in &mut g.arguments {
        a.ty = ty(a.ty)?;
    }
    if let Some(r) = &mut g.result {
        r.ty = ty(r.ty)?;
    }
    for (_, v) in g.local_variables.iter_mut() {
        v.ty = ty(v.ty)?;
    }
    for (_, e) in g.expressions.iter_mut() {
        match e {
            naga::Expression::Compose { ty: t, .. } | naga::Expression::ZeroValue(t) => {
                *t = ty(*t)?;
            }
            naga::Expression::Constant(_)
            | naga::Expression::Override(_)
            | naga::Expression::GlobalVariable(_)
            | naga::Expression::CallResult(_) => {
                return Err("an expression that refers outside the function".into());
            }
            _ => {}
        }
    }
    g.diagnostic_filter_leaf = None;
    Ok(g)
}

/// Every call in `f` to the function now at `new(old)`.
fn renumber_calls(
    f: &mut naga::Function,
    new: &dyn Fn(naga::Handle<naga::Function>) -> Option<naga::Handle<naga::Function>>,
) {
    for (_, e) in f.expressions.iter_mut() {
        if let naga::Expression::CallResult(h) = e
            && let Some(n) = new(*h)
        {
            *h = n;
        }
    }
    for_each_statement_mut(&mut f.body, &mut |s| {
        if let naga::Statement::Call { function, .. } = s
            && let Some(n) = new(*function)
        {
            *function = n;
        }
    });
}

fn for_each_statement_mut(block: &mut naga::Block, visit: &mut dyn FnMut(&mut naga::Statement)) {
    for (s, _) in block.span_iter_mut() {
        visit(s);
        match s {
            naga::Statement::Block(b) => for_each_statement_mut(b, visit),
            naga::Statement::If { accept, reject, .. } => {
                for_each_statement_mut(accept, visit);
                for_each_statement_mut(reject, visit);
            }
            naga::Statement::Loop {
                body, continuing, ..
            } => {
                for_each_statement_mut(body, visit);
                for_each_statement_mut(continuing, visit);
            }
            naga::Statement::Switch { cases, .. } => {
                for c in cases {
                    for_each_statement_mut(&mut c.body, visit);
                }
            }
            _ => {}
        }
    }
}

/// The lookup at `h` made a call of `callee` with its texture, sampler, coordinate and the
/// coordinate's derivatives, taken where the lookup was: `h` becomes the call's result, and the
/// emit that covered it is split around the call.
fn call_instead(
    f: &mut naga::Function,
    h: naga::Handle<naga::Expression>,
    callee: naga::Handle<naga::Function>,
) {
    let naga::Expression::ImageSample {
        image,
        sampler,
        coordinate,
        level,
        ..
    } = f.expressions[h]
    else {
        return;
    };
    let span = f.expressions.get_span(h);
    // The footprint: the gradients a `textureGrad` gives, or the coordinate's derivatives, new
    // expressions emitted just before the call.
    let (dx, dy, emit) = match level {
        naga::SampleLevel::Gradient { x, y } => (x, y, None),
        _ => {
            let derivative = |axis| naga::Expression::Derivative {
                axis,
                ctrl: naga::DerivativeControl::None,
                expr: coordinate,
            };
            let dx = f
                .expressions
                .append(derivative(naga::DerivativeAxis::X), span);
            let dy = f
                .expressions
                .append(derivative(naga::DerivativeAxis::Y), span);
            (dx, dy, Some(naga::Range::new_from_bounds(dx, dy)))
        }
    };
    f.expressions[h] = naga::Expression::CallResult(callee);
    let call = naga::Statement::Call {
        function: callee,
        arguments: vec![image, sampler, coordinate, dx, dy],
        result: Some(h),
    };
    let body = std::mem::take(&mut f.body);
    f.body = split_emit(body, h, &mut Some((emit, call)));
}

/// The statements that replace a lookup: the new expressions' emit, if any, and the call.
type Replacement = (Option<naga::Range<naga::Expression>>, naga::Statement);

/// `block` with the emit covering `h` split: what comes before `h`, the new derivatives, the
/// call, what comes after.
fn split_emit(
    block: naga::Block,
    h: naga::Handle<naga::Expression>,
    call: &mut Option<Replacement>,
) -> naga::Block {
    let mut out = naga::Block::with_capacity(block.len());
    for (s, span) in block.span_into_iter() {
        let s = match s {
            naga::Statement::Emit(range) if call.is_some() && range.clone().any(|e| e == h) => {
                let handles: Vec<_> = range.clone().collect();
                let before: Vec<_> = handles.iter().copied().take_while(|e| *e != h).collect();
                let after: Vec<_> = handles.iter().copied().skip(before.len() + 1).collect();
                let emit = |run: &[naga::Handle<naga::Expression>]| {
                    run.first()
                        .zip(run.last())
                        .map(|(a, b)| naga::Statement::Emit(naga::Range::new_from_bounds(*a, *b)))
                };
                if let Some(e) = emit(&before) {
                    out.push(e, span);
                }
                if let Some((new, c)) = call.take() {
                    if let Some(range) = new {
                        out.push(naga::Statement::Emit(range), span);
                    }
                    out.push(c, span);
                }
                match emit(&after) {
                    Some(e) => e,
                    None => continue,
                }
            }
            naga::Statement::Block(b) => naga::Statement::Block(split_emit(b, h, call)),
            naga::Statement::If {
                condition,
                accept,
                reject,
            } => naga::Statement::If {
                condition,
                accept: split_emit(accept, h, call),
                reject: split_emit(reject, h, call),
            },
            naga::Statement::Loop {
                body,
                continuing,
                break_if,
            } => naga::Statement::Loop {
                body: split_emit(body, h, call),
                continuing: split_emit(continuing, h, call),
                break_if,
            },
            naga::Statement::Switch { selector, cases } => naga::Statement::Switch {
                selector,
                cases: cases
                    .into_iter()
                    .map(|c| naga::SwitchCase {
                        body: split_emit(c.body, h, call),
                        ..c
                    })
                    .collect(),
            },
            other => other,
        };
        out.push(s, span);
    }
    out
}
