// exercises: GLSL 1.30 fragment globals initialised from inputs and uniforms (vec2 uv = texCoord, vec3 viewDir = normalize(cameraPos - worldPos)), globals read by a helper, rim lighting, texture()
#version 130

uniform sampler2D albedo;
uniform vec3 cameraPos;
uniform vec3 rimColor;
uniform float rimPower;

in vec2 texCoord;
in vec3 worldPos;
in vec3 worldNormal;

out vec4 fragColor;

vec2 uv = texCoord;
vec3 viewDir = normalize(cameraPos - worldPos);
vec3 n = normalize(worldNormal);

float rim()
{
    return pow(1.0 - max(dot(n, viewDir), 0.0), rimPower);
}

void main()
{
    vec4 base = texture(albedo, uv);
    fragColor = vec4(base.rgb + rimColor * rim(), base.a);
}
