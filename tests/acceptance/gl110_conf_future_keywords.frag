// exercises: GLSL 1.10 identifiers that only became keywords in later versions: flat, smooth, noperspective, centroid, uint, sample, patch, subroutine, coherent, readonly as variable, function, struct and struct member names
#version 110

uniform sampler2D tex;
varying vec2 uv;

struct patch { float flat; float smooth; };

float noperspective(float centroid) { return centroid * 0.5; }

void main()
{
    float centroidValue = uv.x;
    float uint = uv.y;
    float subroutine = 0.25;
    float coherent = 0.5;
    float readonly = 0.125;
    float sample = 0.75;
    patch l = patch(centroidValue, uint);
    vec3 col = texture2D(tex, uv).rgb * coherent;
    col += vec3(noperspective(l.flat), l.smooth * sample, subroutine + readonly);
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
