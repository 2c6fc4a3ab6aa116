// exercises: GLSL 1.40 screen-door LOD cross-fade: texture() inside branches on a varying fade factor (divergent, W0030), discard on a Bayer-pattern threshold computed from gl_FragCoord
#version 140

uniform sampler2D nearMap;
uniform sampler2D farMap;

in vec2 texCoord;
in float lodFade; // 0 near .. 1 far

out vec4 fragColor;

void main()
{
    vec2 cell = mod(floor(gl_FragCoord.xy), 2.0);
    float bayer = (cell.x * 2.0 + cell.y * 3.0 - 2.0 * cell.x * cell.y) * 0.25 + 0.125;
    vec4 c;
    if (lodFade < 0.01) {
        c = texture(nearMap, texCoord);
    } else if (lodFade > 0.99) {
        c = texture(farMap, texCoord);
    } else {
        if (bayer > lodFade)
            c = texture(nearMap, texCoord);
        else
            c = texture(farMap, texCoord);
    }
    fragColor = c;
}
