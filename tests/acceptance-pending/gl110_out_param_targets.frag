// exercises: GLSL 1.10 out and inout arguments bound to swizzles (c.zx), vector components, array elements and struct members, copy-in/copy-out semantics (an inout parameter that is also read through another argument), a function called in a loop on array elements
// pending: E0302 an out argument that is one vector component (splitUv(uv, c.z, c.x)) gives WGSL that takes the address of a vector component; an out/inout argument that is an array element (taps[i]) or a struct member (s.color) panics in naga (E0901: Expression [N] is not cached!)
#version 110

struct Sample {
    vec3 color;
    float weight;
};

varying vec3 color;
varying vec2 uv;

void splitUv(in vec2 p, out float u, out float v)
{
    u = p.x * 0.8;
    v = p.y * 0.6;
}

void swapPair(inout vec2 p)
{
    p = p.yx;
}

void accumulate(inout vec3 sum, vec3 value, float w)
{
    sum += value * w;
}

void addTo(inout float x, float y)
{
    x = x + y;     // y was copied in before x changes, even when both name one variable
}

void main()
{
    vec3 c = color;
    splitUv(uv, c.z, c.x);                   // out to components through a swizzle's parts
    vec2 pair = vec2(0.2, 0.7);
    swapPair(pair);                          // (0.7, 0.2)
    vec4 q = vec4(0.1, 0.2, 0.3, 0.4);
    swapPair(q.wy);                          // q = (0.1, 0.4, 0.3, 0.2)

    float taps[3];
    taps[0] = 0.2; taps[1] = 0.3; taps[2] = 0.5;
    for (int i = 0; i < 3; i++)
        addTo(taps[i], 0.1 * float(i));      // out to an array element

    Sample s = Sample(vec3(0.0), 0.5);
    accumulate(s.color, c, s.weight);        // inout to a struct member
    float self = 0.25;
    addTo(self, self);                       // 0.5

    vec3 outColor = s.color + vec3(pair.x, q.y, q.w) * 0.3 + vec3(taps[0], taps[1], taps[2]) * 0.2;
    gl_FragColor = vec4(clamp(outColor * self * 1.6, 0.0, 1.0), 1.0);
}
