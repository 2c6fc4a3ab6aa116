// exercises: #version 410 core post-processing on a full-screen quad: sepia tone via a mat3 colour matrix (column-major constructor), a smooth vignette from distance to the centre, contrast around mid-grey, mix() by a uniform strength
#version 410 core
uniform sampler2D screenTexture;
uniform float strength;

in vec2 TexCoords;
out vec4 FragColor;

const mat3 sepia = mat3(0.393, 0.349, 0.272,    // first column: contribution of red
                        0.769, 0.686, 0.534,
                        0.189, 0.168, 0.131);

void main()
{
    vec3 color = texture(screenTexture, TexCoords).rgb;
    vec3 toned = min(sepia * color, vec3(1.0));
    vec3 graded = mix(color, toned, strength);
    graded = (graded - 0.5) * 1.15 + 0.5;
    float d = distance(TexCoords, vec2(0.5));
    float vignette = 1.0 - smoothstep(0.3, 0.75, d);
    FragColor = vec4(clamp(graded, 0.0, 1.0) * mix(0.4, 1.0, vignette), 1.0);
}
