// exercises: GLSL 1.10 noise1, noise2, noise3 and noise4 (most drivers return 0, which the spec allows: the results stay in [-1, 1]) added as a small perturbation to a texture coordinate
// pending: E0300 noise1..noise4 are not translated (most drivers return 0): Unknown function 'noise1'
#version 110

uniform sampler2D marble;

varying vec2 uv;

void main()
{
    float n1 = noise1(uv.x * 4.0);
    vec2 n2 = noise2(uv * 4.0);
    vec3 n3 = noise3(vec3(uv, 0.5));
    vec4 n4 = noise4(vec4(uv, 0.5, 0.25));
    vec2 p = uv + 0.02 * (vec2(n1) + n2 + n3.xy + n4.zw);
    gl_FragColor = vec4(texture2D(marble, p).rgb, 1.0);
}
