#version 300 es
// exercises: ESSL 3.00 vertex-stage textureLod and texture() (water surface displaced by two scrolling normal/height maps), textureSize in the vertex stage, layout(location) inputs, uniform float time
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec2 a_uv;

uniform sampler2D u_waveA;
uniform sampler2D u_waveB;
uniform mat4 u_viewProjection;
uniform float u_time;
uniform float u_amplitude;

out vec2 v_uv;
out vec3 v_worldPos;
out float v_crest;

void main() {
    vec2 uvA = a_uv + vec2(0.03, 0.01) * u_time;
    vec2 uvB = a_uv * 1.7 - vec2(0.02, 0.04) * u_time;
    float hA = textureLod(u_waveA, uvA, 0.0).a;
    float hB = texture(u_waveB, uvB).a;
    ivec2 size = textureSize(u_waveA, 0);
    float h = (hA + hB - 1.0) * u_amplitude * (float(size.x) / 256.0);
    vec3 p = a_position + vec3(0.0, h, 0.0);
    v_uv = a_uv;
    v_worldPos = p;
    v_crest = clamp(h / u_amplitude, 0.0, 1.0);
    gl_Position = u_viewProjection * vec4(p, 1.0);
}
