// exercises: ES 1.00 post-process 9-tap blur on a full-screen quad, constant-bound for loop (Appendix A), uniform vec2 texel size
#version 100
precision mediump float;

uniform sampler2D u_image;
uniform vec2 u_texelSize;
uniform vec2 u_direction;

varying vec2 v_uv;

void main()
{
    vec4 sum = vec4(0.0);
    float weights[5];
    weights[0] = 0.2270270270;
    weights[1] = 0.1945945946;
    weights[2] = 0.1216216216;
    weights[3] = 0.0540540541;
    weights[4] = 0.0162162162;

    sum += texture2D(u_image, v_uv) * weights[0];
    for (int i = 1; i < 5; i++) {
        vec2 off = u_direction * u_texelSize * float(i);
        sum += texture2D(u_image, v_uv + off) * weights[i];
        sum += texture2D(u_image, v_uv - off) * weights[i];
    }
    gl_FragColor = sum;
}
