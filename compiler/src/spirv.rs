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
    instructions_fit(&words).map_err(invalid)?;
    let mut module = rspirv::dr::load_words(&words).map_err(|e| invalid(e.to_string()))?;
    calls_resolve(&module).map_err(invalid)?;
    types_fit(&module).map_err(invalid)?;
    let index = Index::of(&module);
    coordinates_are_values(&module, &index).map_err(invalid)?;
    composite_indices_fit(&module, &index).map_err(invalid)?;
    operands_are_numbers(&module, &index).map_err(invalid)?;
    // Last before the split, which numbers its new ids from the bound up.
    ids_within_bound(&module).map_err(invalid)?;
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

/// Every instruction's word count is at least 1 and ends within the module. rspirv 0.12's
/// decoder trusts the count: one that runs past the end makes it index out of its slice (a
/// panic; found by the `spirv_effect` fuzz target, `tests/bad/fuzz_spirv_word_count`).
fn instructions_fit(words: &[u32]) -> Result<(), String> {
    let mut at = 5;
    while let Some(&first) = words.get(at) {
        let count = (first >> 16) as usize;
        if count == 0 {
            return Err(format!(
                "the instruction at word {at} has a word count of 0"
            ));
        }
        if at + count > words.len() {
            return Err(format!(
                "the instruction at word {at} is {count} words long, past the module's end at word {}",
                words.len()
            ));
        }
        at += count;
    }
    Ok(())
}

/// Every id the module defines or names is below its header's bound, as SPIR-V requires. The
/// split numbers its new ids from the bound up, so an id past it in the user's module would
/// name one of them: a sample whose coordinate was such an id read the split's sampler there,
/// and naga 30's frontend reached `unreachable!` (`front/spv/image.rs:79`; found by the
/// `spirv_effect` fuzz target, `tests/bad/fuzz_spirv_id_past_bound`).
fn ids_within_bound(module: &Module) -> Result<(), String> {
    let Some(bound) = module.header.as_ref().map(|h| h.bound) else {
        return Err("the module has no header".into());
    };
    for i in module.all_inst_iter() {
        let named = i.operands.iter().filter_map(|o| match o {
            Operand::IdRef(id) | Operand::IdScope(id) | Operand::IdMemorySemantics(id) => Some(*id),
            _ => None,
        });
        let ids = i.result_id.into_iter().chain(i.result_type).chain(named);
        if let Some(id) = ids.into_iter().find(|&id| id >= bound) {
            return Err(format!(
                "`Op{:?}` names %{id}, past the module's id bound {bound}",
                i.class.opcode
            ));
        }
    }
    Ok(())
}

/// Every image instruction's coordinate is a scalar or a vector: naga 30's frontend reaches
/// `unreachable!` on any other (`front/spv/image.rs:79`, a pointer coordinate; found by the
/// `spirv_effect` fuzz target, `tests/bad/fuzz_spirv_pointer_coordinate`). An integer coordinate
/// needs the 32-bit integer vector of the image's size declared: naga looks it up and `expect`s
/// it (`front/spv/image.rs:93`; it declares only the float one itself;
/// `tests/bad/fuzz_spirv_integer_coordinate`).
fn coordinates_are_values(module: &Module, index: &Index) -> Result<(), String> {
    let Index { defs, type_of } = index;
    // The 32-bit integer vectors declared: (size, signedness).
    let int_vectors: BTreeSet<(u32, u32)> = module
        .types_global_values
        .iter()
        .filter(|v| v.class.opcode == Op::TypeVector)
        .filter_map(|v| {
            let c = defs.get(&id(v.operands.first())?)?;
            (c.class.opcode == Op::TypeInt && literal(c, 0) == Some(32))
                .then_some((literal(v, 1)?, literal(c, 1)?))
        })
        .collect();
    let samples = |op: Op| {
        matches!(
            op,
            Op::ImageSampleImplicitLod
                | Op::ImageSampleExplicitLod
                | Op::ImageSampleDrefImplicitLod
                | Op::ImageSampleDrefExplicitLod
                | Op::ImageSampleProjImplicitLod
                | Op::ImageSampleProjExplicitLod
                | Op::ImageSampleProjDrefImplicitLod
                | Op::ImageSampleProjDrefExplicitLod
                | Op::ImageFetch
                | Op::ImageGather
                | Op::ImageDrefGather
                | Op::ImageRead
                | Op::ImageWrite
                | Op::ImageQueryLod
        )
    };
    for i in body(module).filter(|i| samples(i.class.opcode)) {
        // The coordinate follows the (sampled) image in each of them.
        let Some(coordinate) = id(i.operands.get(1)) else {
            continue;
        };
        let Some(ty) = type_of.get(&coordinate) else {
            continue;
        };
        if !matches!(
            ty.class.opcode,
            Op::TypeFloat | Op::TypeInt | Op::TypeVector
        ) {
            return Err(format!(
                "an {:?} takes %{coordinate} as its coordinate, which is no scalar or vector",
                i.class.opcode
            ));
        }
        // An integer coordinate's signedness, and the image's coordinate size.
        let component = match ty.class.opcode {
            Op::TypeVector => id(ty.operands.first()).and_then(|c| defs.get(&c).copied()),
            _ => Some(*ty),
        };
        let Some(signed) = component
            .filter(|c| c.class.opcode == Op::TypeInt)
            .and_then(|c| literal(c, 1))
        else {
            continue;
        };
        let mut image = id(i.operands.first()).and_then(|im| type_of.get(&im).copied());
        if let Some(sampled) = image.filter(|t| t.class.opcode == Op::TypeSampledImage) {
            image = id(sampled.operands.first()).and_then(|t| defs.get(&t).copied());
        }
        let size = match image.and_then(|t| t.operands.get(1)) {
            Some(Operand::Dim(rspirv::spirv::Dim::Dim2D)) => 2,
            Some(Operand::Dim(rspirv::spirv::Dim::Dim3D | rspirv::spirv::Dim::DimCube)) => 3,
            _ => continue,
        };
        if !int_vectors.contains(&(size, signed)) {
            return Err(format!(
                "an {:?} takes the integer coordinate %{coordinate}, but the module declares no {}vec{size}",
                i.class.opcode,
                if signed == 1 { "i" } else { "u" }
            ));
        }
    }
    Ok(())
}

/// Every `OpCompositeExtract` and `OpCompositeInsert` index is within the composite it walks
/// (a vector's or matrix's size, a struct's members, an array's constant length): naga 30's
/// frontend indexes its component list with the literal unchecked (`front/spv/mod.rs:1406`, a
/// panic; found by the `spirv_effect` fuzz target, `tests/bad/fuzz_spirv_composite_index`).
fn composite_indices_fit(module: &Module, index: &Index) -> Result<(), String> {
    let Index { defs, type_of } = index;
    for i in body(module) {
        // The composite's type, and where the literal indices start.
        let (mut ty, first) = match i.class.opcode {
            Op::CompositeExtract => (
                id(i.operands.first()).and_then(|c| type_of.get(&c).copied()),
                1,
            ),
            Op::CompositeInsert => (i.result_type.and_then(|t| defs.get(&t).copied()), 2),
            _ => continue,
        };
        for o in i.operands.iter().skip(first) {
            let (Operand::LiteralBit32(index), Some(t)) = (o, ty) else {
                break;
            };
            let (count, child) = match t.class.opcode {
                Op::TypeVector | Op::TypeMatrix => (literal(t, 1), id(t.operands.first())),
                Op::TypeStruct => (
                    u32::try_from(t.operands.len()).ok(),
                    id(t.operands.get(*index as usize)),
                ),
                Op::TypeArray => {
                    let length = id(t.operands.get(1)).and_then(|c| defs.get(&c));
                    let length = length.filter(|c| c.class.opcode == Op::Constant);
                    (length.and_then(|c| literal(c, 0)), id(t.operands.first()))
                }
                _ => break,
            };
            if let Some(count) = count
                && *index >= count
            {
                return Err(format!(
                    "`Op{:?}` takes index {index} into %{}, which has only {count}",
                    i.class.opcode,
                    t.result_id.unwrap_or_default()
                ));
            }
            ty = child.and_then(|c| defs.get(&c).copied());
        }
    }
    Ok(())
}

/// The operands and result of every arithmetic, comparison, bitwise, logical and conversion
/// instruction are numbers or booleans (scalars or vectors): naga 30's frontend `unwrap`s the
/// scalar kind of their types (`front/spv/mod.rs:1148`, a panic on a pointer; found by the
/// `spirv_effect` fuzz target, `tests/bad/fuzz_spirv_pointer_operand`).
fn operands_are_numbers(module: &Module, index: &Index) -> Result<(), String> {
    let Index { defs, type_of } = index;
    let number = |t: &Instruction| match t.class.opcode {
        Op::TypeInt | Op::TypeFloat | Op::TypeBool => true,
        Op::TypeVector => id(t.operands.first())
            .and_then(|c| defs.get(&c))
            .is_some_and(|c| matches!(c.class.opcode, Op::TypeInt | Op::TypeFloat | Op::TypeBool)),
        _ => false,
    };
    for i in body(module).filter(|i| numeric_op(i.class.opcode)) {
        let result = i.result_type.and_then(|t| defs.get(&t).copied());
        let operands = i.operands.iter().filter_map(|o| match o {
            Operand::IdRef(v) => Some((*v, type_of.get(v).copied())),
            _ => None,
        });
        let result = (i.result_id.unwrap_or_default(), result);
        if let Some((v, _)) = std::iter::once(result)
            .chain(operands)
            .find(|(_, t)| t.is_some_and(|t| !number(t)))
        {
            return Err(format!(
                "`Op{:?}` takes or gives %{v}, which is no number, boolean or vector of them",
                i.class.opcode
            ));
        }
    }
    Ok(())
}

/// The instructions whose operands and result are all scalars or vectors of numbers or booleans.
fn numeric_op(op: Op) -> bool {
    use Op::*;
    matches!(
        op,
        SNegate
            | FNegate
            | IAdd
            | FAdd
            | ISub
            | FSub
            | IMul
            | FMul
            | UDiv
            | SDiv
            | FDiv
            | UMod
            | SRem
            | SMod
            | FRem
            | FMod
            | VectorTimesScalar
            | Dot
            | IEqual
            | INotEqual
            | UGreaterThan
            | SGreaterThan
            | UGreaterThanEqual
            | SGreaterThanEqual
            | ULessThan
            | SLessThan
            | ULessThanEqual
            | SLessThanEqual
            | FOrdEqual
            | FUnordEqual
            | FOrdNotEqual
            | FUnordNotEqual
            | FOrdLessThan
            | FUnordLessThan
            | FOrdGreaterThan
            | FUnordGreaterThan
            | FOrdLessThanEqual
            | FUnordLessThanEqual
            | FOrdGreaterThanEqual
            | FUnordGreaterThanEqual
            | ShiftRightLogical
            | ShiftRightArithmetic
            | ShiftLeftLogical
            | BitwiseOr
            | BitwiseXor
            | BitwiseAnd
            | Not
            | LogicalEqual
            | LogicalNotEqual
            | LogicalOr
            | LogicalAnd
            | LogicalNot
            | IsNan
            | IsInf
            | Any
            | All
            | ConvertFToU
            | ConvertFToS
            | ConvertSToF
            | ConvertUToF
            | UConvert
            | SConvert
            | FConvert
    )
}

/// Types and constants by id, and every value's type: what the checks before naga look up.
struct Index<'m> {
    defs: BTreeMap<Word, &'m Instruction>,
    type_of: BTreeMap<Word, &'m Instruction>,
}

impl<'m> Index<'m> {
    fn of(module: &'m Module) -> Index<'m> {
        let defs: BTreeMap<Word, &Instruction> = module
            .types_global_values
            .iter()
            .filter_map(|i| Some((i.result_id?, i)))
            .collect();
        let values = module
            .types_global_values
            .iter()
            .chain(module.functions.iter().flat_map(|f| &f.parameters))
            .chain(body(module));
        let type_of = values
            .filter_map(|i| Some((i.result_id?, *defs.get(&i.result_type?)?)))
            .collect();
        Index { defs, type_of }
    }
}

/// Every instruction in the module's function bodies.
fn body(module: &Module) -> impl Iterator<Item = &Instruction> + Clone {
    module
        .functions
        .iter()
        .flat_map(|f| f.blocks.iter().flat_map(|b| &b.instructions))
}

/// A literal word operand.
fn literal(i: &Instruction, at: usize) -> Option<u32> {
    match i.operands.get(at) {
        Some(Operand::LiteralBit32(v)) => Some(*v),
        _ => None,
    }
}

/// Every function call and entry point names a function the module defines. naga 30's frontend
/// unwraps its lookup of a call's target (`front/spv/mod.rs:1826`, a panic; found by the
/// `spirv_effect` fuzz target, `tests/bad/fuzz_spirv_call_undefined`).
fn calls_resolve(module: &Module) -> Result<(), String> {
    let defined: BTreeSet<Word> = module
        .functions
        .iter()
        .filter_map(|f| f.def.as_ref()?.result_id)
        .collect();
    let undefined = |target: Option<Word>| target.filter(|t| !defined.contains(t));
    for e in &module.entry_points {
        if let Some(t) = undefined(id(e.operands.get(1))) {
            return Err(format!(
                "an entry point names %{t}, which is no function of the module"
            ));
        }
    }
    for i in module
        .functions
        .iter()
        .flat_map(|f| &f.blocks)
        .flat_map(|b| &b.instructions)
        .filter(|i| i.class.opcode == Op::FunctionCall)
    {
        if let Some(t) = undefined(id(i.operands.first())) {
            return Err(format!(
                "a function call names %{t}, which is no function of the module"
            ));
        }
    }
    Ok(())
}

/// Every type is one naga's layouter can lay out: scalars 8 to 64 bits wide, nothing larger
/// than 4 GiB. naga 30's frontend unwraps the layouter's result when it meets a struct
/// (`front/spv/mod.rs:2528`, a panic; found by the `spirv_effect` fuzz target,
/// `tests/bad/fuzz_spirv_type_too_large` and `fuzz_spirv_scalar_width`). The sizes
/// here are upper bounds (each element, member and column counted at twice its size, which
/// covers any alignment padding).
fn types_fit(module: &Module) -> Result<(), String> {
    let mut size: BTreeMap<Word, u64> = BTreeMap::new();
    let mut constant: BTreeMap<Word, u64> = BTreeMap::new();
    let of = |size: &BTreeMap<Word, u64>, op: Option<&Operand>| {
        id(op).and_then(|i| size.get(&i).copied()).unwrap_or(8)
    };
    for i in &module.types_global_values {
        let Some(result) = i.result_id else { continue };
        let bound = match i.class.opcode {
            Op::Constant => {
                if let Some(v) = literal(i, 0) {
                    constant.insert(result, u64::from(v));
                }
                continue;
            }
            Op::TypeVector | Op::TypeMatrix => {
                let count = literal(i, 1).map_or(4, u64::from);
                of(&size, i.operands.first())
                    .saturating_mul(2)
                    .saturating_mul(count)
            }
            Op::TypeArray => {
                let len = id(i.operands.get(1))
                    .and_then(|c| constant.get(&c).copied())
                    .unwrap_or(1);
                of(&size, i.operands.first())
                    .saturating_mul(2)
                    .saturating_mul(len)
            }
            Op::TypeRuntimeArray => of(&size, i.operands.first()).saturating_mul(2),
            Op::TypeInt | Op::TypeFloat => match literal(i, 0) {
                Some(w) if [8, 16, 32, 64].contains(&w) => u64::from(w / 8),
                Some(w) => return Err(format!("the scalar type %{result} is {w} bits wide")),
                None => 8,
            },
            Op::TypeStruct => i
                .operands
                .iter()
                .map(|m| of(&size, Some(m)).saturating_mul(2))
                .fold(0u64, u64::saturating_add),
            _ => 8,
        };
        if bound > u64::from(u32::MAX) {
            return Err(format!(
                "the type %{result} takes more than 4 GiB, more than naga lays out"
            ));
        }
        size.insert(result, bound);
    }
    Ok(())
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
