// exercises: ES 1.00 normal mapping in tangent space, two sampler2D, Blinn specular, precision mediump float
#version 100
precision mediump float;

uniform sampler2D u_diffuse;
uniform sampler2D u_normalMap;
uniform float u_shininess;

varying vec2 v_uv;
varying vec3 v_lightTS;
varying vec3 v_viewTS;

void main()
{
    vec3 n = normalize(texture2D(u_normalMap, v_uv).rgb * 2.0 - 1.0);
    vec3 l = normalize(v_lightTS);
    vec3 h = normalize(l + normalize(v_viewTS));
    vec3 albedo = texture2D(u_diffuse, v_uv).rgb;
    float diff = max(dot(n, l), 0.0);
    float spec = pow(max(dot(n, h), 0.0), u_shininess);
    gl_FragColor = vec4(albedo * (0.1 + diff) + vec3(0.25 * spec), 1.0);
}
