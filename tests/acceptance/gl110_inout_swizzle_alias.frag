// exercises: GLSL 1.10 inout and out arguments bound to multi-component swizzles (q.wy, c.zx: copied in, then written back component by component), an inout argument aliased by an in argument naming the same variable (the in value is copied before the call), out parameters to whole locals, a void function with several outs
#version 110

varying vec3 color;
varying vec2 uv;

void swapPair(inout vec2 p)
{
    p = p.yx;
}

void splitUv(in vec2 p, out vec2 scaled, out float len)
{
    scaled = p * vec2(0.8, 0.6);
    len = length(p) * 0.5;
}

void addTo(inout float x, float y)
{
    x = x + y;
}

void main()
{
    vec3 c = color;
    vec2 scaled;
    float len;
    splitUv(uv, scaled, len);
    c.zx = scaled;                           // written through a swizzle after the call
    vec2 pair = vec2(0.2, 0.7);
    swapPair(pair);                          // (0.7, 0.2)
    vec4 q = vec4(0.1, 0.2, 0.3, 0.4);
    swapPair(q.wy);                          // q = (0.1, 0.4, 0.3, 0.2)
    swapPair(c.zx);                          // c.z and c.x trade places
    float self = 0.25;
    addTo(self, self);                       // 0.5

    vec3 outColor = c * 0.6 + vec3(pair.x, q.y, q.w) * 0.3 + vec3(len * 0.2);
    gl_FragColor = vec4(clamp(outColor * self * 1.6, 0.0, 1.0), 1.0);
}
