// exercises: GLSL 1.40 #pragma optimize(on/off) and #pragma debug(on/off) (accepted and ignored for the result), an unknown #pragma ignored, #extension all : warn, #extension of a named extension : enable then : disable, the extension's macro (GL_ARB_texture_rectangle-style) tested with #ifdef, comments and blank lines between directives
#version 140
#extension all : warn
#extension GL_ARB_shader_texture_lod : enable
#pragma optimize(off)
#pragma debug(on)
#pragma some_vendor_thing(7)   /* unknown pragmas are ignored */

uniform sampler2D tex;
in vec2 uv;
out vec4 fragColor;

#pragma optimize(on)
#pragma debug(off)

void main()
{
    vec3 col = texture(tex, uv).rgb * 0.7;
#ifdef GL_ARB_shader_texture_lod
    col += textureLod(tex, uv.yx, 1.0).rgb * 0.3;
#else
    col = vec3(1.0, 0.0, 1.0);
#endif
    fragColor = vec4(col, 1.0);
}
