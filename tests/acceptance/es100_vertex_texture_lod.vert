// exercises: ES 1.00 vertex-stage lookups that are core there: texture2DLod, texture2DProjLod with vec3 and vec4, textureCubeLod; displacement of a plane by a height map, per-vertex colour from an environment map
#version 100

uniform sampler2D u_height;
uniform samplerCube u_sky;
uniform mat4 u_mvp;
uniform float u_amplitude;

attribute vec3 a_position;
attribute vec3 a_normal;
attribute vec2 a_texcoord;

varying vec3 v_color;
varying vec2 v_uv;

void main()
{
    float h = texture2DLod(u_height, a_texcoord, 0.0).r;
    float hp = texture2DProjLod(u_height, vec3(a_texcoord, 1.0), 1.0).g;
    float hq = texture2DProjLod(u_height, vec4(a_texcoord * 2.0, 0.0, 2.0), 2.0).b;
    vec3 sky = textureCubeLod(u_sky, a_normal + vec3(a_position.xy, 0.0), 0.0).rgb;
    vec3 p = a_position + a_normal * (h - 0.5) * 0.1 * u_amplitude;
    v_color = mix(sky, vec3(h, hp, hq), 0.5);
    v_uv = a_texcoord;
    gl_Position = u_mvp * vec4(p, 1.0);
}
