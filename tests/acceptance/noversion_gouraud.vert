// exercises: no #version line (GLSL 1.10 / ES 1.00 default), per-vertex Gouraud lighting, attribute/varying
uniform mat4 u_mvpMatrix;
uniform mat4 u_modelMatrix;
uniform vec3 u_lightDir;
uniform vec3 u_lightColor;
uniform vec3 u_ambient;

attribute vec4 a_position;
attribute vec3 a_normal;
attribute vec4 a_color;

varying vec4 v_color;

void main()
{
    vec3 n = normalize(vec3(u_modelMatrix * vec4(a_normal, 0.0)));
    float nDotL = max(dot(n, normalize(u_lightDir)), 0.0);
    v_color = vec4(a_color.rgb * (u_ambient + u_lightColor * nDotL), a_color.a);
    gl_Position = u_mvpMatrix * a_position;
}
