//! The checks a SPIR-V module passes before the split and naga's frontend read it. naga 30's
//! frontend trusts its input as a validated module: where an invalid one reaches a panic
//! there, a check here refuses it first (E0013), each named after what the fuzzers found.
//!
//! Consumes the module's words or rspirv's module; produces `Ok` or the reason it is refused.

use std::collections::{BTreeMap, BTreeSet};

use rspirv::dr::{Instruction, Module, Operand};
use rspirv::spirv::{Op, Word};

use super::id;

/// Every instruction's word count is at least 1 and ends within the module. rspirv 0.12's
/// decoder trusts the count: one that runs past the end makes it index out of its slice (a
/// panic; found by the `spirv_effect` fuzz target, `tests/bad/fuzz_spirv_word_count`).
pub(super) fn instructions_fit(words: &[u32]) -> Result<(), String> {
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
        if first & 0xffff == Op::SpecConstantOp as u32 {
            spec_constant_op_allowed(words.get(at + 3).copied())
                .map_err(|why| format!("the `OpSpecConstantOp` at word {at} {why}"))?;
        }
        at += count;
    }
    Ok(())
}

/// An `OpSpecConstantOp`'s opcode is one the specification allows there. rspirv 0.12 parses
/// the opcode's operands by its grammar and panics on kinds only other instructions have
/// (`OpConstant`'s literal, `OpSwitch`'s pairs; found by the `spirv_effect` fuzz target,
/// `tests/bad/fuzz_spirv_spec_constant_op`).
fn spec_constant_op_allowed(opcode: Option<u32>) -> Result<(), String> {
    use Op::*;
    const ALLOWED: &[Op] = &[
        // Shader
        SConvert,
        UConvert,
        FConvert,
        SNegate,
        Not,
        IAdd,
        ISub,
        IMul,
        UDiv,
        SDiv,
        UMod,
        SRem,
        SMod,
        ShiftRightLogical,
        ShiftRightArithmetic,
        ShiftLeftLogical,
        BitwiseOr,
        BitwiseXor,
        BitwiseAnd,
        VectorShuffle,
        CompositeExtract,
        CompositeInsert,
        LogicalOr,
        LogicalAnd,
        LogicalNot,
        LogicalEqual,
        LogicalNotEqual,
        Select,
        IEqual,
        INotEqual,
        ULessThan,
        SLessThan,
        UGreaterThan,
        SGreaterThan,
        ULessThanEqual,
        SLessThanEqual,
        UGreaterThanEqual,
        SGreaterThanEqual,
        QuantizeToF16,
        // Kernel
        ConvertFToS,
        ConvertSToF,
        ConvertFToU,
        ConvertUToF,
        ConvertPtrToU,
        ConvertUToPtr,
        GenericCastToPtr,
        PtrCastToGeneric,
        Bitcast,
        FNegate,
        FAdd,
        FSub,
        FMul,
        FDiv,
        FRem,
        FMod,
        AccessChain,
        InBoundsAccessChain,
        PtrAccessChain,
        InBoundsPtrAccessChain,
    ];
    match opcode {
        None => Err("has no opcode operand".into()),
        Some(n) if ALLOWED.iter().any(|&op| op as u32 == n) => Ok(()),
        Some(n) => Err(format!(
            "names opcode {n}, which is not allowed in a specialization constant"
        )),
    }
}

/// Every id the module defines or names is below its header's bound, as SPIR-V requires. The
/// split numbers its new ids from the bound up, so an id past it in the user's module would
/// name one of them: a sample whose coordinate was such an id read the split's sampler there,
/// and naga 30's frontend reached `unreachable!` (`front/spv/image.rs:79`; found by the
/// `spirv_effect` fuzz target, `tests/bad/fuzz_spirv_id_past_bound`).
pub(super) fn ids_within_bound(module: &Module) -> Result<(), String> {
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
pub(super) fn coordinates_are_values(module: &Module, index: &Index) -> Result<(), String> {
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
pub(super) fn composite_indices_fit(module: &Module, index: &Index) -> Result<(), String> {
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
pub(super) fn operands_are_numbers(module: &Module, index: &Index) -> Result<(), String> {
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
pub(super) struct Index<'m> {
    defs: BTreeMap<Word, &'m Instruction>,
    type_of: BTreeMap<Word, &'m Instruction>,
}

impl<'m> Index<'m> {
    pub(super) fn of(module: &'m Module) -> Index<'m> {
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
fn body(module: &Module) -> impl Iterator<Item = &Instruction> {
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
pub(super) fn calls_resolve(module: &Module) -> Result<(), String> {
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
    for i in body(module).filter(|i| i.class.opcode == Op::FunctionCall) {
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
pub(super) fn types_fit(module: &Module) -> Result<(), String> {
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
