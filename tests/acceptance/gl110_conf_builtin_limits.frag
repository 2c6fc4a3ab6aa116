// exercises: GLSL 1.10 built-in constants gl_MaxTextureCoords and gl_MaxLights, compared only against their guaranteed minimums (2 and 8; the exact values are the implementation's), used in a loop condition and through min() on floats (1.10 has no int min)
#version 110

uniform sampler2D tex;
varying vec2 uv;

void main()
{
    bool ok = gl_MaxTextureCoords >= 2 && gl_MaxLights >= 8;
    vec3 acc = vec3(0.0);
    for (int i = 0; i < 2; i++) {
        if (i < gl_MaxTextureCoords)
            acc += texture2D(tex, uv + vec2(float(i) * 0.03, 0.0)).rgb * 0.5;
    }
    float lights = min(float(gl_MaxLights), 8.0) / 8.0;
    vec3 col = acc * lights;
    gl_FragColor = vec4(ok ? col : vec3(1.0, 0.0, 1.0), 1.0);
}
