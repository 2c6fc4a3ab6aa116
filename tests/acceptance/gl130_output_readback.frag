// exercises: GLSL 1.30 a fragment output read back and modified after the first write (fragColor.rgb *= ..., fragColor.a used in the next expression), the output written from a helper function
#version 130

uniform sampler2D image;

in vec2 screenUV;
in vec3 tint;
out vec4 fragColor;

void shade() { fragColor = vec4(texture(image, screenUV).rgb, 0.5); }

void main()
{
    shade();
    fragColor.rgb *= tint + 0.4;
    fragColor.rgb += fragColor.a * 0.1;
    fragColor = vec4(clamp(fragColor.rgb, 0.0, 1.0), 1.0);
}
