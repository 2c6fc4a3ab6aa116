//! SPIR-V stages: HLSL (through DXC or glslang), Slang, GLSL compiled by glslang, … read into
//! naga's IR, so the effect layer sees them as it sees every other stage.
//!
//! Consumes the bytes of a SPIR-V module; produces a naga module and the names of the entry
//! point's inputs and outputs by location (naga names neither the members of the output struct
//! it builds nor, without debug names, anything). Before naga reads it, the module is rewritten
//! with rspirv in one way: each combined image-sampler (`uniform sampler2D t;` as glslang
//! writes it: an `OpTypeSampledImage` variable, which naga's frontend cannot load) becomes a
//! texture `t_texture` and a sampler `t_sampler` — the split the GLSL legalizer makes, with its
//! names — and each load of it loads both and joins them with `OpSampledImage`. Function
//! parameters of combined type are split the same way, and the calls pass both halves.
//!
//! naga's frontend is run without its clip-space y flip (`adjust_coordinate_space`): shaders
//! written for OpenGL, Direct3D or WebGPU (y up in clip space) keep the frames the right way up.

use std::collections::{BTreeMap, BTreeSet};

use rspirv::binary::Assemble;
use rspirv::dr::{Instruction, Module, Operand};
use rspirv::spirv::{Decoration, Op, StorageClass, Word};

use crate::diag::{Code, Diagnostic};

mod check;
use check::{
    Index, calls_resolve, composite_indices_fit, coordinates_are_values, ids_within_bound,
    instructions_fit, operands_are_numbers, types_fit,
};

/// A sampler split from a combined image-sampler gets its texture's binding plus this, so the
/// two never collide before the effect layer moves both onto the unit's slots.
const SPLIT_SAMPLER_BINDING: u32 = 1 << 20;

/// A SPIR-V stage in naga's IR.
pub struct Read {
    pub module: naga::Module,
    /// (is an output, location) → the variable's name, from the module's debug names.
    pub io_names: BTreeMap<(bool, u32), String>,
}

/// Reads a SPIR-V stage (`what` names it in messages).
///
/// # Errors
/// Bytes that are no SPIR-V module, a combined image-sampler used in a way that cannot be
/// split, and naga's frontend errors.
pub fn read(bytes: &[u8], what: &str) -> Result<Read, Vec<Diagnostic>> {
    let invalid = |why: String| {
        vec![Diagnostic::error(
            Code::InvalidSpirv,
            format!("{what} is not a SPIR-V module: {why}"),
        )]
    };
    let words = words(bytes).map_err(invalid)?;
    // First: rspirv's loader and naga's frontend both panic on some invalid modules.
    validate(&words).map_err(|(why, at)| {
        let mut d = Diagnostic::error(
            Code::InvalidSpirv,
            format!("{what} is not a valid SPIR-V module: {why}"),
        );
        if !at.is_empty() {
            d = d.with_note(format!("at `{at}`"));
        }
        vec![d.with_note("SPIRV-Tools' validator (what `spirv-val` runs) refused it")]
    })?;
    let mut module = checked(&words).map_err(invalid)?;
    let io_names = io_names(&module);
    split_combined(&mut module).map_err(|why| {
        vec![Diagnostic::error(
            Code::InvalidSpirv,
            format!("{what}: {why}"),
        )
        .with_note("effectc splits each combined image-sampler into a texture and a sampler; it can follow loads, function parameters and calls")]
    })?;
    let words = module.assemble();
    let options = naga::front::spv::Options {
        adjust_coordinate_space: false,
        strict_capabilities: true,
        block_ctx_dump_prefix: None,
    };
    let module = naga::front::spv::Frontend::new(words.into_iter(), &options)
        .parse()
        .map_err(|e| {
            vec![Diagnostic::error(
                Code::Frontend,
                format!("SPIR-V error in {what}: {e}"),
            )]
        })?;
    Ok(Read { module, io_names })
}

/// The module read by rspirv, after effectc's own checks: the cases where rspirv 0.12's loader or
/// naga 30's frontend were seen to panic (each found by the `spirv_effect` fuzz target). Behind
/// the validator they refuse nothing more; without it (wasm32) they are the only guard.
fn checked(words: &[u32]) -> Result<Module, String> {
    instructions_fit(words)?;
    let module = rspirv::dr::load_words(words).map_err(|e| e.to_string())?;
    calls_resolve(&module)?;
    types_fit(&module)?;
    let index = Index::of(&module);
    coordinates_are_values(&module, &index)?;
    composite_indices_fit(&module, &index)?;
    operands_are_numbers(&module, &index)?;
    // Last before the split, which numbers its new ids from the bound up.
    ids_within_bound(&module)?;
    Ok(module)
}

/// SPIRV-Tools' validator, the one `spirv-val` runs: rspirv's loader and naga's frontend assume a
/// valid module and panic on many invalid ones, so none reaches them. The wasm32 build (the
/// playground) has only [`checked`]: the validator is C++.
///
/// Universal SPIR-V 1.6 accepts every version up to 1.6 and no environment's extra rules, and
/// scalar block layout is the most permissive layout rule: what glslang, DXC or Slang write for
/// a graphics stage passes whatever environment they wrote it for, and naga checks the layouts.
///
/// The error is the validator's message and the instruction it names, disassembled (or empty).
#[cfg(all(feature = "spirv-val", not(target_arch = "wasm32")))]
fn validate(words: &[u32]) -> Result<(), (String, String)> {
    use spirv_tools::val::{Validator, ValidatorOptions};
    let options = ValidatorOptions {
        scalar_block_layout: true,
        ..ValidatorOptions::default()
    };
    spirv_tools::val::create(Some(spirv_tools::TargetEnv::Universal_1_6))
        .validate(words, Some(options))
        .map_err(|e| match e.diagnostic {
            Some(d) => (d.message, d.notes.trim().to_string()),
            None => (
                format!("SPIRV-Tools' validator failed ({:?})", e.inner),
                String::new(),
            ),
        })
}

#[cfg(not(all(feature = "spirv-val", not(target_arch = "wasm32"))))]
fn validate(_: &[u32]) -> Result<(), (String, String)> {
    Ok(())
}

/// The module's words: little-endian, or big-endian when the magic number says so.
fn words(bytes: &[u8]) -> Result<Vec<u32>, String> {
    if bytes.len() < 20 || !bytes.len().is_multiple_of(4) {
        return Err(format!(
            "{} bytes is not a whole number of words with a header",
            bytes.len()
        ));
    }
    let le: Vec<u32> = bytes
        .chunks_exact(4)
        .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
        .collect();
    match le.first() {
        Some(&0x0723_0203) => Ok(le),
        Some(&0x0302_2307) => Ok(le.into_iter().map(u32::swap_bytes).collect()),
        Some(m) => Err(format!("the magic number is {m:#010x}, not 0x07230203")),
        None => Err("it is empty".into()),
    }
}

fn id(op: Option<&Operand>) -> Option<Word> {
    match op {
        Some(Operand::IdRef(i)) => Some(*i),
        _ => None,
    }
}

/// Names of the Input and Output variables with a Location, by (is output, location).
fn io_names(m: &Module) -> BTreeMap<(bool, u32), String> {
    let names: BTreeMap<Word, &str> = m
        .debug_names
        .iter()
        .filter(|i| i.class.opcode == Op::Name)
        .filter_map(|i| match (id(i.operands.first()), i.operands.get(1)) {
            (Some(t), Some(Operand::LiteralString(s))) => Some((t, s.as_str())),
            _ => None,
        })
        .collect();
    let locations: BTreeMap<Word, u32> = m
        .annotations
        .iter()
        .filter(|i| i.class.opcode == Op::Decorate)
        .filter_map(
            |i| match (id(i.operands.first()), i.operands.get(1), i.operands.get(2)) {
                (
                    Some(t),
                    Some(Operand::Decoration(Decoration::Location)),
                    Some(Operand::LiteralBit32(l)),
                ) => Some((t, *l)),
                _ => None,
            },
        )
        .collect();
    let mut out = BTreeMap::new();
    for v in &m.types_global_values {
        if v.class.opcode != Op::Variable {
            continue;
        }
        let Some(var) = v.result_id else { continue };
        let output = match v.operands.first() {
            Some(Operand::StorageClass(StorageClass::Output)) => true,
            Some(Operand::StorageClass(StorageClass::Input)) => false,
            _ => continue,
        };
        if let (Some(l), Some(n)) = (locations.get(&var), names.get(&var))
            && !n.is_empty()
        {
            out.insert((output, *l), n.to_string());
        }
    }
    out
}

/// What the split needs to know of one combined type.
#[derive(Clone, Copy)]
struct Combined {
    /// The `OpTypeSampledImage` and its image type.
    sampled: Word,
    image: Word,
    /// UniformConstant pointers to the image and to the sampler.
    image_ptr: Word,
    sampler_ptr: Word,
}

struct Ids(Word);

impl Ids {
    /// A new id; past the largest a module can have it keeps giving the last (the split then
    /// fails: see [`split_combined`]).
    fn fresh(&mut self) -> Word {
        let id = self.0;
        self.0 = self.0.saturating_add(1);
        id
    }
}

/// Splits every combined image-sampler variable and parameter (see the module doc).
fn split_combined(m: &mut Module) -> Result<(), String> {
    let Some(header) = m.header.as_mut() else {
        return Err("the module has no header".into());
    };
    let mut ids = Ids(header.bound);

    // The combined pointer types: UniformConstant pointer → its sampled image type.
    let mut image_of_sampled: BTreeMap<Word, Word> = BTreeMap::new();
    let mut sampler_type = None;
    let mut pointers: BTreeMap<(Word, bool), Word> = BTreeMap::new(); // (pointee, uniform-constant)
    for i in &m.types_global_values {
        match i.class.opcode {
            Op::TypeSampledImage => {
                if let (Some(r), Some(img)) = (i.result_id, id(i.operands.first())) {
                    image_of_sampled.insert(r, img);
                }
            }
            Op::TypeSampler => sampler_type = i.result_id,
            Op::TypePointer => {
                if let (Some(r), Some(Operand::StorageClass(sc)), Some(p)) =
                    (i.result_id, i.operands.first(), id(i.operands.get(1)))
                {
                    pointers
                        .entry((p, *sc == StorageClass::UniformConstant))
                        .or_insert(r);
                }
            }
            _ => {}
        }
    }
    let combined_ptrs: BTreeMap<Word, Word> = pointers
        .iter()
        .filter(|((p, uc), _)| *uc && image_of_sampled.contains_key(p))
        .map(|((p, _), r)| (*r, *p))
        .collect();
    if combined_ptrs.is_empty() {
        return Ok(());
    }

    // The types the halves need, declared after the combined pointer type they replace.
    let mut new_types: Vec<(Word, Instruction)> = Vec::new(); // (after this id, instruction)
    let sampler = match sampler_type {
        Some(s) => s,
        None => {
            let s = ids.fresh();
            let first = *combined_ptrs.keys().next().unwrap_or(&0);
            new_types.push((
                first,
                Instruction::new(Op::TypeSampler, None, Some(s), vec![]),
            ));
            s
        }
    };
    let mut pointer_to = |pointee: Word, after: Word, new_types: &mut Vec<(Word, Instruction)>| {
        *pointers.entry((pointee, true)).or_insert_with(|| {
            let p = ids.fresh();
            new_types.push((
                after,
                Instruction::new(
                    Op::TypePointer,
                    None,
                    Some(p),
                    vec![
                        Operand::StorageClass(StorageClass::UniformConstant),
                        Operand::IdRef(pointee),
                    ],
                ),
            ));
            p
        })
    };
    let mut kinds: BTreeMap<Word, Combined> = BTreeMap::new(); // combined pointer → split
    for (&ptr, &sampled) in &combined_ptrs {
        let image = image_of_sampled.get(&sampled).copied().unwrap_or_default();
        let image_ptr = pointer_to(image, ptr, &mut new_types);
        let sampler_ptr = pointer_to(sampler, ptr, &mut new_types);
        kinds.insert(
            ptr,
            Combined {
                sampled,
                image,
                image_ptr,
                sampler_ptr,
            },
        );
    }

    // Variables: the combined one becomes the texture; a sampler variable joins it.
    // `halves`: combined pointer value (variable or parameter) → (its kind, the sampler half).
    let mut halves: BTreeMap<Word, (Combined, Word)> = BTreeMap::new();
    let mut globals = Vec::with_capacity(m.types_global_values.len() + 8);
    for mut i in std::mem::take(&mut m.types_global_values) {
        let after = i.result_id;
        let extra = (i.class.opcode == Op::Variable)
            .then(|| {
                let uniform = vec![Operand::StorageClass(StorageClass::UniformConstant)];
                split_value(&mut i, uniform, &kinds, &mut ids, &mut halves)
            })
            .flatten();
        globals.push(i);
        globals.extend(extra);
        for (_, t) in new_types.iter().filter(|(a, _)| Some(*a) == after) {
            globals.push(t.clone());
        }
    }
    m.types_global_values = globals;
    name_and_bind_halves(m, &halves);

    // Function parameters of combined type, and the function types that list them.
    let mut new_function_types = Vec::new();
    for f in &mut m.functions {
        let mut params = Vec::with_capacity(f.parameters.len());
        let mut changed = false;
        for mut p in std::mem::take(&mut f.parameters) {
            let extra = split_value(&mut p, Vec::new(), &kinds, &mut ids, &mut halves);
            changed |= extra.is_some();
            params.push(p);
            params.extend(extra);
        }
        if changed && let Some(def) = f.def.as_mut() {
            let ty = ids.fresh();
            let ret = def.result_type.unwrap_or_default();
            let mut operands = vec![Operand::IdRef(ret)];
            operands.extend(
                params
                    .iter()
                    .filter_map(|p| p.result_type.map(Operand::IdRef)),
            );
            new_function_types.push(Instruction::new(Op::TypeFunction, None, Some(ty), operands));
            if let Some(op) = def.operands.get_mut(1) {
                *op = Operand::IdRef(ty);
            }
        }
        f.parameters = params;
    }
    m.types_global_values.extend(new_function_types);

    // Loads of a combined value load both halves and join them; calls pass both halves.
    let uses_whole: BTreeSet<Op> = [Op::Load, Op::FunctionCall, Op::Name, Op::Decorate].into();
    for f in &mut m.functions {
        for b in &mut f.blocks {
            let mut out = Vec::with_capacity(b.instructions.len());
            for mut i in std::mem::take(&mut b.instructions) {
                match i.class.opcode {
                    Op::Load => {
                        let from = id(i.operands.first());
                        if let (Some((k, s)), Some(from), Some(r)) = (
                            from.and_then(|p| halves.get(&p).copied()),
                            from,
                            i.result_id,
                        ) {
                            let (ti, si) = (ids.fresh(), ids.fresh());
                            out.push(Instruction::new(
                                Op::Load,
                                Some(k.image),
                                Some(ti),
                                vec![Operand::IdRef(from)],
                            ));
                            out.push(Instruction::new(
                                Op::Load,
                                Some(sampler),
                                Some(si),
                                vec![Operand::IdRef(s)],
                            ));
                            out.push(Instruction::new(
                                Op::SampledImage,
                                Some(k.sampled),
                                Some(r),
                                vec![Operand::IdRef(ti), Operand::IdRef(si)],
                            ));
                            continue;
                        }
                    }
                    Op::FunctionCall => {
                        let mut operands = Vec::with_capacity(i.operands.len() + 2);
                        for o in i.operands.drain(..) {
                            let half = id(Some(&o)).and_then(|a| halves.get(&a)).map(|(_, s)| *s);
                            operands.push(o);
                            if let Some(s) = half {
                                operands.push(Operand::IdRef(s));
                            }
                        }
                        i.operands = operands;
                    }
                    op => {
                        if let Some(used) = i
                            .operands
                            .iter()
                            .filter_map(|o| id(Some(o)))
                            .find(|o| halves.contains_key(o))
                            && !uses_whole.contains(&op)
                        {
                            return Err(format!(
                                "the combined image-sampler %{used} is used by Op{op:?}, which cannot be split"
                            ));
                        }
                    }
                }
                out.push(i);
            }
            b.instructions = out;
        }
    }
    // An entry point's interface (all its globals, from SPIR-V 1.4) lists both halves.
    for e in &mut m.entry_points {
        let mut operands = Vec::with_capacity(e.operands.len() + 2);
        for (n, o) in e.operands.drain(..).enumerate() {
            // Operands: execution model, function, name, then the interface.
            let half = (n > 2)
                .then(|| id(Some(&o)).and_then(|v| halves.get(&v)).map(|(_, s)| *s))
                .flatten();
            operands.push(o);
            if let Some(s) = half {
                operands.push(Operand::IdRef(s));
            }
        }
        e.operands = operands;
    }
    if ids.0 == Word::MAX {
        return Err("the module's id bound leaves no room for the split's new ids".into());
    }
    if let Some(h) = m.header.as_mut() {
        h.bound = ids.0;
    }
    Ok(())
}

/// A variable or parameter of combined type becomes its texture half; returns its sampler half
/// (the same instruction with `operands`, of the sampler pointer type), recorded in `halves`.
fn split_value(
    value: &mut Instruction,
    operands: Vec<Operand>,
    kinds: &BTreeMap<Word, Combined>,
    ids: &mut Ids,
    halves: &mut BTreeMap<Word, (Combined, Word)>,
) -> Option<Instruction> {
    let kind = kinds.get(&value.result_type?).copied()?;
    let whole = value.result_id?;
    value.result_type = Some(kind.image_ptr);
    let sampler = ids.fresh();
    halves.insert(whole, (kind, sampler));
    Some(Instruction::new(
        value.class.opcode,
        Some(kind.sampler_ptr),
        Some(sampler),
        operands,
    ))
}

/// The texture half keeps the combined variable's name with `_texture`, its set and binding;
/// the sampler half is `NAME_sampler` in the same set, at a binding clear of every other.
fn name_and_bind_halves(m: &mut Module, halves: &BTreeMap<Word, (Combined, Word)>) {
    // The sampler half of the variable an `op` instruction (OpName, OpDecorate) is about.
    let half = |i: &Instruction, op: Op| {
        (i.class.opcode == op)
            .then(|| {
                id(i.operands.first())
                    .and_then(|v| halves.get(&v))
                    .map(|(_, s)| *s)
            })
            .flatten()
    };
    let mut names = Vec::new();
    for i in &mut m.debug_names {
        let Some(s) = half(i, Op::Name) else { continue };
        if let Some(Operand::LiteralString(n)) = i.operands.get_mut(1) {
            names.push(Instruction::new(
                Op::Name,
                None,
                None,
                vec![
                    Operand::IdRef(s),
                    Operand::LiteralString(format!("{n}_sampler")),
                ],
            ));
            n.push_str("_texture");
        }
    }
    m.debug_names.extend(names);
    let mut decorations = Vec::new();
    for i in &m.annotations {
        let Some(s) = half(i, Op::Decorate) else {
            continue;
        };
        let value = match (i.operands.get(1), i.operands.get(2)) {
            (Some(Operand::Decoration(d @ Decoration::DescriptorSet)), Some(v)) => (*d, v.clone()),
            (
                Some(Operand::Decoration(d @ Decoration::Binding)),
                Some(Operand::LiteralBit32(b)),
            ) => (
                *d,
                Operand::LiteralBit32(b.saturating_add(SPLIT_SAMPLER_BINDING)),
            ),
            _ => continue,
        };
        decorations.push(Instruction::new(
            Op::Decorate,
            None,
            None,
            vec![Operand::IdRef(s), Operand::Decoration(value.0), value.1],
        ));
    }
    m.annotations.extend(decorations);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The wasm32 build has only effectc's own checks: each SPIR-V input the fuzzer found (the
    /// validator refuses them all first in a native build) is still refused by them alone.
    #[test]
    fn own_checks_refuse_every_fuzz_finding_without_the_validator() {
        let bad = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/bad");
        let mut cases: Vec<_> = std::fs::read_dir(&bad)
            .into_iter()
            .flatten()
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.to_string_lossy().contains("fuzz_spirv_"))
            .collect();
        cases.sort();
        assert!(cases.len() >= 10, "the fuzz cases in {}", bad.display());
        for case in cases {
            let expect = std::fs::read_to_string(case.join("expect")).unwrap_or_default();
            let stage = if expect.contains(".ron:3") {
                "vert"
            } else {
                "frag"
            };
            let bytes = std::fs::read(case.join(format!("shader.{stage}.spv"))).unwrap_or_default();
            let refused = words(&bytes).and_then(|w| checked(&w).map(|_| ()));
            assert!(
                refused.is_err(),
                "{} passes effectc's own checks",
                case.display()
            );
        }
    }
}
