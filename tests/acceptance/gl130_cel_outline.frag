// exercises: GLSL 1.30 toon shading with a constant array of band thresholds walked in a loop, soft band edges with smoothstep, an outline term from N.V, uniform int selecting the number of bands
#version 130

const float thresholds[4] = float[4](0.95, 0.6, 0.3, 0.05);
const float tones[4] = float[4](1.0, 0.75, 0.5, 0.25);

uniform vec3 baseColor;
uniform int bands;

in vec3 normal;
in vec3 viewVec;
out vec4 fragColor;

void main()
{
    vec3 n = normalize(normal - 0.5 + vec3(0.0, 0.0, 0.8));
    vec3 l = normalize(vec3(0.5, 0.7, 0.6));
    float d = max(dot(n, l), 0.0);
    float tone = 0.15;
    for (int i = 3; i >= 0; i--) {
        if (i > bands)
            continue;
        tone = mix(tone, tones[i], smoothstep(thresholds[i] - 0.03, thresholds[i] + 0.03, d));
    }
    float nv = dot(n, normalize(viewVec - 0.5 + vec3(0.0, 0.0, 1.0)));
    float outline = smoothstep(0.15, 0.3, nv);
    fragColor = vec4(baseColor * tone * outline + vec3(0.02), 1.0);
}
