//! Samplers: a bundle's sampler states (wrap, filters, anisotropy, LOD clamp, shadow compare) made
//! into wgpu samplers, each distinct state once, with GL's rules where WebGPU differs (no mipmap
//! filter means the base level only).
//!
//! Consumes [`SamplerState`]s; produces shared `wgpu::Sampler`s.

use std::collections::HashMap;
use std::sync::{Arc, Mutex};

use effectc_compiler::effect::{CompareFunction, MinFilter, SamplerState, WrapMode};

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
            // An EWA texture's sampler is the trilinear one.
            match s.min {
                MinFilter::Nearest => 0,
                MinFilter::Linear => 1,
                MinFilter::NearestMipmapNearest => 2,
                MinFilter::LinearMipmapNearest => 3,
                MinFilter::NearestMipmapLinear => 4,
                MinFilter::LinearMipmapLinear | MinFilter::Ewa { .. } => 5,
            },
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

/// The wgpu sampler for a sampler state ([`sampling`](crate::sampling::sampling)).
pub fn sampler_descriptor(s: &SamplerState) -> wgpu::SamplerDescriptor<'static> {
    let s = crate::sampling::sampling(s);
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
    wgpu::SamplerDescriptor {
        label: None,
        address_mode_u: address(s.wrap[0]),
        address_mode_v: address(s.wrap[1]),
        address_mode_w: address(s.wrap[2]),
        mag_filter: filter(s.mag_linear),
        min_filter: filter(s.min_linear),
        mipmap_filter: if s.mipmap_linear {
            wgpu::MipmapFilterMode::Linear
        } else {
            wgpu::MipmapFilterMode::Nearest
        },
        lod_min_clamp: s.lod_min,
        lod_max_clamp: s.lod_max,
        compare: s.compare.map(compare),
        anisotropy_clamp: s.anisotropy,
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
