//! Sampler states as WebGPU samples them: a bundle's [`SamplerState`] with GL's rules applied
//! where WebGPU differs (no mipmap filter means the base level only: a level-of-detail clamp of
//! 0). The runtime makes wgpu samplers from it, the web export WebGPU descriptors, effectc-build
//! generated `wgpu::SamplerDescriptor` constants.
//!
//! Consumes [`SamplerState`]s; produces [`Sampling`]s.

use crate::effect::{CompareFunction, MagFilter, MinFilter, SamplerState, WrapMode};

/// How one sampler samples, in WebGPU's terms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sampling {
    /// Wrap along s, t and r (u, v, w).
    pub wrap: [WrapMode; 3],
    pub mag_linear: bool,
    pub min_linear: bool,
    pub mipmap_linear: bool,
    pub lod_min: f32,
    pub lod_max: f32,
    pub compare: Option<CompareFunction>,
    /// 1 to 16.
    pub anisotropy: u16,
}

/// The sampling a sampler state asks for.
pub fn sampling(s: &SamplerState) -> Sampling {
    let (min, mip, lod_max) = match s.min {
        // Without a mipmap filter GL samples the base level only.
        MinFilter::Nearest => (false, false, 0.0),
        MinFilter::Linear => (true, false, 0.0),
        MinFilter::NearestMipmapNearest => (false, false, s.lod.max),
        MinFilter::LinearMipmapNearest => (true, false, s.lod.max),
        MinFilter::NearestMipmapLinear => (false, true, s.lod.max),
        // The shader's probes are trilinear lookups at explicit levels.
        MinFilter::LinearMipmapLinear | MinFilter::Ewa { .. } => (true, true, s.lod.max),
    };
    Sampling {
        wrap: [s.wrap.s, s.wrap.t, s.wrap.r],
        mag_linear: s.mag == MagFilter::Linear,
        min_linear: min,
        mipmap_linear: mip,
        lod_min: s.lod.min.min(lod_max),
        lod_max,
        compare: s.compare,
        anisotropy: s.anisotropy.clamp(1, 16) as u16,
    }
}
