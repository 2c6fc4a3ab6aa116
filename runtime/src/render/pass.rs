//! The render pass: each draw's uniforms filled from the frame state, the draws recorded in
//! order into a target's attachments, and the frame copied out and read back (with the pass's
//! GPU time where the adapter has timestamps).
//!
//! Consumes [`Attachments`], [`Draw`]s and the per-frame [`uniforms::Frame`]; produces a
//! [`Frame`].

use std::sync::Arc;

use super::draw::Draw;
use super::target::{Attachments, ColorFormat};
use crate::Gpu;
use crate::error::{Error, Result};
use crate::frame::{Frame, Pixels};
use crate::uniforms::{self, draw_state};

/// Renders the draws in order into the attachments, cleared to `clear` (linear RGBA), and
/// reads the frame back.
///
/// # Errors
/// A draw's pipeline was built for another target, wgpu reported an error, the device was
/// lost, or the readback timed out.
pub fn render(
    gpu: &Gpu,
    attachments: &Attachments,
    clear: [f64; 4],
    draws: &mut [Draw],
    frame_state: &uniforms::Frame,
) -> Result<Frame> {
    let target = attachments.target;
    upload_uniforms(gpu, draws, frame_state);
    let frame = gpu.scoped("(frame)", "the frame", || {
        let views = &attachments.views;
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("effectc frame"),
            });
        // Draws that switch the frame's sRGB encoding (GL_FRAMEBUFFER_SRGB per draw) go
        // through the other view of the same texture, each run of them a pass of its own;
        // the last pass resolves (an MSAA frame) with the frame's own view.
        let runs = runs(draws, target.srgb);
        let count = runs.len();
        for (i, (encodes, run)) in runs.into_iter().enumerate() {
            let (first, last) = (i == 0, i + 1 == count);
            let timestamps = attachments
                .timestamps
                .as_ref()
                .filter(|_| first || last)
                .map(|t| wgpu::RenderPassTimestampWrites {
                    query_set: &t.queries,
                    beginning_of_pass_write_index: first.then_some(0),
                    end_of_pass_write_index: last.then_some(1),
                });
            let (color, resolve) = views.colour(&target, encodes);
            let mut pass = begin(
                &mut encoder,
                "effectc frame",
                (color, resolve.filter(|_| last)),
                &views.depth,
                (first.then_some(clear), last),
                timestamps,
            );
            record(&mut pass, &draws[run]);
        }
        let source = attachments.resolve.as_ref().unwrap_or(&attachments.color);
        encoder.copy_texture_to_buffer(
            source.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &attachments.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(attachments.padded_row),
                    rows_per_image: Some(target.height),
                },
            },
            wgpu::Extent3d {
                width: target.width,
                height: target.height,
                depth_or_array_layers: 1,
            },
        );
        if let Some(t) = &attachments.timestamps {
            encoder.resolve_query_set(&t.queries, 0..2, &t.resolve, 0);
            encoder.copy_buffer_to_buffer(&t.resolve, 0, &t.readback, 0, 16);
        }
        gpu.queue.submit([encoder.finish()]);
    });
    // A pipeline built for another target shows up here as a validation error.
    frame?;
    read_back(gpu, attachments)
}

/// Fills each draw's uniforms from the frame state ([`draw_state`]) and queues their upload,
/// which the next submission sees.
pub(crate) fn upload_uniforms(gpu: &Gpu, draws: &mut [Draw], frame_state: &uniforms::Frame) {
    for d in draws.iter_mut() {
        let state = draw_state(
            frame_state,
            &d.pipeline.effect.bundle,
            d.model_to_world,
            d.material,
        );
        d.uniforms.fill_semantics(&state);
        if let Some(buf) = &d.uniform_buffer {
            gpu.queue.write_buffer(buf, 0, d.uniforms.bytes());
        }
    }
}

/// The draws in runs of one encoding (their ranges), the whole frame one run when no effect
/// switches it; at least one run, so that an empty frame is cleared. A frame's last run has
/// its own encoding (`frame`), so that an MSAA frame resolves as the frame is viewed: when the
/// last draws switch it, an empty run follows them.
fn runs(draws: &[Draw], frame: bool) -> Vec<(bool, std::ops::Range<usize>)> {
    let mut runs: Vec<(bool, std::ops::Range<usize>)> = Vec::new();
    for (i, d) in draws.iter().enumerate() {
        match runs.last_mut() {
            Some((encodes, range)) if *encodes == d.pipeline.encodes => range.end = i + 1,
            _ => runs.push((d.pipeline.encodes, i..i + 1)),
        }
    }
    if runs.last().is_none_or(|(encodes, _)| *encodes != frame) {
        runs.push((frame, draws.len()..draws.len()));
    }
    runs
}

/// A render pass into `color` (resolved into the second view, for MSAA) and `depth`. With
/// `Some(clear)` both are cleared first (colour to `clear`, linear RGBA; depth to 1), else
/// what an earlier pass drew is kept; the depth is kept for a later pass unless `last`.
fn begin<'e>(
    encoder: &'e mut wgpu::CommandEncoder,
    label: &str,
    (color, resolve): (&wgpu::TextureView, Option<&wgpu::TextureView>),
    depth: &wgpu::TextureView,
    (clear, last): (Option<[f64; 4]>, bool),
    timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
) -> wgpu::RenderPass<'e> {
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some(label),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view: color,
            depth_slice: None,
            resolve_target: resolve,
            ops: wgpu::Operations {
                load: match clear {
                    Some(c) => wgpu::LoadOp::Clear(wgpu::Color {
                        r: c[0],
                        g: c[1],
                        b: c[2],
                        a: c[3],
                    }),
                    None => wgpu::LoadOp::Load,
                },
                store: wgpu::StoreOp::Store,
            },
        })],
        depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
            view: depth,
            depth_ops: Some(wgpu::Operations {
                load: match clear {
                    Some(_) => wgpu::LoadOp::Clear(1.0),
                    None => wgpu::LoadOp::Load,
                },
                store: if last {
                    wgpu::StoreOp::Discard
                } else {
                    wgpu::StoreOp::Store
                },
            }),
            stencil_ops: None,
        }),
        timestamp_writes: timestamps,
        occlusion_query_set: None,
        multiview_mask: None,
    })
}

/// Records the draws, in order, into a render pass. State the previous draw already set (its
/// pipeline, its mesh's buffers) is not set again: a scene of many objects of one effect and
/// one mesh binds only what differs, as a hand-written loop would.
fn record(pass: &mut wgpu::RenderPass<'_>, draws: &[Draw]) {
    let mut previous: Option<&Draw> = None;
    for d in draws.iter() {
        let same_pipeline = previous.is_some_and(|p| Arc::ptr_eq(&p.pipeline, &d.pipeline));
        let same_mesh = previous.is_some_and(|p| Arc::ptr_eq(&p.mesh, &d.mesh));
        if !same_pipeline {
            pass.set_pipeline(&d.pipeline.pipeline);
        }
        for (g, group) in (0u32..).zip(&d.groups) {
            pass.set_bind_group(g, group, &[]);
        }
        // The vertex buffers follow the pipeline's inputs and the mesh's streams.
        if !(same_pipeline && same_mesh) {
            if d.pipeline.packed {
                if let Some(buf) = &d.mesh.packed {
                    pass.set_vertex_buffer(0, buf.slice(..));
                }
            } else {
                for (slot, semantic) in d.pipeline.inputs.iter().enumerate() {
                    if let Some(buf) = d.mesh.streams.get(semantic) {
                        pass.set_vertex_buffer(slot as u32, buf.slice(..));
                    }
                }
            }
        }
        if !same_mesh {
            pass.set_index_buffer(d.mesh.index.slice(..), wgpu::IndexFormat::Uint32);
        }
        pass.draw_indexed(0..d.mesh.index_count, 0, 0..1);
        previous = Some(d);
    }
}

/// Renders the draws into one colour view (a face of a rendered texture) with a depth buffer of
/// its size, cleared to `clear`; nothing is read back.
///
/// # Errors
/// wgpu reported an error, or the device was lost.
pub fn render_into(
    gpu: &Gpu,
    color: &wgpu::TextureView,
    depth: &wgpu::TextureView,
    clear: [f64; 4],
    draws: &mut [Draw],
    frame_state: &uniforms::Frame,
) -> Result<()> {
    upload_uniforms(gpu, draws, frame_state);
    gpu.scoped("(rendered texture)", "a rendered texture", || {
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("effectc rendered texture"),
            });
        {
            let mut pass = begin(
                &mut encoder,
                "effectc rendered texture",
                (color, None),
                depth,
                (Some(clear), true),
                None,
            );
            record(&mut pass, draws);
        }
        gpu.queue.submit([encoder.finish()]);
    })
}

fn read_back(gpu: &Gpu, a: &Attachments) -> Result<Frame> {
    let slice = a.readback.slice(..);
    let (tx, rx) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |r| {
        let _ = tx.send(r);
    });
    let (ttx, trx) = std::sync::mpsc::channel();
    if let Some(t) = &a.timestamps {
        t.readback
            .slice(..)
            .map_async(wgpu::MapMode::Read, move |r| {
                let _ = ttx.send(r);
            });
    }
    gpu.wait("reading the frame back")?;
    let gpu_ms = a.timestamps.as_ref().and_then(|t| {
        trx.recv_timeout(crate::gpu::GPU_TIMEOUT).ok()?.ok()?;
        let ms = {
            let view = t.readback.slice(..).get_mapped_range().ok()?;
            let at =
                |i: usize| u64::from_le_bytes(view[i * 8..i * 8 + 8].try_into().unwrap_or([0; 8]));
            at(1).saturating_sub(at(0)) as f64 * f64::from(t.period_ns) / 1e6
        };
        t.readback.unmap();
        Some(ms)
    });
    match rx.recv_timeout(crate::gpu::GPU_TIMEOUT) {
        Ok(Ok(())) => {}
        Ok(Err(e)) => {
            return Err(Error::DeviceLost {
                message: format!("mapping the readback buffer failed: {e}"),
            });
        }
        Err(_) => {
            return Err(Error::Timeout {
                doing: "mapping the readback buffer".into(),
                seconds: crate::gpu::GPU_TIMEOUT.as_secs(),
            });
        }
    }
    let t = a.target;
    let row_bytes = match t.format {
        ColorFormat::Rgba8 => t.width as usize * 4,
        ColorFormat::Float32 => t.width as usize * 16,
    };
    let pixels = {
        let view = slice.get_mapped_range().map_err(|e| Error::DeviceLost {
            message: format!("the readback buffer is not readable: {e}"),
        })?;
        let mut bytes = Vec::with_capacity(row_bytes * t.height as usize);
        for row in view.chunks(a.padded_row as usize).take(t.height as usize) {
            bytes.extend_from_slice(&row[..row_bytes]);
        }
        match t.format {
            ColorFormat::Rgba8 => Pixels::Rgba8(bytes),
            ColorFormat::Float32 => Pixels::Rgba32F(
                bytes
                    .chunks_exact(4)
                    .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
                    .collect(),
            ),
        }
    };
    a.readback.unmap();
    Ok(Frame {
        width: t.width,
        height: t.height,
        pixels,
        srgb: t.srgb,
        gpu_ms,
    })
}
