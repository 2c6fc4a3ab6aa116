//! Affine varyings: every float stage output of a vertex entry point and every float input of a
//! fragment entry point interpolated linearly in screen space (WGSL's `@interpolate(linear)`,
//! GLSL's `noperspective`), instead of perspective-correctly. Flat and already qualified
//! varyings stay as they are. The accuracy ladder measures what perspective correction buys with
//! it.

use naga::{Binding, Expression, Handle, Interpolation, Module, ScalarKind, Type, TypeInner};

use crate::Stage;

/// Makes the stage's varyings affine.
pub fn affine(module: &mut Module, stage: Stage) {
    for i in 0..module.entry_points.len() {
        let tys: Vec<Handle<Type>> = match stage {
            Stage::Vertex => {
                let Some(result) = &mut module.entry_points[i].function.result else {
                    continue;
                };
                if let Some(b) = &mut result.binding {
                    qualify(b, &module.types[result.ty].inner);
                }
                vec![result.ty]
            }
            Stage::Fragment => {
                let f = &mut module.entry_points[i].function;
                for a in &mut f.arguments {
                    if let Some(b) = &mut a.binding {
                        qualify(b, &module.types[a.ty].inner);
                    }
                }
                f.arguments.iter().map(|a| a.ty).collect()
            }
        };
        for ty in tys {
            affine_struct(module, i, ty);
        }
    }
}

/// A float varying with perspective (or default) interpolation becomes linear.
fn qualify(binding: &mut Binding, ty: &TypeInner) {
    let float = match ty {
        TypeInner::Scalar(s) | TypeInner::Vector { scalar: s, .. } => s.kind == ScalarKind::Float,
        _ => false,
    };
    if let Binding::Location { interpolation, .. } = binding
        && float
        && matches!(interpolation, None | Some(Interpolation::Perspective))
    {
        *interpolation = Some(Interpolation::Linear);
    }
}

/// An entry point's input or output struct with its members made affine. Types are unique in
/// naga's arena: the struct is replaced in place, or, if the affine struct exists already, the
/// entry point is pointed at it.
fn affine_struct(module: &mut Module, entry: usize, ty: Handle<Type>) {
    let TypeInner::Struct { members, span } = &module.types[ty].inner else {
        return;
    };
    let mut members = members.clone();
    for m in &mut members {
        if let Some(b) = &mut m.binding {
            qualify(b, &module.types[m.ty].inner);
        }
    }
    let new = Type {
        name: module.types[ty].name.clone(),
        inner: TypeInner::Struct {
            members,
            span: *span,
        },
    };
    if new == module.types[ty] {
        return;
    }
    match module.types.get(&new) {
        None => module.types.replace(ty, new),
        Some(existing) => {
            let f = &mut module.entry_points[entry].function;
            if let Some(r) = &mut f.result
                && r.ty == ty
            {
                r.ty = existing;
            }
            for a in &mut f.arguments {
                if a.ty == ty {
                    a.ty = existing;
                }
            }
            for (_, e) in f.expressions.iter_mut() {
                match e {
                    Expression::Compose { ty: t, .. } | Expression::ZeroValue(t) if *t == ty => {
                        *t = existing;
                    }
                    _ => {}
                }
            }
            for (_, v) in f.local_variables.iter_mut() {
                if v.ty == ty {
                    v.ty = existing;
                }
            }
        }
    }
}
