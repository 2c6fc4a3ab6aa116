// exercises: GLSL 1.40 bloom composite: bright-pass with a soft knee (smoothstep on luminance), a small mip-chain bloom from textureLod at LODs 1..3, Reinhard tone mapping, gamma with pow on positive values
#version 140

uniform sampler2D hdrScene;
uniform float exposure;
uniform float threshold;

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 hdr = texture(hdrScene, uv).rgb * (1.0 + exposure);
    vec3 bloom = vec3(0.0);
    for (int lod = 1; lod <= 3; lod++) {
        vec3 s = textureLod(hdrScene, uv, float(lod)).rgb;
        float l = dot(s, vec3(0.2126, 0.7152, 0.0722));
        bloom += s * smoothstep(threshold, threshold + 0.3, l) / float(lod);
    }
    vec3 c = hdr + bloom * 0.6;
    c = c / (c + vec3(1.0));
    fragColor = vec4(pow(c, vec3(1.0 / 2.2)), 1.0);
}
