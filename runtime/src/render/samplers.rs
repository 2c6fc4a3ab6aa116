//! Samplers: a bundle's sampler states (wrap, filters, anisotropy, LOD clamp, shadow compare) made
//! into wgpu samplers, each distinct state once, with GL's rules where WebGPU differs (no mipmap
//! filter means the base level only).
//!
//! Consumes [`SamplerState`]s; produces shared `wgpu::Sampler`s.

use std::collections::HashMap;
use std::sync::{Arc, Mutex};

use effectc_compiler::effect::{CompareFunction, MagFilter, MinFilter, SamplerState, WrapMode};

use crate::Gpu;

/// Samplers made from sampler states, each made once.
#[derive(Default)]
pub struct Samplers {
    cache: Mutex<HashMap<[u32; 9], Arc<wgpu::Sampler>>>,
}

impl Samplers {
    /// The sampler for a sampler state, from the cache when an equal state was seen before.
    pub fn get(&self, gpu: &Gpu, s: &SamplerState) -> Arc<wgpu::Sampler> {
        let wrap = |w: WrapMode| w as u32;
        let key = [
            wrap(s.wrap.s),
            wrap(s.wrap.t),
            wrap(s.wrap.r),
            s.mag as u32,
            s.min as u32,
            s.anisotropy,
            s.lod.min.to_bits(),
            s.lod.max.to_bits(),
            s.compare.map_or(0, |c| c as u32 + 1),
        ];
        let Ok(mut cache) = self.cache.lock() else {
            return Arc::new(create_sampler(gpu, s));
        };
        cache
            .entry(key)
            .or_insert_with(|| Arc::new(create_sampler(gpu, s)))
            .clone()
    }

    pub fn len(&self) -> usize {
        self.cache.lock().map_or(0, |c| c.len())
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

fn create_sampler(gpu: &Gpu, s: &SamplerState) -> wgpu::Sampler {
    gpu.device.create_sampler(&sampler_descriptor(s))
}

/// The wgpu sampler for a sampler state, with GL's rules where WebGPU differs.
pub fn sampler_descriptor(s: &SamplerState) -> wgpu::SamplerDescriptor<'static> {
    let address = |w: WrapMode| match w {
        WrapMode::Repeat => wgpu::AddressMode::Repeat,
        WrapMode::MirroredRepeat => wgpu::AddressMode::MirrorRepeat,
        WrapMode::ClampToEdge => wgpu::AddressMode::ClampToEdge,
    };
    let filter = |linear: bool| {
        if linear {
            wgpu::FilterMode::Linear
        } else {
            wgpu::FilterMode::Nearest
        }
    };
    let (min, mip, lod_max) = match s.min {
        // Without a mipmap filter GL samples the base level only.
        MinFilter::Nearest => (false, false, 0.0),
        MinFilter::Linear => (true, false, 0.0),
        MinFilter::NearestMipmapNearest => (false, false, s.lod.max),
        MinFilter::LinearMipmapNearest => (true, false, s.lod.max),
        MinFilter::NearestMipmapLinear => (false, true, s.lod.max),
        MinFilter::LinearMipmapLinear => (true, true, s.lod.max),
    };
    wgpu::SamplerDescriptor {
        label: None,
        address_mode_u: address(s.wrap.s),
        address_mode_v: address(s.wrap.t),
        address_mode_w: address(s.wrap.r),
        mag_filter: filter(s.mag == MagFilter::Linear),
        min_filter: filter(min),
        mipmap_filter: if mip {
            wgpu::MipmapFilterMode::Linear
        } else {
            wgpu::MipmapFilterMode::Nearest
        },
        lod_min_clamp: s.lod.min.min(lod_max),
        lod_max_clamp: lod_max,
        compare: s.compare.map(compare),
        anisotropy_clamp: s.anisotropy.clamp(1, 16) as u16,
        border_color: None,
    }
}

/// The wgpu form of a depth or shadow-sampler comparison.
pub(super) fn compare(c: CompareFunction) -> wgpu::CompareFunction {
    match c {
        CompareFunction::Never => wgpu::CompareFunction::Never,
        CompareFunction::Less => wgpu::CompareFunction::Less,
        CompareFunction::Equal => wgpu::CompareFunction::Equal,
        CompareFunction::LessEqual => wgpu::CompareFunction::LessEqual,
        CompareFunction::Greater => wgpu::CompareFunction::Greater,
        CompareFunction::NotEqual => wgpu::CompareFunction::NotEqual,
        CompareFunction::GreaterEqual => wgpu::CompareFunction::GreaterEqual,
        CompareFunction::Always => wgpu::CompareFunction::Always,
    }
}
