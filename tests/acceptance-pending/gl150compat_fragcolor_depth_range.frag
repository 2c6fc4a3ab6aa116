// exercises: #version 150 compatibility fragment stage writing gl_FragColor with user `in` varyings, gl_DepthRange.near/far/diff, gl_FragCoord.z mapped through the depth range, texture() on a sampler2D
// pending: E0300 GLSL error: Unknown variable: gl_DepthRange
#version 150 compatibility

uniform sampler2D tex;

in vec2 uv;
in vec3 shade;

void main()
{
    float d = (gl_FragCoord.z - gl_DepthRange.near) / max(gl_DepthRange.diff, 1e-4);
    vec3 c = texture(tex, uv).rgb * shade;
    c = mix(c, vec3(d), 0.2 * gl_DepthRange.far);
    gl_FragColor = vec4(c, 1.0);
}
