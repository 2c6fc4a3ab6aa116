// exercises: GLSL 1.20 the ?: operator on aggregate types: selecting between two structs, between two arrays, between two matrices, and between two vectors with a bool from a varying comparison; members of the selected struct and elements of the selected array read afterwards
#version 120

varying vec2 uv;

struct Tone { vec3 tint; float gain; };

void main()
{
    Tone warm = Tone(vec3(1.0, 0.7, 0.4), 0.9);
    Tone cool = Tone(vec3(0.4, 0.7, 1.0), 0.7);
    bool left = uv.x < 0.5;
    Tone t = left ? warm : cool;
    float a[2] = float[2](0.2, 0.4);
    float b[2] = float[2](0.6, 0.8);
    float pick[2] = uv.y < 0.5 ? a : b;
    mat2 m = left ? mat2(1.0) : mat2(0.0, 1.0, 1.0, 0.0);
    vec2 p = m * uv;
    vec3 col = t.tint * t.gain * (0.5 + 0.5 * p.x) + vec3(pick[0], pick[1], p.y) * 0.3;
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
