#version 320 es
// exercises: ESSL 3.20 Blinn-Phong pair, fragment side: inputs matched by name, light/view position semantics, half-vector specular, attenuation, gamma-correct output, gl_FrontFacing two-sided normal
precision highp float;

in vec3 FragPos;
in vec3 Normal;
in vec2 TexCoords;

uniform sampler2D floorTexture;
uniform vec3 lightPos;
uniform vec3 viewPos;

out vec4 FragColor;

void main() {
    vec3 color = texture(floorTexture, TexCoords).rgb;
    vec3 normal = normalize(Normal + vec3(0.0, 0.0, 1e-3));
    normal = gl_FrontFacing ? normal : -normal;
    vec3 toL = lightPos - FragPos + vec3(0.0, 0.0, 0.01);
    vec3 lightDir = normalize(toL);
    vec3 viewDir = normalize(viewPos - FragPos + vec3(0.0, 0.0, 0.01));
    vec3 halfwayDir = normalize(lightDir + viewDir);
    float diff = max(dot(lightDir, normal), 0.0);
    float spec = pow(max(dot(normal, halfwayDir), 0.0), 32.0);
    float att = 1.0 / (1.0 + 0.05 * dot(toL, toL));
    vec3 lighting = color * 0.1 + (color * diff + vec3(0.3) * spec) * att;
    FragColor = vec4(pow(clamp(lighting, 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);
}
