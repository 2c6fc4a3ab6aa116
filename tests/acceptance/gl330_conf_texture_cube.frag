// exercises: GLSL 3.30 samplerCube lookups: texture with and without bias, textureLod, textureGrad with vec3 derivatives, textureSize (ivec2 per face), directions pointing at each of the six faces (major axis selection, including negative axes)
#version 330 core

uniform samplerCube cube;
in vec2 uv;
out vec4 fragColor;

void main()
{
    vec2 p = uv * 2.0 - 1.0;
    vec3 front = normalize(vec3(p, 1.0));
    vec4 a = texture(cube, front);
    vec4 b = texture(cube, vec3(-1.0, p.y, p.x), 0.5);         // -X face
    vec4 c = textureLod(cube, vec3(p.x, 1.0, p.y), 0.0);       // +Y
    vec4 d = textureLod(cube, vec3(p.x, -1.0, -p.y), 1.0);     // -Y
    vec4 e = textureGrad(cube, vec3(1.0, p.yx), vec3(0.0, 0.02, 0.0), vec3(0.0, 0.0, 0.02));   // +X
    vec4 f = texture(cube, vec3(-p.x, p.y, -1.0));              // -Z
    ivec2 size = textureSize(cube, 0);
    vec3 col = a.rgb * 0.3 + b.rgb * 0.15 + c.rgb * 0.15 + d.rgb * 0.1 + e.rgb * 0.15 + f.rgb * 0.15;
    col *= float(size.x) / float(size.y);
    fragColor = vec4(col, 1.0);
}
