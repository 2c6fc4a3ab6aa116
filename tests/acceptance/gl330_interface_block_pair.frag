// exercises: #version 330 core an in interface block with a different instance name than the vertex stage (in VS_OUT { ... } fs_in), matched by block name, vertex colour times texture, Lambert term
#version 330 core
in VS_OUT {
    vec3 FragPos;
    vec3 Normal;
    vec2 TexCoords;
    vec4 Color;
} fs_in;

uniform sampler2D diffuseTexture;
uniform vec3 lightPos;
out vec4 FragColor;

void main()
{
    vec3 n = normalize(fs_in.Normal + vec3(0.0, 0.0, 0.01));
    vec3 l = normalize(lightPos - fs_in.FragPos);
    float diff = max(dot(n, l), 0.0);
    vec3 tex = texture(diffuseTexture, fs_in.TexCoords).rgb;
    FragColor = vec4(tex * fs_in.Color.rgb * (0.3 + 0.7 * diff) + fs_in.TexCoords.xyx * 0.1, 1.0);
}
