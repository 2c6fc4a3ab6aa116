// exercises: ES 1.00 gloss map from diffuse alpha channel, Blinn half vector, precision highp float default
#version 100
precision highp float;

uniform sampler2D u_diffuseGloss; // rgb = diffuse, a = gloss
uniform vec3 u_lightDir;
uniform vec3 u_specularColor;

varying vec3 v_normal;
varying vec3 v_viewDir;
varying vec2 v_uv;

void main()
{
    vec4 tex = texture2D(u_diffuseGloss, v_uv);
    vec3 n = normalize(v_normal);
    vec3 l = normalize(u_lightDir);
    vec3 h = normalize(l + normalize(v_viewDir));
    float diff = max(dot(n, l), 0.0);
    float spec = pow(max(dot(n, h), 0.0), 8.0 + tex.a * 120.0) * tex.a;
    gl_FragColor = vec4(tex.rgb * diff + u_specularColor * spec, 1.0);
}
