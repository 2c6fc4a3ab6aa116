// exercises: #version 150, input interface block `in VS_OUT {...} fs_in;`, Phong lighting with texture()
#version 150

uniform sampler2D diffuseTexture;
uniform vec3 lightPos;
uniform vec3 viewPos;

in VS_OUT {
    vec3 fragPos;
    vec3 normal;
    vec2 uv;
} fs_in;

out vec4 fragColor;

void main()
{
    vec3 color = texture(diffuseTexture, fs_in.uv).rgb;
    vec3 normal = normalize(fs_in.normal);
    vec3 lightDir = normalize(lightPos - fs_in.fragPos);
    vec3 viewDir = normalize(viewPos - fs_in.fragPos);
    vec3 reflectDir = reflect(-lightDir, normal);

    vec3 ambient = 0.15 * color;
    vec3 diffuse = max(dot(lightDir, normal), 0.0) * color;
    vec3 specular = vec3(0.5) * pow(max(dot(viewDir, reflectDir), 0.0), 32.0);

    fragColor = vec4(ambient + diffuse + specular, 1.0);
}
