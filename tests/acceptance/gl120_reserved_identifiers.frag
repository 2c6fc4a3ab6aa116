// exercises: GLSL 1.20 identifiers that later GLSL made keywords: sample, patch, precise, buffer, shared, smooth, layout, flat (as variables, a function and a parameter), texture2D on a sampler named `buffer`
#version 120

uniform sampler2D buffer;   // a G-buffer channel
uniform float precise;      // edge threshold
uniform vec2 texelSize;

varying vec2 uv;

vec4 sample(vec2 at)
{
    return texture2D(buffer, at);
}

float luminance(vec3 patch)
{
    return dot(patch, vec3(0.299, 0.587, 0.114));
}

void main()
{
    vec4 shared = sample(uv);
    float layout = luminance(sample(uv + vec2(texelSize.x, 0.0)).rgb) - luminance(shared.rgb);
    float flat = luminance(sample(uv + vec2(0.0, texelSize.y)).rgb) - luminance(shared.rgb);
    float smooth = smoothstep(precise, precise * 2.0, length(vec2(layout, flat)));
    gl_FragColor = vec4(mix(shared.rgb, vec3(0.0), smooth), shared.a);
}
