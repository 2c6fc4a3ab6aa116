#version 150
// ---------------------------------------------------------------------------
// multitexture.frag -- blend baseMap and detailMap by a sine of model z.
//
//   a = baseMap(uv)
//   b = detailMap(uv * detailScale)      the detail image tiles more densely
//   w = 0.5 + 0.5 * sin(z * frequency)   remaps sin's [-1, 1] to [0, 1]
//   colour = mix(a, b, w) = a * (1 - w) + b * w
//
// mix() is linear interpolation: w = 0 gives pure base, w = 1 pure detail.
// One band (base -> detail -> base) spans 2*pi/frequency model units in z.
// detailScale > 1 repeats the detail image; its sampler uses Repeat.
// ---------------------------------------------------------------------------

in vec2 uv;
in vec3 modelPosition;

uniform sampler2D baseMap;
uniform sampler2D detailMap;
uniform float frequency;     // radians per model unit along z
uniform float detailScale;   // tiling factor of the detail map

out vec4 fragColor;

void main()
{
    vec4 a = texture(baseMap, uv);
    vec4 b = texture(detailMap, uv * detailScale);
    float w = 0.5 + 0.5 * sin(modelPosition.z * frequency);
    fragColor = vec4(mix(a, b, w).rgb, 1.0);
}
