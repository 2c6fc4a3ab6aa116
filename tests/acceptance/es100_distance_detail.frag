// exercises: ES 1.00 texture2D inside a branch on a varying view distance (close-up detail texture only: divergent, W0030), precision mediump float, uniform float fade range
#version 100
precision mediump float;

uniform sampler2D u_diffuse;
uniform sampler2D u_detail;
uniform float u_detailRange;

varying vec2 v_uv;
varying float v_distance;

void main()
{
    vec4 base = texture2D(u_diffuse, v_uv);
    if (v_distance < u_detailRange) {
        vec3 detail = texture2D(u_detail, v_uv * 12.0).rgb * 2.0;
        float k = v_distance / u_detailRange;
        base.rgb *= mix(detail, vec3(1.0), k);
    }
    gl_FragColor = base;
}
