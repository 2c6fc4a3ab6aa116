//! std140 inside structs: naga's GLSL frontend aligns a struct member of a struct to the
//! member's own alignment and rounds a struct's size only to its largest member, where std140
//! (and WGSL's uniform address space, which naga then validates) align and round structs to 16
//! bytes. Explicit `float effectc_padN;` fields make naga's layout std140's.
//!
//! Consumes a parsed stage; rewrites its struct definitions in place (a struct-typed field on a
//! declaration of its own, padding before it, and padding at the end to a multiple of 16) and
//! records where the padding went,
//! so constructor calls (`Light(p, a)`) can be given zeros there.

use std::collections::BTreeMap;

use glsl_lang::ast::{self, TypeSpecifierNonArrayData as TS};

use super::analyze::{self};
use super::parse::Parsed;
use super::show;
use crate::binding::std140;

/// Pads every struct the stage defines; returns, per struct that changed, the positions of the
/// padding among its (one-identifier-per-declaration) fields.
pub fn pad_structs(parsed: &mut Parsed) -> BTreeMap<String, Vec<usize>> {
    let mut layouts: BTreeMap<String, Vec<(String, Option<u32>)>> = BTreeMap::new();
    let mut pads = BTreeMap::new();
    let mut next_pad = 0;
    let constants = parsed.int_constants.clone();
    for decl in &mut parsed.unit.0 {
        let ast::ExternalDeclarationData::Declaration(d) = &mut **decl else {
            continue;
        };
        let ast::DeclarationData::InitDeclaratorList(list) = &mut **d else {
            continue;
        };
        let TS::Struct(s) = &mut *list.head.ty.ty.ty else {
            continue;
        };
        let Some(name) = s.name.as_ref().map(|n| n.0.to_string()) else {
            continue;
        };
        let mut fields = Vec::new();
        let mut layout = Vec::new();
        let mut positions = Vec::new();
        let mut offset = 0u32;
        let mut pad = |fields: &mut Vec<ast::StructFieldSpecifier>,
                       layout: &mut Vec<(String, Option<u32>)>,
                       positions: &mut Vec<usize>,
                       offset: &mut u32| {
            while !offset.is_multiple_of(16) {
                positions.push(fields.len());
                fields.push(pad_field(next_pad));
                layout.push(("float".to_string(), None));
                next_pad += 1;
                *offset += 4;
            }
        };
        for field in std::mem::take(&mut s.fields) {
            if analyze::sampler_type(&field.ty.ty).is_some() {
                fields.push(field);
                continue;
            }
            let ty = show::type_non_array(&field.ty.ty);
            let is_struct = layouts.contains_key(&ty);
            for id in &field.identifiers {
                let spec = id.array_spec.clone().or(field.ty.array_specifier.clone());
                let array = array_len(&spec, &constants);
                let (size, align) = std140(&ty, array, &layouts, 0);
                if is_struct {
                    pad(&mut fields, &mut layout, &mut positions, &mut offset);
                }
                offset = offset.div_ceil(align) * align + size;
                layout.push((ty.clone(), array));
                if is_struct && field.identifiers.len() > 1 {
                    // One declaration per struct-typed identifier, so padding can go between.
                    let mut one = field.clone();
                    one.identifiers = vec![id.clone()];
                    fields.push(one);
                }
            }
            if !(is_struct && field.identifiers.len() > 1) {
                fields.push(field);
            }
        }
        // std140 rounds a struct's size to 16, so what follows it starts on a new 16 bytes.
        if !layout.is_empty() {
            pad(&mut fields, &mut layout, &mut positions, &mut offset);
        }
        s.fields = fields;
        if !positions.is_empty() {
            pads.insert(name.clone(), positions);
        }
        layouts.insert(name, layout);
    }
    pads
}

/// Whether a member is padding the legalizer added for std140 (`effectc_padN`, in a struct
/// `effectc_padN_`): reflection leaves such members out.
pub fn is_padding(name: &str) -> bool {
    name.strip_prefix("effectc_pad")
        .is_some_and(|n| n.trim_end_matches('_').parse::<u32>().is_ok())
}

fn pad_field(n: usize) -> ast::StructFieldSpecifier {
    let id = ast::ArrayedIdentifier::new(
        ast::ArrayedIdentifierData::new(
            ast::Identifier::new(ast::IdentifierData(format!("effectc_pad{n}_").into()), None),
            None,
        ),
        None,
    );
    ast::StructFieldSpecifier::new(
        ast::StructFieldSpecifierData {
            qualifier: None,
            ty: ast::TypeSpecifierData::from(TS::Float).into(),
            identifiers: vec![id],
        },
        None,
    )
}

fn array_len(
    spec: &Option<ast::ArraySpecifier>,
    constants: &std::collections::HashMap<String, i64>,
) -> Option<u32> {
    let spec = spec.as_ref()?;
    match spec.dimensions.first().map(|d| &**d) {
        Some(ast::ArraySpecifierDimensionData::ExplicitlySized(e)) => {
            super::parse::const_int(e, constants, 0).and_then(|n| u32::try_from(n).ok())
        }
        _ => None,
    }
}
