// exercises: ES 1.00 uniform bool array u_lightOn[4] tested in a constant loop, uniform vec3 arrays sized by a const int, precision mediump float, Lambert sum
#version 100
precision mediump float;

const int NUM_LIGHTS = 4;

uniform bool u_lightOn[NUM_LIGHTS];
uniform vec3 u_lightPos[NUM_LIGHTS];
uniform vec3 u_lightColor[NUM_LIGHTS];
uniform sampler2D u_texture;

varying vec3 v_position;
varying vec3 v_normal;
varying vec2 v_uv;

void main()
{
    vec3 n = normalize(v_normal);
    vec3 light = vec3(0.1);
    for (int i = 0; i < NUM_LIGHTS; i++) {
        if (u_lightOn[i]) {
            vec3 l = normalize(u_lightPos[i] - v_position);
            light += u_lightColor[i] * max(dot(n, l), 0.0);
        }
    }
    gl_FragColor = vec4(texture2D(u_texture, v_uv).rgb * light, 1.0);
}
