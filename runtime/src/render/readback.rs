//! A texture read back from the GPU: every level of every layer, as [`Texels`] (RGBA8 sRGB, or
//! 16-bit depth for depth textures, as [`Texture::upload`] takes them), so that a rendered
//! texture can travel where the GPU that drew it cannot (`effectc web`'s draw plans).
//!
//! Consumes a [`Texture`]; produces [`Texels`].

use crate::Gpu;
use crate::error::{Error, Result};
use crate::texture::{Level, Texels, Texture};

/// Reads every level of every layer of `texture` back.
///
/// # Errors
/// The copy or the mapping failed, or the texture's format is neither RGBA8 sRGB nor a depth
/// format the runtime makes.
pub fn texels(gpu: &Gpu, texture: &Texture) -> Result<Texels> {
    let format = texture.texture.format();
    let (texel_bytes, aspect) = match format {
        wgpu::TextureFormat::Rgba8UnormSrgb | wgpu::TextureFormat::Rgba8Unorm => {
            (4, wgpu::TextureAspect::All)
        }
        wgpu::TextureFormat::Depth32Float => (4, wgpu::TextureAspect::DepthOnly),
        wgpu::TextureFormat::Depth16Unorm => (2, wgpu::TextureAspect::DepthOnly),
        other => {
            return Err(Error::Invalid {
                message: format!("a {other:?} texture cannot be read back"),
            });
        }
    };
    let layers = texture.texture.depth_or_array_layers();
    let levels = texture.texture.mip_level_count();
    let mut copies = Vec::new();
    let mut encoder = gpu
        .device
        .create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("texture readback"),
        });
    for layer in 0..layers {
        for level in 0..levels {
            let width = (texture.width >> level).max(1);
            let height = (texture.height >> level).max(1);
            let row = (width * texel_bytes).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT)
                * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
            let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("texture readback"),
                size: u64::from(row) * u64::from(height),
                usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
                mapped_at_creation: false,
            });
            encoder.copy_texture_to_buffer(
                wgpu::TexelCopyTextureInfo {
                    texture: &texture.texture,
                    mip_level: level,
                    origin: wgpu::Origin3d {
                        x: 0,
                        y: 0,
                        z: layer,
                    },
                    aspect,
                },
                wgpu::TexelCopyBufferInfo {
                    buffer: &buffer,
                    layout: wgpu::TexelCopyBufferLayout {
                        offset: 0,
                        bytes_per_row: Some(row),
                        rows_per_image: Some(height),
                    },
                },
                wgpu::Extent3d {
                    width,
                    height,
                    depth_or_array_layers: 1,
                },
            );
            copies.push((layer, width, height, row, buffer));
        }
    }
    gpu.queue.submit([encoder.finish()]);
    for (.., buffer) in &copies {
        buffer.slice(..).map_async(wgpu::MapMode::Read, |_| {});
    }
    gpu.wait("reading a texture back")?;
    let mut out: Vec<Vec<Level>> = vec![Vec::new(); layers as usize];
    for (layer, width, height, row, buffer) in copies {
        let view = buffer
            .slice(..)
            .get_mapped_range()
            .map_err(|e| Error::DeviceLost {
                message: format!("a texture readback buffer is not readable: {e}"),
            })?;
        let mut rgba = Vec::new();
        for r in view.chunks(row as usize).take(height as usize) {
            let r = &r[..(width * texel_bytes) as usize];
            if format == wgpu::TextureFormat::Depth32Float {
                // 16-bit depth, as the runtime uploads depth textures (and WebGPU lets the CPU
                // write): the nearest of 65536 steps, a quantum of 1.5e-5 against shadow biases
                // of 1e-3 and more.
                for d in r.chunks_exact(4) {
                    let d = f32::from_le_bytes([d[0], d[1], d[2], d[3]]).clamp(0.0, 1.0);
                    rgba.extend_from_slice(&((d * 65535.0).round() as u16).to_le_bytes());
                }
            } else {
                rgba.extend_from_slice(r);
            }
        }
        drop(view);
        if let Some(l) = out.get_mut(layer as usize) {
            l.push(Level {
                width,
                height,
                rgba,
            });
        }
    }
    Ok(Texels {
        kind: texture.kind,
        layers: out,
        srgb: format == wgpu::TextureFormat::Rgba8UnormSrgb,
    })
}
