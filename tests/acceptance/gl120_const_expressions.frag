// exercises: GLSL 1.20 array sizes from const int expressions (uniform arrays of structs sized LIGHTS, a kernel sized RADIUS * 2 + 1), const arrays, uniform bool array lit[LIGHTS], int-to-float conversion of constants
#version 120

const int LIGHTS = 4;
const int RADIUS = 2;
const int TAPS = RADIUS * 2 + 1;
const float INV_TAPS = 1.0 / float(TAPS);

struct Light {
    vec3 position;
    vec3 color;
    float range;
};

uniform Light lights[LIGHTS];
uniform bool lit[LIGHTS];
uniform float kernel[TAPS];
uniform sampler2D aoMap;
uniform vec2 texelSize;

varying vec3 worldPos;
varying vec3 worldNormal;
varying vec2 uv;

void main()
{
    float ao = 0.0;
    for (int i = 0; i < TAPS; i++) {
        vec2 offset = vec2(float(i - RADIUS), 0.0) * texelSize;
        ao += kernel[i] * texture2D(aoMap, uv + offset).r;
    }
    ao = mix(ao, 1.0, INV_TAPS);

    vec3 n = normalize(worldNormal);
    vec3 c = vec3(0.05) * ao;
    for (int i = 0; i < LIGHTS; i++) {
        if (lit[i]) {
            vec3 d = lights[i].position - worldPos;
            float att = clamp(1.0 - length(d) / lights[i].range, 0.0, 1.0);
            c += lights[i].color * max(dot(n, normalize(d)), 0.0) * att;
        }
    }
    gl_FragColor = vec4(c, 1.0);
}
