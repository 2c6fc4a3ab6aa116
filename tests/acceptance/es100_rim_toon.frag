// exercises: ES 1.00 fragment shader of a rim-lit toon pair: quantised diffuse bands with smoothstep edges, rim term from the view vector, specular blob, texture2D albedo, lowp colour output
#version 100
precision mediump float;

uniform sampler2D u_albedo;
uniform vec3 u_lightDir;
uniform vec3 u_rimColor;
uniform float u_rimPower;

varying vec3 v_normal;
varying vec3 v_viewPos;
varying vec2 v_uv;

void main()
{
    vec3 n = normalize(v_normal + vec3(0.0, 0.0, 1e-3));
    vec3 v = normalize(-v_viewPos + vec3(0.0, 0.0, 1e-3));
    vec3 l = normalize(u_lightDir + vec3(0.2, 0.3, 0.6));
    float nl = dot(n, l) * 0.5 + 0.5 + (v_uv.x - 0.5) * 0.6;
    float bands = 0.3 + 0.35 * smoothstep(0.3, 0.35, nl) + 0.35 * smoothstep(0.65, 0.7, nl);
    float rim = pow(1.0 - max(dot(n, v), 0.0) + v_uv.y * 0.3, 1.0 + u_rimPower * 2.0);
    vec3 h = normalize(l + v);
    float spec = smoothstep(0.9, 0.92, dot(n, h) - (1.0 - v_uv.y) * 0.2);
    lowp vec3 c = texture2D(u_albedo, v_uv).rgb * bands + u_rimColor * rim * 0.5 + vec3(spec * 0.3);
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
