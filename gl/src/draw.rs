//! A scene drawn through OpenGL the way a classic GL program draws it.
//!
//! Consumes a scene file; produces its frame read back with `glReadPixels`. Each object's
//! effect is compiled by effectc only for its reflection (which uniform has which semantic,
//! which attribute which stream, which sampler which unit); what OpenGL runs is the effect's
//! original GLSL ([`crate::program`]). Per object it does what a GL program does:
//! `glUniform1i` for each sampler's unit, `glTexParameter` from the effect's sampler state,
//! `glGenerateMipmap` for mipmapped units, attributes by name (the compatibility built-ins
//! through the client arrays), loose uniforms by `glGetUniformLocation` with the values the
//! runtime computes for their semantics, the matrix stacks, lights and material for
//! `gl_ModelViewMatrix`, `gl_LightSource` and `gl_FrontMaterial`, and the render state.

use std::collections::BTreeMap;
use std::path::Path;

use effectc_compiler::Bundle;
use effectc_compiler::bundle::UniformMember;
use effectc_compiler::confine::Folder;
use effectc_compiler::effect::{
    AttributeSemantic, BlendMode, ClipDepth, CompareFunction, CullMode, MagFilter, MinFilter,
    SamplerState, TextureKind, WrapMode,
};
use effectc_runtime::mesh::{input_semantic, vertex_streams};
use effectc_runtime::scene::{self, Object, SceneFile, TextureSource};
use effectc_runtime::texture::Texels;
use effectc_runtime::uniforms::{self, Uniforms};
use effectc_runtime::{Effect, Frame, Pixels};
use glam::{Mat4, Vec4};
use glow::HasContext;

use crate::context::Context;
use crate::error::{Error, Result};
use crate::legacy;

/// How a scene is drawn; `None` fields take the scene file's values.
#[derive(Clone, Copy, Debug, Default)]
pub struct Options {
    pub width: Option<u32>,
    pub height: Option<u32>,
    pub msaa: Option<u32>,
    /// Lets the scene and its effects read files outside their root folders.
    pub allow_outside: bool,
}

/// A frame OpenGL drew, and which OpenGL drew it.
#[derive(Clone, Debug)]
pub struct Drawn {
    /// RGBA8, top row first (as the runtime's frames).
    pub frame: Frame,
    /// `GL_RENDERER`, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
    pub renderer: String,
    /// `GL_VERSION`, e.g. "4.5 (Compatibility Profile) Mesa 22.3.6".
    pub version: String,
}

/// Draws the scene file at `path` through OpenGL.
///
/// # Errors
/// No GL context ([`Error::NoContext`]); the scene, an effect, a mesh or a texture fails to
/// load as it would in the runtime; an effect has a stage that is not GLSL; OpenGL refuses a
/// stage; or the scene needs something the oracle does not draw yet (rendered textures).
pub fn render(path: &Path, options: &Options) -> Result<Drawn> {
    let file = SceneFile::read(path)?;
    render_file(&file, path, options)
}

/// As [`render`], for a scene already parsed; `path` locates its relative files.
///
/// # Errors
/// As [`render`].
pub fn render_file(file: &SceneFile, path: &Path, options: &Options) -> Result<Drawn> {
    let access = effectc_compiler::confine::Access::allowing_outside(options.allow_outside);
    let folder = Folder::of_file(path, &access);
    let width = options.width.unwrap_or(file.output.width);
    let height = options.height.unwrap_or(file.output.height);
    let msaa = options.msaa.unwrap_or(file.output.msaa);
    let frame_state = scene::frame_state_of(file, width, height);

    // Everything that can fail on input is read before GL is touched.
    let mut objects = Vec::new();
    for o in scene::objects_of(file) {
        objects.push(prepare(&o, &folder, &access).map_err(|e| in_object(e, &o.name))?);
    }

    let ctx = Context::new()?;
    let gl = &ctx.gl;
    let target = Framebuffer::new(gl, width, height, msaa, file.output.srgb)?;
    // SAFETY: GL calls on the context current on this thread, with objects made here.
    unsafe {
        // WebGPU filters across cube faces; GL does only when asked.
        gl.enable(glow::TEXTURE_CUBE_MAP_SEAMLESS);
        gl.viewport(0, 0, width as i32, height as i32);
        let c = file.clear;
        gl.clear_color(c.0, c.1, c.2, c.3);
        gl.clear_depth(1.0);
        gl.depth_mask(true);
        gl.clear(glow::COLOR_BUFFER_BIT | glow::DEPTH_BUFFER_BIT);
    }
    for o in &objects {
        draw(&ctx, o, &frame_state).map_err(|e| in_object(e, &o.name))?;
    }
    check(gl, "after the draws")?;
    let frame = target.read(gl)?;
    Ok(Drawn {
        frame,
        renderer: ctx.renderer.clone(),
        version: ctx.version.clone(),
    })
}

fn in_object(e: Error, object: &str) -> Error {
    match e {
        Error::Runtime(e) => Error::Runtime(e.in_object(object)),
        e => e,
    }
}

/// One object, read and compiled, before anything is made in GL.
struct Prepared {
    name: String,
    effect: Effect,
    sources: crate::program::Sources,
    streams: Vec<(AttributeSemantic, Vec<Vec4>)>,
    indices: Vec<u32>,
    /// Unit → texels, and whether the effect's binding there has a mip chain.
    textures: BTreeMap<u32, (Texels, bool)>,
    uniforms: Uniforms,
    model: Mat4,
    material: uniforms::Material,
}

fn prepare(
    o: &Object,
    folder: &Folder,
    access: &effectc_compiler::confine::Access,
) -> Result<Prepared> {
    scene::confine_object(folder, o)?;
    let effect_path = folder.dir.join(&o.effect);
    if effectc_runtime::effect::is_bundle(&effect_path) {
        return Err(Error::Unsupported {
            object: o.name.clone(),
            what: "a compiled bundle (its GLSL is not in it)".into(),
        });
    }
    let mut features = o.features.clone();
    features.extend(scene::implied_features(&effect_path, o));
    features.sort();
    features.dedup();
    let options = effectc_compiler::Options {
        features: features.clone(),
        access: access.clone(),
        ..Default::default()
    };
    let effect = Effect::open_with_options(&effect_path, &options)?;
    let sources = crate::program::sources(&effect_path, &effect.bundle.features, &o.name)?;

    let mut textures = BTreeMap::new();
    for (unit, source) in &o.textures {
        if matches!(source, TextureSource::Rendered(_)) {
            return Err(Error::Unsupported {
                object: o.name.clone(),
                what: format!("the rendered texture on unit {unit}"),
            });
        }
        let mips = effect
            .bundle
            .textures
            .iter()
            .find(|t| t.unit == *unit)
            .is_none_or(|t| t.mipmaps);
        textures.insert(*unit, (source.load(&folder.dir)?, mips));
    }
    let name = effect.name().to_string();
    let mut uniforms = Uniforms::new(&name, effect.bundle.uniform_block.as_ref());
    for (uniform, value) in &o.uniforms {
        uniforms.set(uniform, value)?;
    }
    let mesh = o.build_mesh(&folder.dir)?;
    let (streams, indices) = vertex_streams(&mesh)?;
    Ok(Prepared {
        name: o.name.clone(),
        effect,
        sources,
        streams,
        indices,
        textures,
        uniforms,
        model: o.model_at(0.0),
        material: o.material,
    })
}

/// Checks `glGetError`.
fn check(gl: &glow::Context, during: &str) -> Result<()> {
    // SAFETY: a query on the current context.
    let code = unsafe { gl.get_error() };
    if code == glow::NO_ERROR {
        Ok(())
    } else {
        Err(Error::Gl {
            code,
            during: during.into(),
        })
    }
}

fn draw(ctx: &Context, o: &Prepared, frame_state: &uniforms::Frame) -> Result<()> {
    let gl = &ctx.gl;
    let bundle = &o.effect.bundle;
    let program = crate::program::link(gl, &bundle.name, &o.sources)?;
    let state = uniforms::draw_state(frame_state, bundle, o.model, o.material);
    let mut values = o.uniforms.clone();
    values.fill_semantics(&state);
    // SAFETY: GL calls on the current context; every buffer handed to GL outlives the call.
    unsafe {
        gl.use_program(Some(program));
        fixed_function(ctx, bundle, &state, frame_state);
        set_uniforms(gl, program, bundle.uniform_block.as_ref(), values.bytes());

        let mut made_textures = Vec::new();
        for b in &bundle.textures {
            if let Some(loc) = gl.get_uniform_location(program, &b.uniform) {
                gl.uniform_1_i32(Some(&loc), b.unit as i32);
            }
            if let Some((texels, mips)) = o.textures.get(&b.unit) {
                gl.active_texture(glow::TEXTURE0 + b.unit);
                let t = upload(gl, texels, *mips && b.sampler_state.min.uses_mipmaps())?;
                sampler(gl, target_of(texels.kind), &b.sampler_state, b.kind, texels);
                made_textures.push(t);
            }
        }
        check(gl, "binding the textures")?;

        let vao = gl.create_vertex_array().map_err(gl_failed)?;
        gl.bind_vertex_array(Some(vao));
        let buffers = attributes(ctx, program, bundle, &o.streams)?;
        let ibo = gl.create_buffer().map_err(gl_failed)?;
        gl.bind_buffer(glow::ELEMENT_ARRAY_BUFFER, Some(ibo));
        gl.buffer_data_u8_slice(
            glow::ELEMENT_ARRAY_BUFFER,
            bytemuck::cast_slice(&o.indices),
            glow::STATIC_DRAW,
        );
        render_state(gl, bundle);
        check(gl, "setting up the draw")?;
        gl.draw_elements(
            glow::TRIANGLES,
            o.indices.len() as i32,
            glow::UNSIGNED_INT,
            0,
        );
        check(gl, "drawing")?;

        gl.bind_vertex_array(None);
        gl.delete_vertex_array(vao);
        gl.delete_buffer(ibo);
        for b in buffers {
            gl.delete_buffer(b);
        }
        for t in made_textures {
            gl.delete_texture(t);
        }
        gl.use_program(None);
        gl.delete_program(program);
    }
    Ok(())
}

fn gl_failed(message: String) -> Error {
    Error::Gl {
        code: 0,
        during: message,
    }
}

/// The matrix stacks, lights and material the compatibility built-ins read.
///
/// # Safety
/// `ctx` is current on this thread.
unsafe fn fixed_function(
    ctx: &Context,
    bundle: &Bundle,
    state: &uniforms::Frame,
    frame_state: &uniforms::Frame,
) {
    let l = &ctx.legacy;
    let cols = |m: Mat4| m.to_cols_array();
    // SAFETY: the caller's; every pointer is to a live array of the length GL reads.
    unsafe {
        // A GLSL stage written for WebGPU's depth range is drawn with GL's clip control set
        // to match; a classic one with GL's own.
        if bundle.clip_depth == ClipDepth::WebGpu {
            (l.clip_control)(glow::LOWER_LEFT, glow::ZERO_TO_ONE);
        } else {
            (l.clip_control)(glow::LOWER_LEFT, glow::NEGATIVE_ONE_TO_ONE);
        }
        (l.matrix_mode)(legacy::PROJECTION);
        (l.load_matrix)(cols(state.view_to_clip).as_ptr());
        // Lights are placed as a program places them: with the camera's view loaded, so GL
        // keeps their positions in eye space.
        (l.matrix_mode)(legacy::MODELVIEW);
        (l.load_matrix)(cols(frame_state.world_to_view).as_ptr());
        for i in 0..8u32 {
            let light = legacy::LIGHT0 + i;
            let scene = frame_state
                .lights
                .get(i as usize)
                .filter(|l| l.1 != glam::Vec3::ZERO);
            let (position, colour) = match scene {
                Some((p, c)) => (p.extend(1.0), c.extend(1.0)),
                // The runtime's lights the scene lacks: GL's defaults for lights 1–7.
                None => (Vec4::new(0.0, 0.0, 1.0, 0.0), Vec4::new(0.0, 0.0, 0.0, 1.0)),
            };
            (l.light)(light, legacy::POSITION, position.to_array().as_ptr());
            (l.light)(light, legacy::DIFFUSE, colour.to_array().as_ptr());
            (l.light)(light, legacy::SPECULAR, colour.to_array().as_ptr());
            (l.light)(light, legacy::AMBIENT, [0.0f32, 0.0, 0.0, 1.0].as_ptr());
        }
        (l.load_matrix)(cols(state.world_to_view * state.model_to_world).as_ptr());
        let m = &state.material;
        let v4 = |t: (f32, f32, f32, f32)| [t.0, t.1, t.2, t.3];
        (l.material)(
            legacy::FRONT_AND_BACK,
            legacy::AMBIENT,
            v4(m.ambient).as_ptr(),
        );
        (l.material)(
            legacy::FRONT_AND_BACK,
            legacy::DIFFUSE,
            v4(m.diffuse).as_ptr(),
        );
        (l.material)(
            legacy::FRONT_AND_BACK,
            legacy::SPECULAR,
            v4(m.specular).as_ptr(),
        );
        (l.material)(
            legacy::FRONT_AND_BACK,
            legacy::EMISSION,
            v4(m.emission).as_ptr(),
        );
        (l.material)(
            legacy::FRONT_AND_BACK,
            legacy::SHININESS,
            [m.shininess].as_ptr(),
        );
    }
}

/// Each member of the block, by name, with the value the runtime stored for it (members
/// effectc added, such as the compatibility matrices, have no location and are skipped).
///
/// # Safety
/// `program` is current on the current context.
unsafe fn set_uniforms(
    gl: &glow::Context,
    program: glow::Program,
    block: Option<&effectc_compiler::bundle::UniformBlock>,
    bytes: &[u8],
) {
    let Some(block) = block else { return };
    for m in &block.members {
        let (count, stride) = m.array.map_or((1, 0), |a| (a.count, a.stride));
        for i in 0..count {
            let name = if m.array.is_some() {
                format!("{}[{i}]", m.name)
            } else {
                m.name.clone()
            };
            // SAFETY: the caller's.
            unsafe {
                let Some(loc) = gl.get_uniform_location(program, &name) else {
                    continue;
                };
                set_uniform(gl, &loc, m, bytes, (m.offset + i * stride) as usize);
            }
        }
    }
}

/// One value of `m`'s type, read from the std140 bytes at `at`.
///
/// # Safety
/// A program is current.
unsafe fn set_uniform(
    gl: &glow::Context,
    loc: &glow::UniformLocation,
    m: &UniformMember,
    bytes: &[u8],
    at: usize,
) {
    let word = |k: usize| -> [u8; 4] {
        let s = at + 4 * k;
        bytes
            .get(s..s + 4)
            .and_then(|w| w.try_into().ok())
            .unwrap_or([0; 4])
    };
    let f = |k: usize| f32::from_le_bytes(word(k));
    let i = |k: usize| i32::from_le_bytes(word(k));
    let u = |k: usize| u32::from_le_bytes(word(k));
    let floats = |n: usize| (0..n).map(f).collect::<Vec<f32>>();
    let ints = |n: usize| (0..n).map(i).collect::<Vec<i32>>();
    let uints = |n: usize| (0..n).map(u).collect::<Vec<u32>>();
    // std140: a matrix is its columns, each padded to 16 bytes.
    let matrix = |c: usize, r: usize| -> Vec<f32> {
        (0..c)
            .flat_map(|col| (0..r).map(move |row| col * 4 + row))
            .map(f)
            .collect()
    };
    let l = Some(loc);
    // SAFETY: the caller's.
    unsafe {
        match m.ty.as_str() {
            "float" => gl.uniform_1_f32_slice(l, &floats(1)),
            "vec2" => gl.uniform_2_f32_slice(l, &floats(2)),
            "vec3" => gl.uniform_3_f32_slice(l, &floats(3)),
            "vec4" => gl.uniform_4_f32_slice(l, &floats(4)),
            "int" | "bool" => gl.uniform_1_i32_slice(l, &ints(1)),
            "ivec2" | "bvec2" => gl.uniform_2_i32_slice(l, &ints(2)),
            "ivec3" | "bvec3" => gl.uniform_3_i32_slice(l, &ints(3)),
            "ivec4" | "bvec4" => gl.uniform_4_i32_slice(l, &ints(4)),
            "uint" => gl.uniform_1_u32_slice(l, &uints(1)),
            "uvec2" => gl.uniform_2_u32_slice(l, &uints(2)),
            "uvec3" => gl.uniform_3_u32_slice(l, &uints(3)),
            "uvec4" => gl.uniform_4_u32_slice(l, &uints(4)),
            "mat2" => gl.uniform_matrix_2_f32_slice(l, false, &matrix(2, 2)),
            "mat3" => gl.uniform_matrix_3_f32_slice(l, false, &matrix(3, 3)),
            "mat4" => gl.uniform_matrix_4_f32_slice(l, false, &matrix(4, 4)),
            "mat2x3" => gl.uniform_matrix_2x3_f32_slice(l, false, &matrix(2, 3)),
            "mat2x4" => gl.uniform_matrix_2x4_f32_slice(l, false, &matrix(2, 4)),
            "mat3x2" => gl.uniform_matrix_3x2_f32_slice(l, false, &matrix(3, 2)),
            "mat3x4" => gl.uniform_matrix_3x4_f32_slice(l, false, &matrix(3, 4)),
            "mat4x2" => gl.uniform_matrix_4x2_f32_slice(l, false, &matrix(4, 2)),
            "mat4x3" => gl.uniform_matrix_4x3_f32_slice(l, false, &matrix(4, 3)),
            // Structs are set member by member under their own names.
            _ => {}
        }
    }
}

/// The vertex streams bound to the program's active attributes: a built-in (`gl_Vertex`,
/// `gl_Normal`, `gl_Color`, `gl_MultiTexCoordN`, …) through its client array, any other by its
/// location, fed from the stream of its semantic as the runtime feeds it.
///
/// # Safety
/// A vertex array is bound on the current context.
unsafe fn attributes(
    ctx: &Context,
    program: glow::Program,
    bundle: &Bundle,
    streams: &[(AttributeSemantic, Vec<Vec4>)],
) -> Result<Vec<glow::Buffer>> {
    let gl = &ctx.gl;
    let l = &ctx.legacy;
    let mut buffers = Vec::new();
    // SAFETY: the caller's; the client-array pointers are offsets into the bound buffer.
    unsafe {
        for index in 0..gl.get_active_attributes(program) {
            let Some(active) = gl.get_active_attribute(program, index) else {
                continue;
            };
            let semantic = builtin_attribute(&active.name).or_else(|| {
                let declared = bundle
                    .vertex_inputs
                    .iter()
                    .find(|v| v.name == active.name)
                    .and_then(|v| v.semantic);
                input_semantic(&active.name, declared)
            });
            let Some(semantic) = semantic else { continue };
            let Some((_, values)) = streams.iter().find(|(s, _)| *s == semantic) else {
                continue;
            };
            let buffer = gl.create_buffer().map_err(gl_failed)?;
            gl.bind_buffer(glow::ARRAY_BUFFER, Some(buffer));
            gl.buffer_data_u8_slice(
                glow::ARRAY_BUFFER,
                bytemuck::cast_slice(values),
                glow::STATIC_DRAW,
            );
            buffers.push(buffer);
            let none = std::ptr::null();
            match active.name.as_str() {
                "gl_Vertex" => {
                    (l.enable_client_state)(legacy::VERTEX_ARRAY);
                    (l.vertex_pointer)(4, glow::FLOAT, 16, none);
                }
                "gl_Normal" => {
                    (l.enable_client_state)(legacy::NORMAL_ARRAY);
                    (l.normal_pointer)(glow::FLOAT, 16, none);
                }
                "gl_Color" => {
                    (l.enable_client_state)(legacy::COLOR_ARRAY);
                    (l.color_pointer)(4, glow::FLOAT, 16, none);
                }
                "gl_SecondaryColor" => {
                    (l.enable_client_state)(legacy::SECONDARY_COLOR_ARRAY);
                    (l.secondary_color_pointer)(3, glow::FLOAT, 16, none);
                }
                "gl_FogCoord" => {
                    (l.enable_client_state)(legacy::FOG_COORD_ARRAY);
                    (l.fog_coord_pointer)(glow::FLOAT, 16, none);
                }
                name if name.starts_with("gl_MultiTexCoord") => {
                    let set: u32 = name["gl_MultiTexCoord".len()..].parse().unwrap_or(0);
                    (l.client_active_texture)(glow::TEXTURE0 + set);
                    (l.enable_client_state)(legacy::TEXTURE_COORD_ARRAY);
                    (l.tex_coord_pointer)(4, glow::FLOAT, 16, none);
                    (l.client_active_texture)(glow::TEXTURE0);
                }
                name => {
                    if let Some(loc) = gl.get_attrib_location(program, name) {
                        gl.enable_vertex_attrib_array(loc);
                        gl.vertex_attrib_pointer_f32(loc, 4, glow::FLOAT, false, 16, 0);
                    }
                }
            }
        }
    }
    Ok(buffers)
}

/// The semantic of a compatibility-profile attribute.
fn builtin_attribute(name: &str) -> Option<AttributeSemantic> {
    Some(match name {
        "gl_Vertex" => AttributeSemantic::Position,
        "gl_Normal" => AttributeSemantic::Normal,
        "gl_Color" => AttributeSemantic::Color,
        "gl_SecondaryColor" => AttributeSemantic::SecondaryColor,
        "gl_FogCoord" => AttributeSemantic::FogCoord,
        _ => AttributeSemantic::tex_coord(name.strip_prefix("gl_MultiTexCoord")?.parse().ok()?)?,
    })
}

fn target_of(kind: TextureKind) -> u32 {
    match kind {
        TextureKind::Tex2D | TextureKind::Depth2D => glow::TEXTURE_2D,
        TextureKind::Cube | TextureKind::DepthCube => glow::TEXTURE_CUBE_MAP,
        TextureKind::Tex2DArray | TextureKind::Depth2DArray => glow::TEXTURE_2D_ARRAY,
    }
}

/// Uploads the base level of every layer (GL_RGBA8, or GL_SRGB8_ALPHA8 for sRGB texels; 16-bit
/// depth for depth kinds) to the bound unit, and lets GL make the mip chain where the unit's
/// binding asks for one.
///
/// # Safety
/// The unit is active on the current context.
unsafe fn upload(gl: &glow::Context, texels: &Texels, mips: bool) -> Result<glow::Texture> {
    let target = target_of(texels.kind);
    let depth = texels.kind.is_depth();
    let (internal, format, ty) = if depth {
        (
            glow::DEPTH_COMPONENT16,
            glow::DEPTH_COMPONENT,
            glow::UNSIGNED_SHORT,
        )
    } else if texels.srgb {
        (glow::SRGB8_ALPHA8, glow::RGBA, glow::UNSIGNED_BYTE)
    } else {
        (glow::RGBA8, glow::RGBA, glow::UNSIGNED_BYTE)
    };
    let (w, h) = (texels.width() as i32, texels.height() as i32);
    // SAFETY: the caller's; each slice holds the level's texels.
    unsafe {
        let t = gl.create_texture().map_err(gl_failed)?;
        gl.bind_texture(target, Some(t));
        gl.pixel_store_i32(glow::UNPACK_ALIGNMENT, 1);
        let base = |layer: usize| texels.layers.get(layer).and_then(|l| l.first());
        match target {
            glow::TEXTURE_2D => {
                let data = base(0).map(|l| l.rgba.as_slice());
                gl.tex_image_2d(
                    target,
                    0,
                    internal as i32,
                    w,
                    h,
                    0,
                    format,
                    ty,
                    glow::PixelUnpackData::Slice(data),
                );
            }
            glow::TEXTURE_CUBE_MAP => {
                for face in 0..6 {
                    let data = base(face).map(|l| l.rgba.as_slice());
                    gl.tex_image_2d(
                        glow::TEXTURE_CUBE_MAP_POSITIVE_X + face as u32,
                        0,
                        internal as i32,
                        w,
                        h,
                        0,
                        format,
                        ty,
                        glow::PixelUnpackData::Slice(data),
                    );
                }
            }
            _ => {
                let layers = texels.layers.len();
                let all: Vec<u8> = (0..layers)
                    .filter_map(base)
                    .flat_map(|l| l.rgba.iter().copied())
                    .collect();
                gl.tex_image_3d(
                    target,
                    0,
                    internal as i32,
                    w,
                    h,
                    layers as i32,
                    0,
                    format,
                    ty,
                    glow::PixelUnpackData::Slice(Some(&all)),
                );
            }
        }
        if mips && !depth {
            gl.generate_mipmap(target);
        } else {
            // One level: complete whatever the min filter (WebGPU samples its only level).
            gl.tex_parameter_i32(target, glow::TEXTURE_MAX_LEVEL, 0);
        }
        check(gl, "uploading a texture")?;
        Ok(t)
    }
}

/// The effect's sampler state as `glTexParameter` sets it on the bound texture.
///
/// # Safety
/// The texture is bound to `target` on the current context.
unsafe fn sampler(
    gl: &glow::Context,
    target: u32,
    s: &SamplerState,
    kind: TextureKind,
    _t: &Texels,
) {
    let wrap = |w: WrapMode| match w {
        WrapMode::Repeat => glow::REPEAT,
        WrapMode::MirroredRepeat => glow::MIRRORED_REPEAT,
        WrapMode::ClampToEdge => glow::CLAMP_TO_EDGE,
    } as i32;
    let mag = match s.mag {
        MagFilter::Nearest => glow::NEAREST,
        MagFilter::Linear => glow::LINEAR,
    };
    let min = match s.min {
        MinFilter::Nearest => glow::NEAREST,
        MinFilter::Linear => glow::LINEAR,
        MinFilter::NearestMipmapNearest => glow::NEAREST_MIPMAP_NEAREST,
        MinFilter::LinearMipmapNearest => glow::LINEAR_MIPMAP_NEAREST,
        MinFilter::NearestMipmapLinear => glow::NEAREST_MIPMAP_LINEAR,
        // EWA is effectc's own filter in the shader; its sampler is trilinear.
        MinFilter::LinearMipmapLinear | MinFilter::Ewa { .. } => glow::LINEAR_MIPMAP_LINEAR,
    };
    // SAFETY: the caller's.
    unsafe {
        gl.tex_parameter_i32(target, glow::TEXTURE_WRAP_S, wrap(s.wrap.s));
        gl.tex_parameter_i32(target, glow::TEXTURE_WRAP_T, wrap(s.wrap.t));
        gl.tex_parameter_i32(target, glow::TEXTURE_WRAP_R, wrap(s.wrap.r));
        gl.tex_parameter_i32(target, glow::TEXTURE_MAG_FILTER, mag as i32);
        gl.tex_parameter_i32(target, glow::TEXTURE_MIN_FILTER, min as i32);
        gl.tex_parameter_f32(target, glow::TEXTURE_MIN_LOD, s.lod.min);
        gl.tex_parameter_f32(target, glow::TEXTURE_MAX_LOD, s.lod.max);
        if s.anisotropy > 1 {
            gl.tex_parameter_f32(target, glow::TEXTURE_MAX_ANISOTROPY, s.anisotropy as f32);
        }
        if let Some(compare) = s.comparison(kind) {
            gl.tex_parameter_i32(
                target,
                glow::TEXTURE_COMPARE_MODE,
                glow::COMPARE_REF_TO_TEXTURE as i32,
            );
            gl.tex_parameter_i32(
                target,
                glow::TEXTURE_COMPARE_FUNC,
                compare_func(compare) as i32,
            );
        }
    }
}

fn compare_func(c: CompareFunction) -> u32 {
    match c {
        CompareFunction::Never => glow::NEVER,
        CompareFunction::Less => glow::LESS,
        CompareFunction::Equal => glow::EQUAL,
        CompareFunction::LessEqual => glow::LEQUAL,
        CompareFunction::Greater => glow::GREATER,
        CompareFunction::NotEqual => glow::NOTEQUAL,
        CompareFunction::GreaterEqual => glow::GEQUAL,
        CompareFunction::Always => glow::ALWAYS,
    }
}

/// Depth, culling (counter-clockwise front faces, as the runtime's) and blending.
///
/// # Safety
/// On the current context.
unsafe fn render_state(gl: &glow::Context, bundle: &Bundle) {
    let r = &bundle.render;
    // SAFETY: the caller's.
    unsafe {
        if r.depth_test {
            gl.enable(glow::DEPTH_TEST);
            gl.depth_func(compare_func(r.depth_compare));
        } else {
            gl.disable(glow::DEPTH_TEST);
        }
        gl.depth_mask(r.depth_write);
        gl.front_face(glow::CCW);
        match r.cull {
            CullMode::None => gl.disable(glow::CULL_FACE),
            CullMode::Front => {
                gl.enable(glow::CULL_FACE);
                gl.cull_face(glow::FRONT);
            }
            CullMode::Back => {
                gl.enable(glow::CULL_FACE);
                gl.cull_face(glow::BACK);
            }
        }
        let (src, dst) = match r.blend {
            BlendMode::Opaque => {
                gl.disable(glow::BLEND);
                return;
            }
            BlendMode::Alpha => (glow::SRC_ALPHA, glow::ONE_MINUS_SRC_ALPHA),
            BlendMode::Premultiplied => (glow::ONE, glow::ONE_MINUS_SRC_ALPHA),
            BlendMode::Additive => (glow::ONE, glow::ONE),
        };
        gl.enable(glow::BLEND);
        gl.blend_equation(glow::FUNC_ADD);
        // Alpha composites "over" in every mode, as the runtime's blend states do.
        gl.blend_func_separate(src, dst, glow::ONE, glow::ONE_MINUS_SRC_ALPHA);
    }
}

/// The frame's framebuffer: RGBA8 (or sRGB-encoding SRGB8_ALPHA8) colour and 32-bit float
/// depth, multisampled where the scene asks, resolved into a single-sample one to be read.
struct Framebuffer {
    width: u32,
    height: u32,
    srgb: bool,
    draw: glow::Framebuffer,
    resolve: Option<glow::Framebuffer>,
}

impl Framebuffer {
    fn new(
        gl: &glow::Context,
        width: u32,
        height: u32,
        msaa: u32,
        srgb: bool,
    ) -> Result<Framebuffer> {
        let colour = if srgb {
            glow::SRGB8_ALPHA8
        } else {
            glow::RGBA8
        };
        let (w, h) = (width as i32, height as i32);
        // SAFETY: GL calls on the current context with objects made here.
        unsafe {
            let make = |samples: u32, with_depth: bool| -> Result<glow::Framebuffer> {
                let fb = gl.create_framebuffer().map_err(gl_failed)?;
                gl.bind_framebuffer(glow::FRAMEBUFFER, Some(fb));
                let attach = |format: u32, attachment: u32| -> Result<()> {
                    let rb = gl.create_renderbuffer().map_err(gl_failed)?;
                    gl.bind_renderbuffer(glow::RENDERBUFFER, Some(rb));
                    if samples > 1 {
                        gl.renderbuffer_storage_multisample(
                            glow::RENDERBUFFER,
                            samples as i32,
                            format,
                            w,
                            h,
                        );
                    } else {
                        gl.renderbuffer_storage(glow::RENDERBUFFER, format, w, h);
                    }
                    gl.framebuffer_renderbuffer(
                        glow::FRAMEBUFFER,
                        attachment,
                        glow::RENDERBUFFER,
                        Some(rb),
                    );
                    Ok(())
                };
                attach(colour, glow::COLOR_ATTACHMENT0)?;
                if with_depth {
                    attach(glow::DEPTH_COMPONENT32F, glow::DEPTH_ATTACHMENT)?;
                }
                let status = gl.check_framebuffer_status(glow::FRAMEBUFFER);
                if status != glow::FRAMEBUFFER_COMPLETE {
                    return Err(Error::Gl {
                        code: status,
                        during: "making the frame's framebuffer (incomplete)".into(),
                    });
                }
                Ok(fb)
            };
            let resolve = if msaa > 1 {
                Some(make(1, false)?)
            } else {
                None
            };
            let draw = make(msaa, true)?;
            if srgb {
                gl.enable(glow::FRAMEBUFFER_SRGB);
            } else {
                gl.disable(glow::FRAMEBUFFER_SRGB);
            }
            check(gl, "making the framebuffer")?;
            Ok(Framebuffer {
                width,
                height,
                srgb,
                draw,
                resolve,
            })
        }
    }

    /// Resolves (if multisampled) and reads the frame back, top row first.
    fn read(&self, gl: &glow::Context) -> Result<Frame> {
        let (w, h) = (self.width as i32, self.height as i32);
        let mut rgba = vec![0u8; (self.width * self.height * 4) as usize];
        // SAFETY: GL calls on the current context; `rgba` holds the whole frame.
        unsafe {
            let read_from = match self.resolve {
                Some(resolve) => {
                    gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(self.draw));
                    gl.bind_framebuffer(glow::DRAW_FRAMEBUFFER, Some(resolve));
                    gl.blit_framebuffer(
                        0,
                        0,
                        w,
                        h,
                        0,
                        0,
                        w,
                        h,
                        glow::COLOR_BUFFER_BIT,
                        glow::NEAREST,
                    );
                    resolve
                }
                None => self.draw,
            };
            gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(read_from));
            gl.pixel_store_i32(glow::PACK_ALIGNMENT, 1);
            gl.read_pixels(
                0,
                0,
                w,
                h,
                glow::RGBA,
                glow::UNSIGNED_BYTE,
                glow::PixelPackData::Slice(Some(&mut rgba)),
            );
        }
        check(gl, "reading the frame back")?;
        // GL's rows run bottom to top.
        let row = (self.width * 4) as usize;
        let flipped: Vec<u8> = rgba.chunks_exact(row).rev().flatten().copied().collect();
        Ok(Frame {
            width: self.width,
            height: self.height,
            pixels: Pixels::Rgba8(flipped),
            srgb: self.srgb,
            gpu_ms: None,
        })
    }
}
