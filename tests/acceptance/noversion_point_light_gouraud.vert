// exercises: no #version line, per-vertex point light with distance attenuation and Blinn specular, a uniform struct-free light description, attribute/varying, mat4 model and view-projection uniforms, normal transformed as a direction (w = 0)
uniform mat4 u_model;
uniform mat4 u_viewProjection;
uniform vec3 u_lightPosition;
uniform vec3 u_lightColor;
uniform vec3 u_cameraPosition;

attribute vec3 a_position;
attribute vec3 a_normal;
attribute vec2 a_uv;

varying vec3 v_lighting;
varying vec2 v_uv;

void main()
{
    vec4 world = u_model * vec4(a_position, 1.0);
    vec3 n = normalize(vec3(u_model * vec4(a_normal, 0.0)));
    vec3 toLight = u_lightPosition - world.xyz;
    float d = length(toLight);
    vec3 l = toLight / d;
    vec3 v = normalize(u_cameraPosition - world.xyz);
    vec3 h = normalize(l + v);
    float att = 1.0 / (1.0 + 0.05 * d * d);
    float diff = max(dot(n, l), 0.0);
    float spec = pow(max(dot(n, h), 0.0), 24.0);
    v_lighting = vec3(0.1) + u_lightColor * (diff + 0.5 * spec) * att;
    v_uv = a_uv;
    gl_Position = u_viewProjection * world;
}
