// exercises: GLSL 3.30 discard at the top level of main guarded by a uniform (never taken with the given value), discard in a helper function called from main, discard after the only implicit-LOD lookup (so every derivative comes first), code after a discard in the same block unreachable, a cut-out disc shaped by smoothstep
#version 330 core

uniform sampler2D tex;
uniform float cutoff;
in vec2 uv;
out vec4 fragColor;

void clip(float coverage)
{
    if (coverage < 0.5)
        discard;
}

void main()
{
    vec4 t = texture(tex, uv);               // before any discard
    if (cutoff > 2.0) {
        discard;                             // uniform, never taken
        fragColor = vec4(1.0, 0.0, 1.0, 1.0);
    }
    float r = length(uv - vec2(0.5));
    float coverage = 1.0 - smoothstep(0.38, 0.42, r);
    clip(coverage);
    fragColor = vec4(t.rgb * coverage + vec3(0.1, 0.05, 0.0), 1.0);
}
