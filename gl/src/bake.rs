//! The rendered textures a GL program draws with programs of its own rather than the scene's
//! effects: a shadow map's depth (every caster, depth only, both faces) and a light map (an
//! object drawn in its light-map layout, each texel lit as the surface point it stands for —
//! the ambient term plus each light's diffuse term — then dilated two texels into the gutters,
//! so that filtering at a face's edge reads the face's own light).
//!
//! Consumes the objects' meshes, the light's view or the scene's lights; produces the maps'
//! base levels in the bound targets.

use effectc_compiler::effect::AttributeSemantic;
use glam::{Mat3, Mat4, Vec3};
use glow::HasContext;

use crate::context::Context;
use crate::draw::{Object, check, gl_failed};
use crate::error::{Error, Result};
use crate::target::RenderTexture;

const DEPTH_VERTEX: &str = "#version 330
layout(location = 0) in vec4 position;
uniform mat4 modelToClip;
void main() { gl_Position = modelToClip * vec4(position.xyz, 1.0); }
";
const DEPTH_FRAGMENT: &str = "#version 330
void main() {}
";

// Row 0 of the map is light-map v = 0, GL's bottom row.
const BAKE_VERTEX: &str = "#version 330
layout(location = 0) in vec4 position;
layout(location = 1) in vec4 normal;
layout(location = 2) in vec4 spot;
uniform mat4 modelToWorld;
uniform mat3 normalToWorld;
out vec3 world;
out vec3 worldNormal;
void main() {
    world = (modelToWorld * vec4(position.xyz, 1.0)).xyz;
    worldNormal = normalToWorld * normal.xyz;
    gl_Position = vec4(spot.x * 2.0 - 1.0, spot.y * 2.0 - 1.0, 0.0, 1.0);
}
";
const BAKE_FRAGMENT: &str = "#version 330
in vec3 world;
in vec3 worldNormal;
uniform vec3 lightPosition[2];
uniform vec3 lightColor[2];
uniform vec3 ambient;
out vec4 baked;
void main() {
    vec3 n = normalize(worldNormal);
    vec3 e = ambient;
    for (int i = 0; i < 2; i++) {
        vec3 l = normalize(lightPosition[i] - world);
        e += max(dot(n, l), 0.0) * lightColor[i];
    }
    baked = vec4(e, 1.0);
}
";
const FILL_VERTEX: &str = "#version 330
void main() {
    vec2 uv = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    gl_Position = vec4(uv * 2.0 - 1.0, 0.0, 1.0);
}
";
// An empty texel takes the mean of the covered ones within two texels.
const FILL_FRAGMENT: &str = "#version 330
uniform sampler2D baked;
out vec4 filled;
void main() {
    ivec2 size = textureSize(baked, 0);
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 own = texelFetch(baked, p, 0);
    if (own.a > 0.0) { filled = vec4(own.rgb, 1.0); return; }
    vec4 sum = vec4(0.0);
    for (int dy = -2; dy <= 2; dy++) {
        for (int dx = -2; dx <= 2; dx++) {
            vec4 t = texelFetch(baked, clamp(p + ivec2(dx, dy), ivec2(0), size - 1), 0);
            sum += vec4(t.rgb * t.a, t.a);
        }
    }
    filled = sum.a > 0.0 ? vec4(sum.rgb / sum.a, 1.0) : vec4(0.0, 0.0, 0.0, 1.0);
}
";

fn link(gl: &glow::Context, name: &str, vertex: &str, fragment: &str) -> Result<glow::Program> {
    crate::program::link(
        gl,
        name,
        &crate::program::Sources {
            vertex: vertex.into(),
            fragment: fragment.into(),
        },
    )
}

/// A stream of `o` as a vertex buffer on `location` (four floats a vertex).
///
/// # Safety
/// A vertex array is bound on the current context.
unsafe fn stream(
    gl: &glow::Context,
    o: &Object,
    semantic: AttributeSemantic,
    location: u32,
) -> Result<Option<glow::Buffer>> {
    let Some((_, values)) = o.streams.iter().find(|(s, _)| *s == semantic) else {
        return Ok(None);
    };
    // SAFETY: the caller's.
    unsafe {
        let buffer = crate::draw::array_buffer(gl, values)?;
        gl.enable_vertex_attrib_array(location);
        gl.vertex_attrib_pointer_f32(location, 4, glow::FLOAT, false, 16, 0);
        Ok(Some(buffer))
    }
}

/// Draws `o`'s triangles with the current program, its streams on the given locations.
///
/// # Safety
/// A program is current on the current context.
unsafe fn triangles(
    gl: &glow::Context,
    o: &Object,
    streams: &[(AttributeSemantic, u32)],
) -> Result<()> {
    // SAFETY: the caller's.
    unsafe {
        let vao = gl.create_vertex_array().map_err(gl_failed)?;
        gl.bind_vertex_array(Some(vao));
        let mut buffers = Vec::new();
        for (semantic, location) in streams {
            buffers.extend(stream(gl, o, *semantic, *location)?);
        }
        crate::draw::draw_indexed(gl, &o.indices)?;
        gl.bind_vertex_array(None);
        gl.delete_vertex_array(vao);
        for b in buffers {
            gl.delete_buffer(b);
        }
    }
    check(gl, "drawing a rendered texture's triangles")
}

/// The depth of `casters` seen through `world_to_clip` (WebGPU's depth range, which
/// `glClipControl` is set to) into the bound depth framebuffer.
///
/// # Errors
/// A GL call failed.
pub fn shadow_map(
    ctx: &Context,
    casters: &[usize],
    objects: &[Object],
    world_to_clip: Mat4,
) -> Result<()> {
    let gl = &ctx.gl;
    let program = link(gl, "shadow map", DEPTH_VERTEX, DEPTH_FRAGMENT)?;
    // SAFETY: GL calls on the current context with objects made here.
    unsafe {
        (ctx.legacy.clip_control)(glow::LOWER_LEFT, glow::ZERO_TO_ONE);
        gl.clear_depth(1.0);
        gl.depth_mask(true);
        gl.clear(glow::DEPTH_BUFFER_BIT);
        gl.enable(glow::DEPTH_TEST);
        gl.depth_func(glow::LESS);
        // Both sides cast, as the runtime's shadow maps.
        gl.disable(glow::CULL_FACE);
        gl.disable(glow::BLEND);
        gl.use_program(Some(program));
        let at = gl.get_uniform_location(program, "modelToClip");
        for &i in casters {
            let Some(o) = objects.get(i) else { continue };
            let m = world_to_clip * o.model;
            gl.uniform_matrix_4_f32_slice(at.as_ref(), false, &m.to_cols_array());
            triangles(gl, o, &[(AttributeSemantic::Position, 0)])?;
        }
        gl.use_program(None);
        gl.delete_program(program);
    }
    check(gl, "drawing a shadow map")
}

/// `o`'s light map baked into `target`'s base level: ambient plus each light's diffuse term at
/// the surface point each texel stands for, dilated into the gutters.
///
/// # Errors
/// A GL call failed.
pub fn light_map(
    ctx: &Context,
    o: &Object,
    target: &RenderTexture,
    ambient: Vec3,
    lights: &[(Vec3, Vec3); 2],
) -> Result<()> {
    let gl = &ctx.gl;
    let bake = link(gl, "light-map bake", BAKE_VERTEX, BAKE_FRAGMENT)?;
    let fill = link(gl, "light-map fill", FILL_VERTEX, FILL_FRAGMENT)?;
    let (w, h) = (target.width as i32, target.height as i32);
    // SAFETY: GL calls on the current context with objects made here.
    unsafe {
        // Pass 1: the lit texels, linear and unclamped, coverage in alpha.
        let baked = gl.create_texture().map_err(gl_failed)?;
        gl.bind_texture(glow::TEXTURE_2D, Some(baked));
        gl.tex_image_2d(
            glow::TEXTURE_2D,
            0,
            glow::RGBA16F as i32,
            w,
            h,
            0,
            glow::RGBA,
            glow::FLOAT,
            glow::PixelUnpackData::Slice(None),
        );
        gl.tex_parameter_i32(
            glow::TEXTURE_2D,
            glow::TEXTURE_MIN_FILTER,
            glow::NEAREST as i32,
        );
        gl.tex_parameter_i32(
            glow::TEXTURE_2D,
            glow::TEXTURE_MAG_FILTER,
            glow::NEAREST as i32,
        );
        gl.bind_texture(glow::TEXTURE_2D, None);
        let fb = gl.create_framebuffer().map_err(gl_failed)?;
        gl.bind_framebuffer(glow::FRAMEBUFFER, Some(fb));
        gl.framebuffer_texture_2d(
            glow::FRAMEBUFFER,
            glow::COLOR_ATTACHMENT0,
            glow::TEXTURE_2D,
            Some(baked),
            0,
        );
        if gl.check_framebuffer_status(glow::FRAMEBUFFER) != glow::FRAMEBUFFER_COMPLETE {
            return Err(Error::Gl {
                code: 0,
                during: "making the light-map bake's framebuffer (incomplete)".into(),
            });
        }
        gl.viewport(0, 0, w, h);
        gl.clear_color(0.0, 0.0, 0.0, 0.0);
        gl.clear(glow::COLOR_BUFFER_BIT);
        gl.disable(glow::DEPTH_TEST);
        gl.disable(glow::CULL_FACE);
        gl.disable(glow::BLEND);
        gl.use_program(Some(bake));
        let at = |name: &str| gl.get_uniform_location(bake, name);
        gl.uniform_matrix_4_f32_slice(at("modelToWorld").as_ref(), false, &o.model.to_cols_array());
        let normal = Mat3::from_mat4(o.model).inverse().transpose();
        gl.uniform_matrix_3_f32_slice(at("normalToWorld").as_ref(), false, &normal.to_cols_array());
        let positions: Vec<f32> = lights.iter().flat_map(|l| l.0.to_array()).collect();
        let colours: Vec<f32> = lights.iter().flat_map(|l| l.1.to_array()).collect();
        gl.uniform_3_f32_slice(at("lightPosition").as_ref(), &positions);
        gl.uniform_3_f32_slice(at("lightColor").as_ref(), &colours);
        gl.uniform_3_f32_slice(at("ambient").as_ref(), &ambient.to_array());
        triangles(
            gl,
            o,
            &[
                (AttributeSemantic::Position, 0),
                (AttributeSemantic::Normal, 1),
                (AttributeSemantic::TexCoord1, 2),
            ],
        )?;

        // Pass 2: dilated into the map's base level.
        target.bind(gl, 0)?;
        gl.use_program(Some(fill));
        gl.active_texture(glow::TEXTURE0);
        gl.bind_texture(glow::TEXTURE_2D, Some(baked));
        gl.uniform_1_i32(gl.get_uniform_location(fill, "baked").as_ref(), 0);
        let vao = gl.create_vertex_array().map_err(gl_failed)?;
        gl.bind_vertex_array(Some(vao));
        gl.draw_arrays(glow::TRIANGLES, 0, 3);
        gl.bind_vertex_array(None);
        gl.delete_vertex_array(vao);
        gl.bind_texture(glow::TEXTURE_2D, None);
        gl.use_program(None);
        gl.delete_program(bake);
        gl.delete_program(fill);
        gl.delete_framebuffer(fb);
        gl.delete_texture(baked);
    }
    check(gl, "baking a light map")
}
