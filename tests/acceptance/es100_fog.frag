// exercises: ES 1.00, linear fog from varying eye distance, uniform vec4 fog colour, clamp/mix, lowp color varying
#version 100
precision mediump float;

uniform sampler2D u_texture;
uniform vec4 u_fogColor;
uniform float u_fogNear;
uniform float u_fogFar;

varying vec2 v_texcoord;
varying float v_fogDepth;
varying lowp vec4 v_color;

void main()
{
    vec4 color = texture2D(u_texture, v_texcoord) * v_color;
    float fogAmount = clamp((v_fogDepth - u_fogNear) / (u_fogFar - u_fogNear), 0.0, 1.0);
    gl_FragColor = mix(color, u_fogColor, fogAmount);
}
