// exercises: GLSL 1.20 front-to-back ray marching through a slice atlas: texture2D inside a loop that breaks on accumulated opacity from earlier texture reads (divergent: W0030), a helper sampling a 2D-tiled volume
#version 120

uniform sampler2D volumeAtlas; // 8x8 tiles of 64 slices
uniform sampler2D transferFunction;
uniform float stepSize;

varying vec3 rayStart;  // texture space, 0..1
varying vec3 rayDir;

float sampleVolume(vec3 p)
{
    float slice = floor(p.z * 63.0);
    vec2 tile = vec2(mod(slice, 8.0), floor(slice / 8.0));
    return texture2D(volumeAtlas, (tile + p.xy) / 8.0).r;
}

void main()
{
    vec3 p = rayStart;
    vec3 dir = normalize(rayDir) * stepSize;
    vec4 acc = vec4(0.0);
    for (int i = 0; i < 128; i++) {
        float density = sampleVolume(p);
        vec4 c = texture2D(transferFunction, vec2(density, 0.5));
        c.rgb *= c.a;
        acc += (1.0 - acc.a) * c;
        if (acc.a > 0.95)
            break;
        p += dir;
        if (any(lessThan(p, vec3(0.0))) || any(greaterThan(p, vec3(1.0))))
            break;
    }
    gl_FragColor = acc;
}
