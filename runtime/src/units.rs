//! Texture units, the OpenGL way: a table from unit number to texture, filled as
//! `glActiveTexture(GL_TEXTURE0 + unit); glBindTexture(target, tex)` filled GL's, and read
//! when a draw is bound: each sampler uniform of the effect reads the unit the effect file
//! gave it. The sampler state lives in the effect (as a GL sampler object bound to the unit
//! would), so units hold textures only.
//!
//! Consumes [`Texture`]s; produces, per draw, the texture of each of the effect's units, or
//! the error that names the effect, unit and uniform.

#[cfg(feature = "gpu")]
use std::collections::BTreeMap;
#[cfg(feature = "gpu")]
use std::sync::Arc;

use effectc_compiler::bundle::TextureBinding;
use effectc_compiler::effect::TextureKind;

use crate::error::{Error, Result};
#[cfg(feature = "gpu")]
use crate::texture::Texture;

/// Texture units 0..MAX_UNITS, as GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS bounds them; 16 is what
/// WebGPU guarantees per shader stage.
pub const MAX_UNITS: u32 = 16;

/// The unit table.
#[cfg(feature = "gpu")]
#[derive(Clone, Default)]
pub struct Units {
    bound: BTreeMap<u32, Arc<Texture>>,
}

fn kind_name(k: TextureKind) -> &'static str {
    match k {
        TextureKind::Tex2D => "2D",
        TextureKind::Cube => "cube",
        TextureKind::Tex2DArray => "2D array",
        TextureKind::Depth2D => "2D depth",
        TextureKind::DepthCube => "cube depth",
        TextureKind::Depth2DArray => "2D array depth",
    }
}

#[cfg(feature = "gpu")]
impl Units {
    pub fn new() -> Units {
        Units::default()
    }

    /// Binds `texture` to `unit` (glActiveTexture + glBindTexture), replacing what was there.
    ///
    /// # Errors
    /// `unit` is not below [`MAX_UNITS`].
    pub fn bind(&mut self, unit: u32, texture: Arc<Texture>) -> Result<()> {
        if unit >= MAX_UNITS {
            return Err(Error::UnitOutOfRange {
                unit,
                max: MAX_UNITS,
            });
        }
        self.bound.insert(unit, texture);
        Ok(())
    }

    /// Unbinds `unit` (glBindTexture(target, 0)).
    pub fn unbind(&mut self, unit: u32) {
        self.bound.remove(&unit);
    }

    pub fn get(&self, unit: u32) -> Option<&Arc<Texture>> {
        self.bound.get(&unit)
    }

    /// Units with something bound, in order.
    pub fn bound_units(&self) -> impl Iterator<Item = u32> + '_ {
        self.bound.keys().copied()
    }

    /// The texture on each of the effect's units, in the order of `bindings`.
    ///
    /// # Errors
    /// A unit the effect samples has nothing bound, or a texture of the other kind (a 2D
    /// texture on a cube unit).
    pub fn resolve(&self, effect: &str, bindings: &[TextureBinding]) -> Result<Vec<Arc<Texture>>> {
        bindings
            .iter()
            .map(|b| {
                let t = self.bound.get(&b.unit).ok_or_else(|| unbound(effect, b))?;
                check_kind(effect, b, t.kind)?;
                Ok(t.clone())
            })
            .collect()
    }

    /// Checks that every bound unit is one the effect has: binding to a unit nothing samples
    /// is almost always a wrong unit number.
    ///
    /// # Errors
    /// A bound unit the effect does not have.
    pub fn check_all_used(&self, effect: &str, bindings: &[TextureBinding]) -> Result<()> {
        check_declared(effect, self.bound.keys().copied(), bindings)
    }
}

/// The error for one of the effect's units with nothing bound to it.
pub fn unbound(effect: &str, b: &TextureBinding) -> Error {
    Error::UnboundUnit {
        effect: effect.into(),
        unit: b.unit,
        uniform: b.uniform.clone(),
    }
}

/// Checks one of the effect's units against the kind of texture bound to it, as a draw is
/// bound; the web export checks its plans the same way.
///
/// # Errors
/// A texture of the other kind (a 2D texture on a cube unit).
pub fn check_kind(effect: &str, b: &TextureBinding, kind: TextureKind) -> Result<()> {
    if kind != b.kind {
        return Err(Error::WrongTextureKind {
            effect: effect.into(),
            unit: b.unit,
            uniform: b.uniform.clone(),
            expected: kind_name(b.kind).into(),
            found: kind_name(kind).into(),
        });
    }
    Ok(())
}

/// Checks that every bound unit is one the effect has: binding to a unit nothing samples is
/// almost always a wrong unit number.
///
/// # Errors
/// A bound unit the effect does not have.
pub fn check_declared(
    effect: &str,
    bound: impl IntoIterator<Item = u32>,
    bindings: &[TextureBinding],
) -> Result<()> {
    for unit in bound {
        if !bindings.iter().any(|b| b.unit == unit) {
            let available: Vec<String> = bindings
                .iter()
                .map(|b| format!("{} `{}`", b.unit, b.uniform))
                .collect();
            return Err(Error::NoSuchUnit {
                effect: effect.into(),
                unit,
                available: if available.is_empty() {
                    "none".into()
                } else {
                    available.join(", ")
                },
            });
        }
    }
    Ok(())
}
