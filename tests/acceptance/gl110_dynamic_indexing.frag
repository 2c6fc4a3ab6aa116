// exercises: GLSL 1.10 dynamic indexing: vector components read and written by a loop counter (v[i]), matrix columns and elements by a variable (m[i][j]), a local array indexed by an int computed from a varying (kept in range), a uniform array indexed by that int, a function result swizzled (f().zyx) and indexed
#version 110

uniform vec3 palette[4];

varying vec2 uv;
varying vec3 color;

vec3 warm(vec3 c) { return c * vec3(1.0, 0.8, 0.6); }

void main()
{
    vec4 v = vec4(color, 0.5);
    for (int i = 0; i < 4; i++)
        v[i] = v[i] * 0.5 + float(i) * 0.1;       // dynamic component write

    mat3 m = mat3(0.9, 0.1, 0.0, 0.1, 0.8, 0.1, 0.0, 0.2, 0.7);
    vec3 diag = vec3(0.0);
    for (int i = 0; i < 3; i++)
        diag[i] = m[i][i] + m[i][2 - i] * 0.1;    // column and element by variable

    float ramp[4];
    ramp[0] = 0.1; ramp[1] = 0.4; ramp[2] = 0.6; ramp[3] = 0.9;
    int k = int(clamp(uv.x * 4.0, 0.0, 3.0));     // 0..3
    vec3 swatch = palette[k] + vec3(ramp[k]) * 0.3;

    vec3 w = warm(color).zyx;
    float pick = warm(color)[k - (k / 3) * 3];

    vec3 c = v.rgb * 0.4 + diag * 0.2 + swatch * 0.2 + w * 0.1 + vec3(pick * 0.1);
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
