// exercises: texture coordinate generation (sphere map) in #version 150, output block carrying generated coords
#version 150

uniform mat4 modelView;
uniform mat4 projection;

in vec3 position;
in vec3 normal;

out TexGen {
    vec2 sphereUV;
    vec3 eyeNormal;
} tg;

void main()
{
    vec4 eye = modelView * vec4(position, 1.0);
    vec3 n = normalize(mat3(modelView) * normal);
    vec3 r = reflect(normalize(eye.xyz), n);
    r.z += 1.0;
    float m = 0.5 * inversesqrt(dot(r, r));
    tg.sphereUV = r.xy * m + 0.5;
    tg.eyeNormal = n;
    gl_Position = projection * eye;
}
