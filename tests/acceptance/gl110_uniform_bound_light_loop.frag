// exercises: GLSL 1.10 desktop loop bounded by a uniform int (numLights; allowed in desktop GLSL, not in ES 1.00), uniform vec3 arrays of light positions and colours, texture2D in the loop body (uniform control flow: the bound is uniform)
#version 110

const int MAX_LIGHTS = 4;

uniform int numLights;
uniform vec3 lightPos[MAX_LIGHTS];
uniform vec3 lightColor[MAX_LIGHTS];
uniform sampler2D cookie;

varying vec3 position;
varying vec3 normal;
varying vec2 uv;

void main()
{
    vec3 n = normalize(normal - 0.5 + vec3(0.0, 0.0, 0.8));
    vec3 c = vec3(0.05);
    for (int i = 0; i < numLights; i++) {
        vec3 l = lightPos[i] + vec3(float(i) * 0.3, 0.5, 1.0) - position;
        float att = 1.0 / (1.0 + dot(l, l));
        float pattern = texture2D(cookie, uv + vec2(float(i) * 0.25, 0.0)).g;
        c += lightColor[i] * max(dot(n, normalize(l)), 0.0) * att * (0.5 + pattern);
    }
    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
