// exercises: ES 1.00 fragment side of a projective-texturing pair: texture2DProj with a vec4 coordinate, back-projection suppressed with a smoothstep on q instead of a branch, spotlight cone from the projective xy, Lambert term
#version 100
precision mediump float;

uniform sampler2D u_cookie;
uniform sampler2D u_albedo;

varying vec4 v_projCoord;
varying vec3 v_normal;
varying vec3 v_toLight;
varying vec2 v_uv;

void main() {
    vec4 cookie = texture2DProj(u_cookie, v_projCoord);
    float front = smoothstep(0.0, 0.05, v_projCoord.w);
    vec2 st = v_projCoord.xy / max(abs(v_projCoord.w), 1e-3) - 0.5;
    float cone = 1.0 - smoothstep(0.3, 0.5, length(st));
    float ndl = max(dot(normalize(v_normal + vec3(0.0, 0.0, 1e-3)), normalize(v_toLight + vec3(0.0, 0.0, 1e-3))), 0.0);
    vec3 base = texture2D(u_albedo, v_uv).rgb;
    vec3 c = base * (0.25 + ndl * (0.35 + 0.65 * cookie.rgb * cone * front));
    gl_FragColor = vec4(c, 1.0);
}
