// exercises: GLSL 1.20 post-processing on a full-screen quad: sepia tone matrix (mat3 built from rows then transposed), luminance, vignette by distance from the centre, film-style contrast curve with smoothstep
#version 120

uniform sampler2D sceneTex;
uniform float sepiaAmount;

varying vec2 texCoord;

void main()
{
    vec3 c = texture2D(sceneTex, texCoord).rgb;
    mat3 sepiaRows = mat3(0.393, 0.769, 0.189,
                          0.349, 0.686, 0.168,
                          0.272, 0.534, 0.131);
    vec3 sepia = transpose(sepiaRows) * c;           // rows written as columns, so transpose
    vec3 toned = mix(c, min(sepia, 1.0), sepiaAmount);
    toned = smoothstep(0.0, 1.0, toned);             // S-curve contrast
    float vignette = 1.0 - smoothstep(0.3, 0.75, distance(texCoord, vec2(0.5)));
    gl_FragColor = vec4(toned * (0.4 + 0.6 * vignette), 1.0);
}
