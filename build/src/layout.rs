//! A bundle's std140 uniform block as the fields of a `#[repr(C)]` Rust struct: each member
//! typed by its GLSL type (`vec3` → `[f32; 3]`, `mat3` → three 16-byte columns, `bool` → `u32`),
//! arrays whose stride is wider than their element as arrays of padded element structs, and
//! explicit `[u8; N]` padding wherever std140 leaves a gap, so the struct has no padding of its
//! own (bytemuck's `Pod` checks that) and every offset is the bundle's.
//!
//! Consumes a [`UniformBlock`]; produces [`Field`]s in offset order.

use effectc_compiler::bundle::{UniformBlock, UniformMember};

/// A Rust type mirroring a GLSL value, and its size.
#[derive(Clone, Debug, PartialEq)]
pub struct Value {
    pub rust: String,
    pub size: u32,
    /// The scalar of each component (`f32`, `i32`, `u32`), for literals.
    pub scalar: &'static str,
    /// Components: 1, a vector's N, or a matrix's columns × column words.
    pub shape: Shape,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    Scalar,
    Vector(u32),
    /// Columns, rows, and the words per column as stored (rows, or 4 where std140 pads).
    Matrix {
        columns: u32,
        rows: u32,
        stored: u32,
    },
    /// Bytes with no GLSL type effectc-build knows.
    Opaque,
}

/// One field of the struct, in offset order.
#[derive(Clone, Debug)]
pub enum Field<'a> {
    Member {
        member: &'a UniformMember,
        /// The field's Rust type: the value, an array of values, or an array of padded elements.
        rust: String,
        size: u32,
        value: Value,
        /// An array whose stride exceeds its element: the element struct's padding bytes.
        element_pad: Option<u32>,
    },
    Pad {
        offset: u32,
        bytes: u32,
    },
}

/// The Rust value type of a GLSL type name, where effectc-build knows it.
pub fn value(ty: &str) -> Option<Value> {
    let scalar = |s: &str| -> Option<&'static str> {
        Some(match s {
            "" => "f32",
            "i" => "i32",
            "u" | "b" => "u32",
            _ => return None,
        })
    };
    let n = |c: u8| -> Option<u32> {
        match c {
            b'2'..=b'4' => Some(u32::from(c - b'0')),
            _ => None,
        }
    };
    let (rust, size, scalar_ty, shape) = match ty {
        "float" => ("f32".to_string(), 4, "f32", Shape::Scalar),
        "int" => ("i32".to_string(), 4, "i32", Shape::Scalar),
        "uint" | "bool" => ("u32".to_string(), 4, "u32", Shape::Scalar),
        _ => {
            if let Some(pos) = ty.find("vec")
                && ty.len() == pos + 4
            {
                let s = scalar(&ty[..pos])?;
                let k = n(ty.as_bytes()[pos + 3])?;
                (format!("[{s}; {k}]"), 4 * k, s, Shape::Vector(k))
            } else if let Some(dims) = ty.strip_prefix("mat") {
                let (columns, rows) = match dims.as_bytes() {
                    [c] => (n(*c)?, n(*c)?),
                    [c, b'x', r] => (n(*c)?, n(*r)?),
                    _ => return None,
                };
                // std140 and WGSL's uniform layout align a column to 16 bytes, except WGSL's
                // two-row columns (8): GLSL's std140 has none (naga rejects them).
                let stored = if rows == 2 { 2 } else { 4 };
                (
                    format!("[[f32; {stored}]; {columns}]"),
                    4 * stored * columns,
                    "f32",
                    Shape::Matrix {
                        columns,
                        rows,
                        stored,
                    },
                )
            } else {
                return None;
            }
        }
    };
    Some(Value {
        rust,
        size,
        scalar: scalar_ty,
        shape,
    })
}

/// The struct's fields, in offset order, padding included, covering exactly `block.size` bytes.
///
/// # Errors
/// Members that overlap, or one that runs past the block's end: no `#[repr(C)]` struct can
/// hold them (the message says which).
pub fn fields(block: &UniformBlock) -> Result<Vec<Field<'_>>, String> {
    let mut members: Vec<&UniformMember> = block.members.iter().collect();
    members.sort_by_key(|m| m.offset);
    let mut out = Vec::new();
    let mut cursor = 0u32;
    for (i, m) in members.iter().enumerate() {
        if m.offset < cursor {
            return Err(format!(
                "uniform `{}` at byte {} overlaps the member before it, which ends at byte {cursor}",
                m.name, m.offset
            ));
        }
        if m.offset > cursor {
            out.push(Field::Pad {
                offset: cursor,
                bytes: m.offset - cursor,
            });
        }
        let room = members
            .get(i + 1)
            .map_or(block.size, |next| next.offset)
            .saturating_sub(m.offset);
        let field = member_field(m, room);
        let Field::Member { size, .. } = &field else {
            continue;
        };
        if *size > room {
            return Err(format!(
                "uniform `{}` ({} bytes at byte {}) runs past the next member or the block's end",
                m.name, size, m.offset
            ));
        }
        cursor = m.offset + size;
        out.push(field);
    }
    if cursor < block.size {
        out.push(Field::Pad {
            offset: cursor,
            bytes: block.size - cursor,
        });
    }
    Ok(out)
}

/// A member as a field: typed where its type is known and fits the room before the next
/// member, else its bytes.
fn member_field(m: &UniformMember, room: u32) -> Field<'_> {
    let opaque = |size: u32| Field::Member {
        member: m,
        rust: format!("[u8; {size}]"),
        size,
        value: Value {
            rust: format!("[u8; {size}]"),
            size,
            scalar: "u8",
            shape: Shape::Opaque,
        },
        element_pad: None,
    };
    let Some(v) = value(&m.ty) else {
        return opaque(m.size);
    };
    match m.array {
        None if v.size <= room => Field::Member {
            member: m,
            rust: v.rust.clone(),
            size: v.size,
            value: v,
            element_pad: None,
        },
        Some(a) if a.stride >= v.size && a.stride % 4 == 0 && a.count > 0 => {
            let pad = a.stride - v.size;
            Field::Member {
                member: m,
                rust: String::new(), // named by the generator (the element struct's name)
                size: a.stride * a.count,
                value: v,
                element_pad: (pad > 0).then_some(pad),
            }
        }
        _ => opaque(m.size),
    }
}
