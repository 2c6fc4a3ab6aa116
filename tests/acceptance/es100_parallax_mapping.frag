// exercises: ES 1.00 fragment shader for offset parallax mapping: height from texture2D alpha/red, uv offset along the tangent-space view vector, normal from a normal map unpacked with *2-1, Blinn-Phong in tangent space
#version 100
precision highp float;

uniform sampler2D u_diffuseMap;
uniform sampler2D u_normalMap;
uniform sampler2D u_heightMap;
uniform float u_heightScale;

varying vec2 v_uv;
varying vec3 v_viewTS;
varying vec3 v_lightTS;

void main()
{
    vec3 v = normalize(v_viewTS + vec3(0.0, 0.0, 0.01));
    float h = texture2D(u_heightMap, v_uv).r;
    vec2 uv = v_uv + v.xy / max(v.z, 0.2) * (h * 0.012 * u_heightScale - 0.005);
    vec3 n = normalize(texture2D(u_normalMap, uv).rgb * 2.0 - 1.0 + vec3(0.0, 0.0, 1.0));
    vec3 l = normalize(v_lightTS + vec3(0.0, 0.0, 0.01));
    vec3 halfV = normalize(l + v);
    float diff = max(dot(n, l), 0.0);
    float spec = pow(max(dot(n, halfV), 0.0), 24.0);
    vec3 albedo = texture2D(u_diffuseMap, uv).rgb;
    gl_FragColor = vec4(albedo * (0.2 + 0.8 * diff) + vec3(0.25 * spec), 1.0);
}
