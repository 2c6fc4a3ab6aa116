//! What one draw binds: a [`Mesh`] uploaded as one vertex buffer per attribute ([`GpuMesh`]),
//! and an object's pipeline, mesh, texture units and uniform buffer tied together in bind
//! groups ([`Draw`]), checked against what the effect reads.
//!
//! Consumes a [`Pipeline`], a [`Mesh`], [`Units`] and [`Uniforms`]; produces a [`Draw`].

use std::collections::HashMap;
use std::sync::Arc;

use effectc_compiler::bundle::TextureBinding;
use effectc_compiler::effect::AttributeSemantic;

use super::pipeline::Pipeline;
use super::samplers::Samplers;
use crate::Gpu;
use crate::effect::Effect;
use crate::error::{Error, Result};
use crate::mesh::{MAX_VERTEX_BUFFERS, Mesh, interleaved, last_vertex_provokes, vertex_streams};
use crate::uniforms::Uniforms;
use crate::units::Units;

/// A mesh on the GPU: one buffer of four floats per vertex per attribute, and for a pipeline
/// with more inputs than WebGPU has vertex buffers, its inputs interleaved in one buffer.
pub struct GpuMesh {
    pub(super) streams: HashMap<AttributeSemantic, wgpu::Buffer>,
    pub(super) packed: Option<wgpu::Buffer>,
    pub(super) index: wgpu::Buffer,
    pub(super) index_count: u32,
}

impl GpuMesh {
    /// Uploads a mesh, computing normals and tangents it lacks.
    ///
    /// # Errors
    /// The mesh is inconsistent ([`Mesh::validate`]: an index past its vertices, attributes of
    /// other lengths), or wgpu rejected a buffer (out of memory).
    pub fn upload(gpu: &Gpu, mesh: &Mesh, label: &str) -> Result<GpuMesh> {
        GpuMesh::upload_for(gpu, mesh, None, label)
    }

    /// As [`GpuMesh::upload`], with the streams `packed` names also interleaved in one buffer
    /// (a pipeline with more inputs than WebGPU has vertex buffers reads them from it).
    ///
    /// # Errors
    /// As [`GpuMesh::upload`]; also a stream of `packed` that the mesh lacks.
    pub fn upload_for(
        gpu: &Gpu,
        mesh: &Mesh,
        packed: Option<&[AttributeSemantic]>,
        label: &str,
    ) -> Result<GpuMesh> {
        use wgpu::util::DeviceExt as _;
        let (streams, mut indices) = vertex_streams(mesh)?;
        let packed = match packed {
            Some(order) => Some(interleaved(&streams, order).map_err(|missing| {
                Error::Invalid {
                    message: format!(
                        "the mesh of `{label}` has no {missing:?} stream (generate texture coordinates with `texgen`)"
                    ),
                }
            })?),
            None => None,
        };
        last_vertex_provokes(&mut indices);
        gpu.scoped(label, "the mesh buffers", || {
            let streams = streams
                .into_iter()
                .map(|(semantic, data)| {
                    let buffer = gpu
                        .device
                        .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                            label: Some(label),
                            contents: bytemuck::cast_slice(&data),
                            usage: wgpu::BufferUsages::VERTEX,
                        });
                    (semantic, buffer)
                })
                .collect();
            let index = gpu
                .device
                .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                    label: Some(label),
                    contents: bytemuck::cast_slice(&indices),
                    usage: wgpu::BufferUsages::INDEX,
                });
            let packed = packed.map(|data| {
                gpu.device
                    .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                        label: Some(label),
                        contents: bytemuck::cast_slice(&data),
                        usage: wgpu::BufferUsages::VERTEX,
                    })
            });
            GpuMesh {
                streams,
                packed,
                index,
                index_count: indices.len() as u32,
            }
        })
    }
}

/// One object ready to draw: pipeline, mesh, bound units and its uniform buffer.
pub struct Draw {
    pub label: String,
    pub(super) pipeline: Arc<Pipeline>,
    pub(super) mesh: Arc<GpuMesh>,
    pub(super) uniform_buffer: Option<wgpu::Buffer>,
    /// The bind groups, by group number.
    pub(super) groups: Vec<wgpu::BindGroup>,
    pub uniforms: Uniforms,
    pub model_to_world: glam::Mat4,
    /// The object's material (GL's `gl_FrontMaterial`).
    pub material: crate::uniforms::Material,
}

impl Draw {
    /// Binds the units' textures and samplers to the pipeline's effect.
    ///
    /// # Errors
    /// A unit the effect samples has nothing bound or a texture of the wrong kind, the mesh
    /// lacks an attribute the effect reads, or wgpu rejected a bind group.
    pub fn new(
        gpu: &Gpu,
        samplers: &Samplers,
        label: &str,
        pipeline: Arc<Pipeline>,
        mesh: Arc<GpuMesh>,
        units: &Units,
        uniforms: Uniforms,
    ) -> Result<Draw> {
        let effect = pipeline.effect.clone();
        let b = &effect.bundle;
        let name = b.name.as_str();
        for (semantic, input) in pipeline.inputs.iter().zip(&b.vertex_inputs) {
            if !mesh.streams.contains_key(semantic) {
                return Err(Error::VertexInput {
                    effect: name.into(),
                    input: input.name.clone(),
                    message: format!(
                        "reads {semantic:?}, which the mesh does not have (generate texture coordinates with `texgen`)"
                    ),
                });
            }
        }
        if pipeline.packed && mesh.packed.is_none() {
            return Err(Error::Invalid {
                message: format!(
                    "effect `{name}` has {} vertex inputs, more than WebGPU's {MAX_VERTEX_BUFFERS} vertex buffers: upload its mesh with GpuMesh::upload_for(…, Some(&pipeline.inputs), …), which interleaves them",
                    pipeline.inputs.len()
                ),
            });
        }
        let bound = units.resolve(name, &b.textures)?;
        let sampler_list: Vec<Arc<wgpu::Sampler>> = b
            .textures
            .iter()
            .map(|t: &TextureBinding| samplers.get(gpu, &t.sampler_state))
            .collect();
        gpu.scoped(name, "the bind groups", || {
            let uniform_buffer = b.uniform_block.as_ref().map(|u| {
                gpu.device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some(label),
                    size: u64::from(u.size.max(16)),
                    usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                    mapped_at_creation: false,
                })
            });
            // (group, entry) for every slot, as the pipeline's layouts list them.
            let mut entries: Vec<(u32, wgpu::BindGroupEntry)> = Vec::new();
            if let (Some(u), Some(buf)) = (&b.uniform_block, &uniform_buffer) {
                entries.push((
                    u.slot.group,
                    wgpu::BindGroupEntry {
                        binding: u.slot.binding,
                        resource: buf.as_entire_binding(),
                    },
                ));
            }
            for ((t, tex), sampler) in b.textures.iter().zip(&bound).zip(&sampler_list) {
                entries.push((
                    t.texture.group,
                    wgpu::BindGroupEntry {
                        binding: t.texture.binding,
                        resource: wgpu::BindingResource::TextureView(&tex.view),
                    },
                ));
                entries.push((
                    t.sampler.group,
                    wgpu::BindGroupEntry {
                        binding: t.sampler.binding,
                        resource: wgpu::BindingResource::Sampler(sampler),
                    },
                ));
            }
            let groups: Vec<wgpu::BindGroup> = pipeline
                .layouts
                .iter()
                .enumerate()
                .map(|(g, layout)| {
                    let group: Vec<wgpu::BindGroupEntry> = entries
                        .iter()
                        .filter(|(eg, _)| *eg as usize == g)
                        .map(|(_, e)| e.clone())
                        .collect();
                    gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
                        label: Some(label),
                        layout,
                        entries: &group,
                    })
                })
                .collect();
            Draw {
                label: label.into(),
                pipeline: pipeline.clone(),
                mesh: mesh.clone(),
                uniform_buffer,
                groups,
                uniforms,
                model_to_world: glam::Mat4::IDENTITY,
                material: Default::default(),
            }
        })
    }

    pub fn effect(&self) -> &Effect {
        &self.pipeline.effect
    }
}
