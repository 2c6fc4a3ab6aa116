// exercises: GLSL 4.60 stray semicolons at global scope (allowed from 4.60), empty statements inside functions, an empty declaration-free block, a function with an empty body, nested empty blocks
#version 460 core
;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 fragColor;
;;
uniform float level;
;

void nothing() {}
;

void main()
{
    ;
    nothing();
    {}
    { { ; } }
    vec3 col = vec3(uv, level);;
    for (int i = 0; i < 2; i++) ;
    fragColor = vec4(col * 0.9, 1.0);
}
;
