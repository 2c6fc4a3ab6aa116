// exercises: GLSL 1.50 an array of uniform block instances (`uniform LightBlock {...} lights[2];`, one buffer binding per element), constant indices into the instance array, std140 vec4 members, constant fall-back so zeroed members stay lit
// pending: E0210 arrays of uniform blocks are not supported (WebGPU binds one uniform buffer per binding)
#version 150

layout(std140) uniform LightBlock {
    vec4 color;
    vec4 direction;
} lights[2];

uniform sampler2D albedo;

in vec3 normal;
in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 n = normalize(normal - 0.5 + vec3(0.0, 0.0, 1.0));
    vec3 l0 = normalize(lights[0].direction.xyz + vec3(0.3, 0.4, 0.8));
    vec3 l1 = normalize(lights[1].direction.xyz + vec3(-0.6, 0.2, 0.6));
    vec3 c = (lights[0].color.rgb + vec3(0.6, 0.55, 0.5)) * max(dot(n, l0), 0.0)
           + (lights[1].color.rgb + vec3(0.2, 0.25, 0.4)) * max(dot(n, l1), 0.0);
    fragColor = vec4(texture(albedo, uv).rgb * (0.15 + c), 1.0);
}
