//! The binding model every stage is compiled to, whatever its language: where the shared
//! uniform block and each unit's texture and sampler are bound, what the block is called, how a
//! uniform is stored in it (std140, packing of types WebGPU cannot store) and how many locations
//! a stage input or output takes.
//!
//! The GLSL legalizer writes declarations at these slots; the effect layer moves a WGSL or
//! SPIR-V stage's resources onto them; reflection and the runtime read them back from the bundle.

use std::collections::BTreeMap;

/// Bind group of the shared uniform block.
pub const UNIFORM_GROUP: u32 = 0;
/// Binding of the shared uniform block.
pub const UNIFORM_BINDING: u32 = 0;
/// Bind group of the textures and samplers.
pub const TEXTURE_GROUP: u32 = 1;
/// Name of the shared uniform block.
pub const BLOCK_NAME: &str = "EffectUniforms";

/// The shared block's member for a uniform: `Material.diffuse` (a member of an instance-named
/// block) becomes `Material_diffuse`.
pub fn block_member(name: &str) -> String {
    name.replace('.', "_")
}

/// Binding of unit `u`'s texture; its sampler is the next binding.
pub fn texture_binding(unit: u32) -> u32 {
    2 * unit
}
pub fn sampler_binding(unit: u32) -> u32 {
    2 * unit + 1
}

/// How a uniform is stored in the block when its GLSL type cannot be stored as is.
#[derive(Clone, Debug, PartialEq)]
pub enum Packing {
    /// `bool`/`bvecN` stored as `uint`/`uvecN`.
    Bool(u32),
    /// Scalar or vec2 array elements padded to 16 bytes: stored type and swizzle.
    Padded(&'static str, &'static str),
    /// An array of `bool`/`bvecN`: `uvec4` (or `uvec3`) elements, read as `bool`s of that width.
    BoolArray(u32),
}

/// How a uniform of GLSL type `ty` (an array of `array` elements, if one) is packed, if at all.
pub fn packing(ty: &str, array: Option<u32>) -> Option<Packing> {
    let bool_width = match ty {
        "bool" => Some(1),
        "bvec2" => Some(2),
        "bvec3" => Some(3),
        "bvec4" => Some(4),
        _ => None,
    };
    if let Some(n) = bool_width {
        return Some(if array.is_some() {
            Packing::BoolArray(n)
        } else {
            Packing::Bool(n)
        });
    }
    array?;
    match ty {
        "float" => Some(Packing::Padded("vec4", "x")),
        "int" => Some(Packing::Padded("ivec4", "x")),
        "uint" => Some(Packing::Padded("uvec4", "x")),
        "vec2" => Some(Packing::Padded("vec4", "xy")),
        "ivec2" => Some(Packing::Padded("ivec4", "xy")),
        "uvec2" => Some(Packing::Padded("uvec4", "xy")),
        _ => None,
    }
}

/// The storage twin of a struct the block cannot hold as declared ([`crate::plan::Plan::twins`]).
pub fn twin_name(user_struct: &str) -> String {
    format!("effectc_std140_{user_struct}")
}

/// The structs of `needed` that need a storage twin ([`crate::plan::Plan::twins`]), with their
/// twins' names: those with a field WebGPU cannot store as declared, and those holding such a
/// struct, to any depth.
pub fn twins<'a>(
    needed: impl Iterator<Item = &'a String> + Clone,
    struct_fields: &BTreeMap<String, Vec<(String, Option<u32>)>>,
) -> BTreeMap<String, String> {
    let mut twins = BTreeMap::new();
    loop {
        let before = twins.len();
        for name in needed.clone() {
            let needs = struct_fields
                .get(name)
                .into_iter()
                .flatten()
                .any(|(ty, array)| packing(ty, *array).is_some() || twins.contains_key(ty));
            if needs && !twins.contains_key(name) {
                twins.insert(name.clone(), twin_name(name));
            }
        }
        if twins.len() == before {
            return twins;
        }
    }
}

/// The function that unpacks a storage twin into the user's struct.
pub fn unpack_name(user_struct: &str) -> String {
    format!("effectc_unpack_{user_struct}")
}

/// The type a uniform has inside the block.
pub fn stored_type(ty: &str, array: Option<u32>) -> String {
    match packing(ty, array) {
        Some(Packing::Bool(1)) => "uint".into(),
        Some(Packing::Bool(n)) => format!("uvec{n}"),
        Some(Packing::Padded(t, _)) => t.into(),
        Some(Packing::BoolArray(3)) => "uvec3".into(),
        Some(Packing::BoolArray(_)) => "uvec4".into(),
        None => ty.to_string(),
    }
}

/// std140 size and alignment of a type (with array length).
pub fn std140(
    ty: &str,
    array: Option<u32>,
    structs: &BTreeMap<String, Vec<(String, Option<u32>)>>,
    depth: usize,
) -> (u32, u32) {
    let round16 = |x: u32| x.div_ceil(16) * 16;
    let (size, align) = match ty {
        "float" | "int" | "uint" | "bool" => (4, 4),
        "vec2" | "ivec2" | "uvec2" | "bvec2" => (8, 8),
        "vec3" | "ivec3" | "uvec3" | "bvec3" => (12, 16),
        "vec4" | "ivec4" | "uvec4" | "bvec4" => (16, 16),
        _ => match matrix_columns(ty) {
            Some((cols, _)) => (cols * 16, 16),
            None => match structs.get(ty) {
                Some(fields) if depth < 8 => {
                    let mut offset: u32 = 0;
                    let mut max_align: u32 = 16;
                    for (fty, farray) in fields {
                        let (s, a) = std140(fty, *farray, structs, depth + 1);
                        offset = offset.div_ceil(a) * a + s;
                        max_align = max_align.max(a);
                    }
                    (offset.div_ceil(max_align) * max_align, max_align)
                }
                _ => (16, 16),
            },
        },
    };
    match array {
        Some(n) => (round16(size) * n, 16),
        None => (size, align),
    }
}

pub fn is_integer(ty: &str) -> bool {
    matches!(
        ty,
        "int" | "uint" | "ivec2" | "ivec3" | "ivec4" | "uvec2" | "uvec3" | "uvec4" | "bool"
    )
}

/// Number of columns (and their type) of a matrix type.
pub fn matrix_columns(ty: &str) -> Option<(u32, &'static str)> {
    Some(match ty {
        "mat2" | "mat2x2" => (2, "vec2"),
        "mat3" | "mat3x3" => (3, "vec3"),
        "mat4" | "mat4x4" => (4, "vec4"),
        "mat2x3" => (2, "vec3"),
        "mat2x4" => (2, "vec4"),
        "mat3x2" => (3, "vec2"),
        "mat3x4" => (3, "vec4"),
        "mat4x2" => (4, "vec2"),
        "mat4x3" => (4, "vec3"),
        _ => return None,
    })
}

/// Locations a varying of this type takes.
pub fn location_count(ty: &str, array: Option<u32>) -> u32 {
    matrix_columns(ty).map_or(1, |(c, _)| c) * array.unwrap_or(1)
}
