// exercises: GLSL 1.10 reading gl_FragColor back after writing it: component writes, compound assignment on the built-in output (gl_FragColor.rgb *= ...), a swizzled write to its alpha, as old multi-step shaders did
#version 110

uniform sampler2D baseMap;
uniform float gain;

varying vec2 uv;
varying vec3 tint;

void main()
{
    gl_FragColor = texture2D(baseMap, uv);
    gl_FragColor.rgb *= tint + 0.3;
    gl_FragColor.rg += vec2(0.05 * gain);
    gl_FragColor = clamp(gl_FragColor, 0.0, 1.0);
    gl_FragColor.a = 1.0;
    if (gl_FragColor.r > 2.0)
        gl_FragColor = vec4(1.0, 0.0, 1.0, 1.0);    // never: red was just clamped
}
