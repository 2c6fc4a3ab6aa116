// exercises: GLSL 1.10 vector constructors from one bool (a splat with conversion: ivec2(b), vec4(b)), a bool from any() of a bvec2 with a constant component fed to vec4(), swizzles of the converted vectors
// pending: E0301 a vector constructor from one bool is not splatted: ivec2(b) comes out as a scalar int (naga: The type of [17] doesn't match the type stored in [18]; ivec2(b).y: Can't lookup field), and vec4(any(bvec2(b, false))) fails the same way while vec4(any(bvec2(false, b))) passes
#version 110

uniform sampler2D tex;

varying vec2 uv;

void main()
{
    bool right = uv.x > 0.5;
    bool top = uv.y > 0.5;
    ivec2 mirror = ivec2(right);                     // (1, 1) or (0, 0)
    vec4 mask = vec4(any(bvec2(top, false)));        // 1.0 everywhere top is true
    vec2 flipped = mix(uv, 1.0 - uv, vec2(mirror.yx));
    vec3 c = texture2D(tex, flipped).rgb;
    gl_FragColor = vec4(c * (0.7 + 0.3 * mask.rgb), 1.0);
}
