//! One object drawn into the bound framebuffer the way a classic GL program draws it.
//!
//! Consumes an [`Object`] (its effect compiled by effectc only for its reflection, its
//! original GLSL, its mesh streams and uniform values) and the textures bound to its units;
//! issues what a GL program issues: `glUniform1i` for each sampler's unit, `glTexParameter`
//! from the effect's sampler state, attributes by name (the compatibility built-ins through the
//! client arrays), loose uniforms by `glGetUniformLocation` with the values the runtime computes
//! for their semantics, the matrix stacks, lights and material for `gl_ModelViewMatrix`,
//! `gl_LightSource` and `gl_FrontMaterial`, the render state, `glDrawElements`. Also the
//! texture upload (`glGenerateMipmap` for mipmapped units).

use effectc_compiler::Bundle;
use effectc_compiler::bundle::UniformMember;
use effectc_compiler::effect::{
    AttributeSemantic, BlendMode, ClipDepth, CompareFunction, CullMode, MagFilter, MinFilter,
    SamplerState, TextureKind, WrapMode,
};
use effectc_runtime::Effect;
use effectc_runtime::mesh::input_semantic;
use effectc_runtime::texture::Texels;
use effectc_runtime::uniforms::{self, Uniforms};
use glam::{Mat4, Vec4};
use glow::HasContext;

use crate::context::Context;
use crate::error::{Error, Result};
use crate::legacy;

/// One object, read and compiled, before anything is made in GL.
pub struct Object {
    pub name: String,
    pub effect: Effect,
    pub sources: crate::program::Sources,
    pub streams: Vec<(AttributeSemantic, Vec<Vec4>)>,
    pub indices: Vec<u32>,
    pub uniforms: Uniforms,
    pub model: Mat4,
    pub material: uniforms::Material,
}

/// A texture bound to a unit for a draw.
#[derive(Clone, Copy)]
pub struct Bound {
    pub unit: u32,
    pub texture: glow::Texture,
    /// `GL_TEXTURE_2D`, `GL_TEXTURE_CUBE_MAP` or `GL_TEXTURE_2D_ARRAY`.
    pub target: u32,
    /// Whether the texture has a mip chain (a one-level texture keeps `GL_TEXTURE_MAX_LEVEL` 0).
    pub mips: bool,
}

pub fn check(gl: &glow::Context, during: &str) -> Result<()> {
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

/// Draws `o` with `program` (its stages, linked) into the bound framebuffer, its semantics
/// filled from `frame_state` (the view of the frame, a cube face or a view), its units bound
/// to `bound`.
///
/// # Errors
/// A GL call failed.
pub fn draw(
    ctx: &Context,
    o: &Object,
    program: glow::Program,
    frame_state: &uniforms::Frame,
    bound: &[Bound],
) -> Result<()> {
    let gl = &ctx.gl;
    let bundle = &o.effect.bundle;
    let state = uniforms::draw_state(frame_state, bundle, o.model, o.material);
    let mut values = o.uniforms.clone();
    values.fill_semantics(&state);
    // SAFETY: GL calls on the current context; every buffer handed to GL outlives the call.
    unsafe {
        gl.use_program(Some(program));
        fixed_function(ctx, bundle, &state, frame_state);
        set_uniforms(gl, program, bundle.uniform_block.as_ref(), values.bytes());
        let blocks = uniform_blocks(gl, program, bundle.uniform_block.as_ref(), values.bytes())?;
        for b in &bundle.textures {
            if let Some(loc) = gl.get_uniform_location(program, &b.uniform) {
                gl.uniform_1_i32(Some(&loc), b.unit as i32);
            }
            if let Some(t) = bound.iter().find(|t| t.unit == b.unit) {
                gl.active_texture(glow::TEXTURE0 + b.unit);
                gl.bind_texture(t.target, Some(t.texture));
                sampler(gl, t.target, &b.sampler_state, b.kind, t.mips);
            }
        }
        gl.active_texture(glow::TEXTURE0);
        check(gl, "binding the textures")?;

        let vao = gl.create_vertex_array().map_err(gl_failed)?;
        gl.bind_vertex_array(Some(vao));
        let buffers = attributes(ctx, program, bundle, &o.streams)?;
        render_state(gl, bundle);
        check(gl, "setting up the draw")?;
        draw_indexed(gl, &o.indices)?;

        gl.bind_vertex_array(None);
        gl.delete_vertex_array(vao);
        for b in buffers.into_iter().chain(blocks) {
            gl.delete_buffer(b);
        }
        for t in bound {
            gl.active_texture(glow::TEXTURE0 + t.unit);
            gl.bind_texture(t.target, None);
        }
        gl.active_texture(glow::TEXTURE0);
        gl.use_program(None);
    }
    Ok(())
}

pub fn gl_failed(message: String) -> Error {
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
        for (pname, colour) in [
            (legacy::AMBIENT, m.ambient),
            (legacy::DIFFUSE, m.diffuse),
            (legacy::SPECULAR, m.specular),
            (legacy::EMISSION, m.emission),
        ] {
            (l.material)(legacy::FRONT_AND_BACK, pname, v4(colour).as_ptr());
        }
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

/// The program's uniform blocks, each a buffer filled as a GL program fills it: every active
/// member at the offset (and array and matrix strides) GL reports, with the value the runtime
/// stored for the member of that name; bound to binding points 0, 1, ….
///
/// # Safety
/// `program` is current on the current context.
unsafe fn uniform_blocks(
    gl: &glow::Context,
    program: glow::Program,
    block: Option<&effectc_compiler::bundle::UniformBlock>,
    bytes: &[u8],
) -> Result<Vec<glow::Buffer>> {
    // SAFETY: the caller's.
    unsafe {
        let count = gl
            .get_program_parameter_i32(program, glow::ACTIVE_UNIFORM_BLOCKS)
            .max(0) as u32;
        if count == 0 {
            return Ok(Vec::new());
        }
        let mut data: Vec<Vec<u8>> = (0..count)
            .map(|b| {
                let size = gl.get_active_uniform_block_parameter_i32(
                    program,
                    b,
                    glow::UNIFORM_BLOCK_DATA_SIZE,
                );
                vec![0u8; size.max(0) as usize]
            })
            .collect();
        let n = gl.get_active_uniforms(program);
        let indices: Vec<u32> = (0..n).collect();
        let query = |pname| gl.get_active_uniforms_parameter(program, &indices, pname);
        let (blocks, offsets) = (
            query(glow::UNIFORM_BLOCK_INDEX),
            query(glow::UNIFORM_OFFSET),
        );
        let (array_strides, matrix_strides) = (
            query(glow::UNIFORM_ARRAY_STRIDE),
            query(glow::UNIFORM_MATRIX_STRIDE),
        );
        let row_major = query(glow::UNIFORM_IS_ROW_MAJOR);
        let members = block.map_or(&[][..], |b| b.members.as_slice());
        for i in 0..n as usize {
            let (Some(&b), Some(u)) = (blocks.get(i), gl.get_active_uniform(program, i as u32))
            else {
                continue;
            };
            let Some(dst) = usize::try_from(b).ok().and_then(|b| data.get_mut(b)) else {
                continue;
            };
            let name = u.name.strip_suffix("[0]").unwrap_or(&u.name);
            // A member of a block with an instance name is reported as `Block.member`.
            let short = name.split_once('.').map_or(name, |(_, m)| m);
            let Some(m) = members.iter().find(|m| m.name == name || m.name == short) else {
                continue;
            };
            let (cols, rows) = shape(&m.ty);
            let (stride, count) = m
                .array
                .map_or((0, 1), |a| (a.stride as usize, a.count as usize));
            let at = |v: &[i32]| v.get(i).copied().unwrap_or(0).max(0) as usize;
            let (offset, astride, mstride) =
                (at(&offsets), at(&array_strides), at(&matrix_strides));
            for j in 0..count.min(u.size.max(1) as usize) {
                for c in 0..cols {
                    for r in 0..rows {
                        let from = m.offset as usize + j * stride + c * 16 + r * 4;
                        let to = offset
                            + j * astride
                            + if cols == 1 {
                                r * 4
                            } else if row_major.get(i).copied().unwrap_or(0) != 0 {
                                r * mstride + c * 4
                            } else {
                                c * mstride + r * 4
                            };
                        if let (Some(src), Some(d)) =
                            (bytes.get(from..from + 4), dst.get_mut(to..to + 4))
                        {
                            d.copy_from_slice(src);
                        }
                    }
                }
            }
        }
        let mut buffers = Vec::new();
        for (b, bytes) in data.iter().enumerate() {
            let buffer = gl.create_buffer().map_err(gl_failed)?;
            gl.bind_buffer(glow::UNIFORM_BUFFER, Some(buffer));
            gl.buffer_data_u8_slice(glow::UNIFORM_BUFFER, bytes, glow::STATIC_DRAW);
            gl.bind_buffer_base(glow::UNIFORM_BUFFER, b as u32, Some(buffer));
            gl.uniform_block_binding(program, b as u32, b as u32);
            buffers.push(buffer);
        }
        gl.bind_buffer(glow::UNIFORM_BUFFER, None);
        check(gl, "filling the uniform blocks")?;
        Ok(buffers)
    }
}

/// (columns, rows) of a GLSL type: a scalar or vector is one column.
fn shape(ty: &str) -> (usize, usize) {
    let digit = |c: Option<char>| c.and_then(|c| c.to_digit(10)).map_or(1, |d| d as usize);
    if let Some(rest) = ty.strip_prefix("mat") {
        let mut it = rest.chars();
        let c = digit(it.next());
        let r = if it.next() == Some('x') {
            digit(it.next())
        } else {
            c
        };
        (c, r)
    } else if ty.contains("vec") {
        (1, digit(ty.chars().last()))
    } else {
        (1, 1)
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
            buffers.push(array_buffer(gl, values)?);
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

/// Draws `indices` as triangles with the bound vertex array, from an index buffer of their own.
///
/// # Safety
/// A program and a vertex array are bound on the current context.
pub unsafe fn draw_indexed(gl: &glow::Context, indices: &[u32]) -> Result<()> {
    // SAFETY: the caller's; `indices` outlives the upload.
    unsafe {
        let ibo = gl.create_buffer().map_err(gl_failed)?;
        gl.bind_buffer(glow::ELEMENT_ARRAY_BUFFER, Some(ibo));
        gl.buffer_data_u8_slice(
            glow::ELEMENT_ARRAY_BUFFER,
            bytemuck::cast_slice(indices),
            glow::STATIC_DRAW,
        );
        gl.draw_elements(glow::TRIANGLES, indices.len() as i32, glow::UNSIGNED_INT, 0);
        gl.delete_buffer(ibo);
    }
    check(gl, "drawing")
}

/// A vertex stream (four floats a vertex) in a new buffer, left bound to `GL_ARRAY_BUFFER`.
///
/// # Safety
/// On the current context.
pub unsafe fn array_buffer(gl: &glow::Context, values: &[Vec4]) -> Result<glow::Buffer> {
    // SAFETY: the caller's; `values` outlives the upload.
    unsafe {
        let buffer = gl.create_buffer().map_err(gl_failed)?;
        gl.bind_buffer(glow::ARRAY_BUFFER, Some(buffer));
        gl.buffer_data_u8_slice(
            glow::ARRAY_BUFFER,
            bytemuck::cast_slice(values),
            glow::STATIC_DRAW,
        );
        Ok(buffer)
    }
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

pub fn target_of(kind: TextureKind) -> u32 {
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
pub unsafe fn upload(gl: &glow::Context, texels: &Texels, mips: bool) -> Result<glow::Texture> {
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

/// The effect's sampler state as `glTexParameter` sets it on the bound texture; a texture
/// without a mip chain keeps to its one level (`GL_TEXTURE_MAX_LEVEL` 0), complete whatever the
/// min filter, as WebGPU samples it.
///
/// # Safety
/// The texture is bound to `target` on the current context.
unsafe fn sampler(
    gl: &glow::Context,
    target: u32,
    s: &SamplerState,
    kind: TextureKind,
    mips: bool,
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
        gl.tex_parameter_i32(target, glow::TEXTURE_MAX_LEVEL, if mips { 1000 } else { 0 });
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

pub fn compare_func(c: CompareFunction) -> u32 {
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
