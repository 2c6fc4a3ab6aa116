// exercises: GLSL 3.30 sampler2DArray for animated sprite frames (flipbook): texture(sampler2DArray, vec3(uv, frame)) on two consecutive layers blended by the fraction, flat int input for the base layer
#version 330 core
in vec2 vUv;
in float vAge;        // 0..1 over the particle's life
flat in int vBaseLayer;
out vec4 FragColor;

uniform sampler2DArray flipbook;
uniform int framesPerSprite;

void main()
{
    float f = vAge * float(framesPerSprite - 1);
    float frame = floor(f);
    vec4 a = texture(flipbook, vec3(vUv, float(vBaseLayer) + frame));
    vec4 b = texture(flipbook, vec3(vUv, float(vBaseLayer) + min(frame + 1.0, float(framesPerSprite - 1))));
    vec4 c = mix(a, b, f - frame);
    FragColor = vec4(c.rgb, c.a * (1.0 - vAge));
}
