// exercises: GLSL 1.10 identifiers that only became keywords in later versions: flat, smooth, noperspective, centroid, invariant, uint, layout, precision, highp, lowp, sample (case, in, out, inout are already reserved or keywords in 1.10, so they are not used), as variable, function and struct member names
// pending: E0010 GLSL syntax error: unexpected type qualifier `layout`, expected an identifier or `{` (layout is an identifier in 1.10); invariant and precision are refused as identifiers too
#version 110

uniform sampler2D tex;
varying vec2 uv;

struct layout { float flat; float smooth; };

float noperspective(float centroid) { return centroid * 0.5; }

void main()
{
    float invariant = uv.x;
    float uint = uv.y;
    float precision = 0.25;
    float highp = 0.5;
    float lowp = 0.125;
    float sample = 0.75;
    layout l = layout(invariant, uint);
    vec3 col = texture2D(tex, uv).rgb * highp;
    col += vec3(noperspective(l.flat), l.smooth * sample, precision + lowp);
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
