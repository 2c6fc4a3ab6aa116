//! Scenes exported as static WebGPU pages (`effectc web SCENE.ron -o DIR`).
//!
//! The Rust side does all the resolving, exactly as [`Scene::load`](crate::Scene::load) does:
//! each effect variant compiled (features implied by bound units too), meshes built with their
//! texgen and seam fix, textures decoded with their mip chains, samplers made from the
//! bundles' sampler states, every draw's uniform bytes laid out by its bundle and filled for the
//! scene's camera. It writes the result as a *draw plan*: `plan.json` (the structure, in
//! WebGPU's JavaScript spelling), `data.bin` (vertex, index and uniform buffers and every
//! texture level), the WGSL under `shaders/`, and a page (`index.html`, `effectc-web.js`) whose
//! small module replays the plan with WebGPU. Dragging orbits the camera; the page then fills
//! again only the semantics that depend on the view (the members each draw lists under `view`).
//!
//! Built on the runtime's steps, never imported by them. Consumes a scene file; produces files.
//! `spell.rs` holds the WebGPU spelling of pipelines and samplers.

pub mod spell;

use std::collections::HashMap;
use std::path::Path;

use effectc_compiler::bundle::UniformMember;
use effectc_compiler::confine::{Access, Folder};
use effectc_compiler::effect::{LightField, TextureKind, UniformSemantic};
use glam::Mat3;
use serde_json::{Value, json};

use crate::effect::Effect;
use crate::error::{Error, Result};
use crate::scene::{Object, Rendered, SceneFile, TextureSource};
use crate::texture::Texels;
use crate::uniforms::Uniforms;

/// The page's script: loads `plan.json` and `data.bin` and replays them with WebGPU.
pub const SCRIPT: &str = include_str!("effectc-web.js");
/// The page: a canvas, the script, and a message where WebGPU is unavailable.
pub const PAGE: &str = include_str!("index.html");
/// The plan's format, which the script checks before replaying it.
pub const FORMAT: &str = "effectc-web 2";

/// What an export wrote and how large it is.
#[derive(Debug)]
pub struct Export {
    /// File name (relative to the output folder) → bytes, in a fixed order.
    pub files: Vec<(String, Vec<u8>)>,
    pub draws: usize,
    pub pipelines: usize,
    pub textures: usize,
    pub data_bytes: usize,
}

/// How to export: the folders the scene may read, and its rendered textures.
#[derive(Clone, Debug, Default)]
pub struct Options {
    /// Let the scene and its effects read files outside the scene's folder.
    pub allow_outside: bool,
    /// The scene's rendered textures (dynamic cube maps, views, shadow and light maps), drawn
    /// by the runtime and read back ([`render_passes`]): the page shows them as they are at time
    /// 0. Each depends on the scene's objects and lights, never on the camera, so they stay right
    /// while the page's camera orbits.
    pub rendered: Vec<(Rendered, Texels)>,
    /// World to the clip space of each light's shadow map (the `LightWorldToClip` semantics),
    /// from the same rendering; identity where a light has no shadow map.
    pub light_world_to_clip: [glam::Mat4; 2],
}

/// What [`render_passes`] drew: the rendered textures and the shadow maps' light views.
pub struct Passes {
    pub rendered: Vec<(Rendered, Texels)>,
    pub light_world_to_clip: [glam::Mat4; 2],
}

/// A scene's rendered textures as its first frame draws them, every one of them whether the
/// scene's camera sees it or not, read back for [`Options::rendered`]. `path` locates the
/// scene's relative files.
///
/// # Errors
/// The scene does not load or render.
#[cfg(feature = "gpu")]
pub fn render_passes(
    gpu: &crate::Gpu,
    file: &SceneFile,
    path: &Path,
    allow_outside: bool,
) -> Result<Passes> {
    let options = crate::scene::Options {
        allow_outside,
        ..Default::default()
    };
    let mut scene = crate::Scene::from_file(gpu, file.clone(), path, &options)?;
    scene.draw_every_pass();
    scene.render(gpu)?;
    Ok(Passes {
        rendered: scene.rendered_texels(gpu)?,
        light_world_to_clip: scene.frame_state().light_world_to_clip,
    })
}

/// Resolves the scene at `path` into a draw plan and the page that replays it.
///
/// # Errors
/// The scene does not load (as [`Scene::load`](crate::Scene::load) would fail), or it samples
/// a rendered texture (a pass), which pages do not replay yet.
pub fn export(path: &Path, options: &Options) -> Result<Export> {
    export_scene(SceneFile::read(path)?, path, options)
}

/// As [`export`], for a scene already read; `path` locates its relative files (in memory too:
/// the playground exports its scene from the files it holds, see
/// [`files::in_memory`](effectc_compiler::files::in_memory)).
///
/// # Errors
/// As [`export`].
pub fn export_scene(file: SceneFile, path: &Path, options: &Options) -> Result<Export> {
    let access = Access::allowing_outside(options.allow_outside);
    let folder = Folder::of_file(path, &access);
    let mut plan = Plan {
        folder: &folder,
        rendered: &options.rendered,
        access,
        data: Vec::new(),
        modules: Vec::new(),
        pipelines: Vec::new(),
        pipeline_keys: HashMap::new(),
        textures: Vec::new(),
        texture_keys: HashMap::new(),
        samplers: Vec::new(),
        meshes: HashMap::new(),
        interleaved: HashMap::new(),
        shader_files: Vec::new(),
        lights: file.lights.len(),
        samples: file.output.msaa,
        srgb: file.output.srgb,
    };
    let (width, height) = (file.output.width, file.output.height);
    let mut state = crate::scene::frame_state_of(&file, width, height);
    state.light_world_to_clip = options.light_world_to_clip;
    let mut draws = Vec::new();
    for o in crate::scene::objects_of(&file) {
        let d = plan.draw(&o, &state).map_err(|e| e.in_object(&o.name))?;
        draws.push(d);
    }
    let camera = &file.camera;
    let target = match camera.direction {
        Some(d) => {
            let p = glam::Vec3::from(camera.position);
            let d = glam::Vec3::from(d).normalize_or(glam::Vec3::NEG_Z);
            (p + d * 5.0).into()
        }
        None => camera.target,
    };
    let lights: Vec<Value> = file
        .lights
        .iter()
        .map(|l| json!({ "position": l.position, "color": l.color }))
        .collect();
    let c = file.clear;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let body = json!({
        "format": FORMAT,
        "scene": name,
        "description": file.description,
        "width": width,
        "height": height,
        "msaa": file.output.msaa,
        "colorFormat": spell::color_format(file.output.srgb),
        "clear": [c.0, c.1, c.2, c.3],
        "camera": {
            "position": camera.position,
            "target": target,
            "up": camera.up,
            "fovY": camera.fov_y,
            "near": camera.near,
            "far": camera.far,
        },
        "lights": lights,
        "modules": plan.modules,
        "pipelines": plan.pipelines,
        "textures": plan.textures,
        "samplers": plan.samplers,
        "draws": draws,
        "dataBytes": plan.data.len(),
    });
    let plan_json = serde_json::to_string_pretty(&body).map_err(|e| Error::Invalid {
        message: format!("the draw plan cannot be written as JSON: {e}"),
    })?;
    let (draws, pipelines, textures) = (draws.len(), plan.pipelines.len(), plan.textures.len());
    let data_bytes = plan.data.len();
    let mut files = vec![
        ("index.html".to_string(), PAGE.as_bytes().to_vec()),
        ("effectc-web.js".to_string(), SCRIPT.as_bytes().to_vec()),
        ("plan.json".to_string(), plan_json.into_bytes()),
        ("data.bin".to_string(), plan.data),
    ];
    files.extend(plan.shader_files);
    Ok(Export {
        files,
        draws,
        pipelines,
        textures,
        data_bytes,
    })
}

/// The plan as it is built: the binary data and the tables the draws index.
struct Plan<'a> {
    folder: &'a Folder,
    rendered: &'a [(Rendered, Texels)],
    access: Access,
    /// `data.bin`: every chunk 4-byte aligned (WebGPU's `writeBuffer` needs that).
    data: Vec<u8>,
    modules: Vec<Value>,
    pipelines: Vec<Value>,
    /// (effect path, features) → (pipeline index, its compiled effect).
    pipeline_keys: HashMap<(String, Vec<String>), (usize, std::sync::Arc<Effect>)>,
    textures: Vec<Value>,
    /// (source, mipmaps) → (texture index, kind).
    texture_keys: HashMap<(String, bool, bool), (usize, TextureKind)>,
    /// Distinct sampler descriptors.
    samplers: Vec<Value>,
    /// Mesh key → (vertex streams by semantic, index chunk, index count).
    meshes: HashMap<String, MeshChunks>,
    /// (mesh key, input order) → the interleaved streams' chunk, for pipelines with more
    /// inputs than WebGPU has vertex buffers.
    interleaved: HashMap<String, Value>,
    shader_files: Vec<(String, Vec<u8>)>,
    /// How many lights the scene has.
    lights: usize,
    /// Samples per pixel of the scene's frame.
    samples: u32,
    /// Whether the frame encodes as sRGB.
    srgb: bool,
}

#[derive(Clone)]
struct MeshChunks {
    streams: Vec<(effectc_compiler::effect::AttributeSemantic, Value)>,
    index: Value,
    count: usize,
}

impl Plan<'_> {
    /// Appends bytes to `data.bin`; gives the chunk as `{ offset, size }`.
    fn chunk(&mut self, bytes: &[u8]) -> Value {
        let offset = self.data.len();
        self.data.extend_from_slice(bytes);
        while !self.data.len().is_multiple_of(4) {
            self.data.push(0);
        }
        json!({ "offset": offset, "size": bytes.len() })
    }

    /// One object's draw, as `Loader::object` makes it.
    fn draw(&mut self, o: &Object, state: &crate::uniforms::Frame) -> Result<Value> {
        crate::scene::confine_object(self.folder, o)?;
        let features = o.variant_features(&self.folder.dir);
        let (pipeline, effect) = self.pipeline(&o.effect, &features)?;
        let b = &effect.bundle;
        let name = effect.name().to_string();

        // Texture units, checked as a draw's are.
        crate::units::check_declared(&name, o.textures.keys().copied(), &b.textures)?;
        let mut bindings = Vec::new();
        if let Some(u) = &b.uniform_block {
            bindings.push(
                json!({ "group": u.slot.group, "binding": u.slot.binding, "uniforms": true }),
            );
        }
        for t in &b.textures {
            let Some(source) = o.textures.get(&t.unit) else {
                return Err(crate::units::unbound(&name, t));
            };
            let (texture, kind) = self.texture(source, t.mipmaps, t.srgb)?;
            crate::units::check_kind(&name, t, kind)?;
            let sampler = spell::sampler(&t.sampler_state);
            let sampler = match self.samplers.iter().position(|s| *s == sampler) {
                Some(i) => i,
                None => {
                    self.samplers.push(sampler);
                    self.samplers.len() - 1
                }
            };
            bindings.push(json!({ "group": t.texture.group, "binding": t.texture.binding, "texture": texture }));
            bindings.push(json!({ "group": t.sampler.group, "binding": t.sampler.binding, "sampler": sampler }));
        }

        let model = o.model_at(0.0);
        let draw_state = crate::uniforms::draw_state(state, b, model, o.material);
        let mut uniforms = Uniforms::new(&name, b.uniform_block.as_ref());
        for (uniform, value) in &o.uniforms {
            uniforms.set(uniform, value)?;
        }
        uniforms.fill_semantics(&draw_state);
        let uniform_chunk = match &b.uniform_block {
            Some(u) => {
                let mut bytes = uniforms.bytes().to_vec();
                bytes.resize((u.size.max(16)) as usize, 0);
                self.chunk(&bytes)
            }
            None => Value::Null,
        };
        let view_members: Vec<Value> = b
            .uniform_block
            .iter()
            .flat_map(|u| &u.members)
            .flat_map(|m| view_dependent(m, self.lights))
            .collect();

        let mesh = self.mesh(o)?;
        let mut vertex_buffers = Vec::new();
        let semantics: Vec<_> = b
            .vertex_inputs
            .iter()
            .filter_map(|i| crate::mesh::input_semantic(&i.name, i.semantic))
            .collect();
        // More inputs than WebGPU has vertex buffers: one interleaved buffer (as the runtime).
        let packed = b.vertex_inputs.len() > crate::mesh::MAX_VERTEX_BUFFERS
            && semantics.len() == b.vertex_inputs.len();
        if packed {
            vertex_buffers.push(self.interleaved(o, &semantics)?);
        }
        for input in b.vertex_inputs.iter().filter(|_| !packed) {
            let semantic = crate::mesh::input_semantic(&input.name, input.semantic);
            let stream = semantic.and_then(|s| mesh.streams.iter().find(|(m, _)| *m == s));
            let Some((_, chunk)) = stream else {
                return Err(Error::VertexInput {
                    effect: name,
                    input: input.name.clone(),
                    message: format!(
                        "reads {semantic:?}, which the mesh does not have (generate texture coordinates with `texgen`)"
                    ),
                });
            };
            vertex_buffers.push(chunk.clone());
        }
        let normal = Mat3::from_mat4(model).inverse().transpose();
        Ok(json!({
            "name": o.name,
            "pipeline": pipeline,
            "vertexBuffers": vertex_buffers,
            "index": mesh.index,
            "indexCount": mesh.count,
            "uniforms": uniform_chunk,
            "bindings": bindings,
            "view": {
                "model": model.to_cols_array(),
                "normal": normal.to_cols_array(),
                "viewToClip": draw_state.view_to_clip.to_cols_array(),
                "rotationOnly": b.view == effectc_compiler::effect::ViewMode::RotationOnly,
                "members": view_members,
            },
        }))
    }

    /// A variant's pipeline, compiled once, with its WGSL written under `shaders/`.
    fn pipeline(
        &mut self,
        effect: &str,
        features: &[String],
    ) -> Result<(usize, std::sync::Arc<Effect>)> {
        let key = (effect.to_string(), features.to_vec());
        if let Some(p) = self.pipeline_keys.get(&key) {
            return Ok(p.clone());
        }
        let options = effectc_compiler::Options {
            features: features.to_vec(),
            access: self.access.clone(),
            ..Default::default()
        };
        let compiled = Effect::open_with_options(&self.folder.dir.join(effect), &options)?;
        let name = compiled.name().to_string();
        let variant = if features.is_empty() {
            name.clone()
        } else {
            format!("{name}[{}]", features.join(","))
        };
        let index = self.pipelines.len();
        let stem = format!("{index}-{name}");
        for s in &compiled.shaders {
            let file = format!("shaders/{stem}.{}.wgsl", s.stage.short());
            self.modules.push(json!({ "name": file, "file": file }));
            self.shader_files.push((file, s.wgsl.clone().into_bytes()));
        }
        // The bundle names each stage's WGSL file; the page's module for it is ours.
        let module = |file: &str| {
            compiled
                .bundle
                .shaders
                .iter()
                .find(|s| s.wgsl == file)
                .map(|s| format!("shaders/{stem}.{}.wgsl", s.stage.short()))
                .unwrap_or_default()
        };
        // The effect's GL_FRAMEBUFFER_SRGB, else the frame's encoding.
        let srgb = compiled.bundle.render.framebuffer_srgb.encodes(self.srgb);
        let p = spell::pipeline(&variant, &compiled.bundle, self.samples, srgb, module)
            .map_err(|message| Error::Invalid { message })?;
        self.pipelines.push(p);
        let made = (index, std::sync::Arc::new(compiled));
        self.pipeline_keys.insert(key, made.clone());
        Ok(made)
    }

    /// A texture's levels in `data.bin`, made once per (source, mipmaps, colour space).
    fn texture(
        &mut self,
        source: &TextureSource,
        mipmaps: bool,
        srgb: bool,
    ) -> Result<(usize, TextureKind)> {
        let key = (format!("{source:?}"), mipmaps, srgb);
        if let Some(t) = self.texture_keys.get(&key) {
            return Ok(*t);
        }
        let texels = match source.undeclared() {
            TextureSource::Rendered(r) => {
                let Some((_, texels)) = self.rendered.iter().find(|(s, _)| s == r) else {
                    return Err(Error::Invalid {
                        message: format!(
                            "samples a rendered texture ({r:?}), which only a GPU draws: export the scene where wgpu finds an adapter"
                        ),
                    });
                };
                // As drawn: a rendered texture has the mip chain the runtime made for it.
                texels.clone()
            }
            _ => {
                let texels = source.load_in(&self.folder.dir, srgb)?;
                if mipmaps {
                    texels.with_mipmaps()
                } else {
                    texels
                }
            }
        };
        let value = self.texels(&texels, &key.0);
        self.textures.push(value);
        let made = (self.textures.len() - 1, texels.kind);
        self.texture_keys.insert(key, made);
        Ok(made)
    }

    fn texels(&mut self, texels: &Texels, label: &str) -> Value {
        let dimension = match texels.kind {
            TextureKind::Tex2D | TextureKind::Depth2D => "2d",
            TextureKind::Cube | TextureKind::DepthCube => "cube",
            TextureKind::Tex2DArray | TextureKind::Depth2DArray => "2d-array",
        };
        // As `Texture::upload`: depth kinds hold 16-bit depth, which WebGPU lets the CPU write.
        let (format, texel_bytes) = if texels.kind.is_depth() {
            ("depth16unorm", 2)
        } else {
            (spell::color_format(texels.srgb), 4)
        };
        let mut levels = Vec::new();
        for (layer, chain) in texels.layers.iter().enumerate() {
            for (level, l) in chain.iter().enumerate() {
                let chunk = self.chunk(&l.rgba);
                levels.push(json!({
                    "layer": layer,
                    "level": level,
                    "width": l.width,
                    "height": l.height,
                    "bytesPerRow": l.width * texel_bytes,
                    "data": chunk,
                }));
            }
        }
        json!({
            "label": label,
            "dimension": dimension,
            "format": format,
            "width": texels.width(),
            "height": texels.height(),
            "layers": texels.layers.len(),
            "mipLevelCount": texels.mip_levels().max(1),
            "levels": levels,
        })
    }

    /// An object's streams `order` names, interleaved in one chunk of `data.bin`, made once per
    /// (mesh, input order).
    fn interleaved(
        &mut self,
        o: &Object,
        order: &[effectc_compiler::effect::AttributeSemantic],
    ) -> Result<Value> {
        let key = format!("{}|{order:?}", o.mesh_key());
        if let Some(chunk) = self.interleaved.get(&key) {
            return Ok(chunk.clone());
        }
        let mesh = o.build_mesh(&self.folder.dir)?;
        let (streams, _) = crate::mesh::vertex_streams(&mesh)?;
        let data = crate::mesh::interleaved(&streams, order).map_err(|missing| Error::Invalid {
            message: format!(
                "the mesh of `{}` has no {missing:?} stream (generate texture coordinates with `texgen`)",
                o.name
            ),
        })?;
        let chunk = self.chunk(bytemuck::cast_slice(&data));
        self.interleaved.insert(key, chunk.clone());
        Ok(chunk)
    }

    /// An object's mesh streams in `data.bin`, made once per (mesh, texgen, seam fix, reduce).
    fn mesh(&mut self, o: &Object) -> Result<MeshChunks> {
        let key = o.mesh_key();
        if let Some(m) = self.meshes.get(&key) {
            return Ok(m.clone());
        }
        let mesh = o.build_mesh(&self.folder.dir)?;
        let (streams, mut indices) = crate::mesh::vertex_streams(&mesh)?;
        crate::mesh::last_vertex_provokes(&mut indices);
        let streams = streams
            .into_iter()
            .map(|(s, data)| (s, self.chunk(bytemuck::cast_slice(&data))))
            .collect();
        let index = self.chunk(bytemuck::cast_slice(&indices));
        let m = MeshChunks {
            streams,
            index,
            count: indices.len(),
        };
        self.meshes.insert(key, m.clone());
        Ok(m)
    }
}

/// The places of a uniform member that change when the camera moves, as the page fills them:
/// `{ semantic, offset, light? }`. `lights` is how many scene lights there are (a GL light the
/// scene lacks keeps its constant defaults).
fn view_dependent(m: &UniformMember, lights: usize) -> Vec<Value> {
    let Some(s) = m.semantic else {
        return Vec::new();
    };
    let plain = |name: &str| vec![json!({ "semantic": name, "offset": m.offset })];
    match s {
        UniformSemantic::WorldToView => plain("WorldToView"),
        UniformSemantic::ModelToView => plain("ModelToView"),
        UniformSemantic::ModelToClip => plain("ModelToClip"),
        UniformSemantic::WorldToClip => plain("WorldToClip"),
        UniformSemantic::ViewNormalMatrix => plain("ViewNormalMatrix"),
        UniformSemantic::CameraPosition => plain("CameraPosition"),
        UniformSemantic::GlLight(field @ (LightField::Position | LightField::HalfVector)) => {
            let (count, stride) = m.array.map_or((1, 0), |a| (a.count, a.stride));
            let name = if field == LightField::Position {
                "GlLightPosition"
            } else {
                "GlLightHalfVector"
            };
            (0..count as usize)
                .filter(|i| *i < lights)
                .map(|i| {
                    json!({ "semantic": name, "offset": m.offset + i as u32 * stride, "light": i })
                })
                .collect()
        }
        _ => Vec::new(),
    }
}
