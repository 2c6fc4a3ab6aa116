#version 150
in vec3 worldNormal;
out vec4 fragColor;
void main()
{
    float diffuse = max(dot(worldNormal, vec3(0.0, 0.0, 1.0)), 0.0);
    fragColor = vec4(vec3(diffuse), 1.0);
}
