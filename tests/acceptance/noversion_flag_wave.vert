// exercises: no #version line, a waving flag: displacement growing from the pole (texture u), two summed sines with a time uniform kept in range by mod, a lighting term from the wave slope, attribute/varying
uniform mat4 u_projection;
uniform mat4 u_modelView;
uniform float u_time;

attribute vec3 a_position;
attribute vec2 a_uv;

varying vec2 v_uv;
varying float v_shade;

void main()
{
    float t = mod(u_time, 6.2831853);
    float pin = a_uv.x;                                   // fixed at the pole, free at the end
    float w1 = sin(a_position.x * 4.0 + t * 2.0);
    float w2 = sin(a_position.y * 3.0 + a_position.x * 2.0 + t);
    vec3 p = a_position;
    p.z += (w1 * 0.08 + w2 * 0.04) * pin;
    float slope = cos(a_position.x * 4.0 + t * 2.0) * 0.3 * pin;
    v_shade = 0.75 + slope;
    v_uv = a_uv;
    gl_Position = u_projection * u_modelView * vec4(p, 1.0);
}
