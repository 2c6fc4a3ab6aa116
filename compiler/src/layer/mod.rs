//! The effect layer on naga's IR: what every stage is read for and changed in after its
//! frontend, whatever its language (GLSL legalized, WGSL, SPIR-V).
//!
//! - [`entry`]: the stage's entry point chosen in a module that holds several;
//! - [`facts`]: a stage's textures, samplers, uniform buffers and entry-point inputs and outputs,
//!   read from the module and its validation info;
//! - [`bind`]: a non-GLSL stage's textures and samplers matched to the effect's units (by the
//!   names the effect gives, or `NAME_texture`/`NAME_sampler`) and moved onto the binding model;
//! - [`legalized`]: a legalized GLSL stage described from its module in the user's names, for
//!   the same effect rules;
//! - [`features`]: the effect's features as the stage's `override` constants, the branches they
//!   turn off dropped;
//! - [`interpolation`]: varyings interpolated without perspective correction (the accuracy
//!   ladder's affine rung), on the IR;
//! - [`ewa`]: a texture's implicit-derivative lookups filtered by an elliptical weighted
//!   average, an injected function.

pub mod bind;
pub mod entry;
pub mod ewa;
pub mod facts;
pub mod features;
pub mod interpolation;
pub mod legalized;
