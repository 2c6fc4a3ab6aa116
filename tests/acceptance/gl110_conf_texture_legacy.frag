// exercises: GLSL 1.10 fragment lookup built-ins: texture2D with and without a bias argument, texture2DProj with vec3 and vec4 coordinates (divide by the last component), textureCube with and without bias on a direction built from the inputs, two samplers of different types in one shader
#version 110

uniform sampler2D decal;
uniform samplerCube env;
varying vec2 uv;

void main()
{
    vec4 a = texture2D(decal, uv);
    vec4 b = texture2D(decal, uv, 1.0);
    vec4 c = texture2DProj(decal, vec3(uv * 1.5, 1.5));
    vec4 d = texture2DProj(decal, vec4(uv * 0.5, 0.3, 0.5));
    vec3 dir = normalize(vec3(uv * 2.0 - 1.0, 1.0));
    vec4 e = textureCube(env, dir);
    vec4 f = textureCube(env, dir.zyx * vec3(1.0, 1.0, -1.0), 0.5);
    vec3 col = a.rgb * 0.3 + b.rgb * 0.15 + c.rgb * 0.15 + d.rgb * 0.1 + e.rgb * 0.2 + f.rgb * 0.1;
    gl_FragColor = vec4(col, 1.0);
}
