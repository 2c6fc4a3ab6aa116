// exercises: GLSL 1.40 std140 uniform block without an instance name (members in the global scope), layout(std140) with vec3 then float packing, a bool and an int member, layout(row_major) on a mat4 member, layout(column_major) on a mat3 member, Blinn-Phong with the block's material
#version 140

layout(std140) uniform Material {
    vec3 diffuseColor;
    float shininess;
    vec3 specularColor;
    bool useTexture;
    int toonLevels;
    layout(row_major) mat4 colorTransform;
    layout(column_major) mat3 normalAdjust;
};

uniform sampler2D albedo;

in vec3 normal;
in vec3 viewDir;
in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 n = normalize(normalAdjust * (normal - 0.5) + vec3(0.0, 0.0, 0.8));
    vec3 v = normalize(viewDir - 0.5 + vec3(0.0, 0.0, 1.0));
    vec3 l = normalize(vec3(0.3, 0.6, 0.9));
    vec3 h = normalize(l + v);
    vec3 base = diffuseColor + vec3(0.1);
    if (useTexture)
        base *= texture(albedo, uv).rgb;
    float d = max(dot(n, l), 0.0);
    float levels = float(toonLevels + 2);
    d = floor(d * levels + 0.5) / levels;
    float s = pow(max(dot(n, h), 0.0), 8.0 + 40.0 * shininess);
    vec3 lit = base * (0.15 + d) + specularColor * s;
    vec4 graded = colorTransform * vec4(lit, 1.0);
    fragColor = vec4(clamp(mix(lit, graded.rgb, 0.5), 0.0, 1.0), 1.0);
}
