#version 330 core
in vec3 worldPos;
in vec3 worldNormal;
in vec4 lightClip;
in vec2 uv;
uniform sampler2D diffuseMap;
uniform sampler2DShadow shadowMap;
uniform vec3 lightPosition0;
uniform float shadowBias;
uniform vec2 shadowTexel;
out vec4 color;

// 1 where the light reaches the fragment, 0 in shadow: four comparisons half a texel apart.
float lit() {
    vec3 p = lightClip.xyz / lightClip.w * 0.5 + 0.5;
    if (p.x < 0.0 || p.x > 1.0 || p.y < 0.0 || p.y > 1.0 || p.z > 1.0) {
        return 1.0;
    }
    float sum = 0.0;
    sum += texture(shadowMap, vec3(p.xy + vec2(-0.5, -0.5) * shadowTexel, p.z - shadowBias));
    sum += texture(shadowMap, vec3(p.xy + vec2(0.5, -0.5) * shadowTexel, p.z - shadowBias));
    sum += texture(shadowMap, vec3(p.xy + vec2(-0.5, 0.5) * shadowTexel, p.z - shadowBias));
    sum += texture(shadowMap, vec3(p.xy + vec2(0.5, 0.5) * shadowTexel, p.z - shadowBias));
    return sum * 0.25;
}

void main() {
    vec3 n = normalize(worldNormal);
    vec3 l = normalize(lightPosition0 - worldPos);
    float diffuse = max(dot(n, l), 0.0);
    vec3 base = texture(diffuseMap, uv).rgb;
    color = vec4(base * (0.25 + 0.75 * diffuse * lit()), 1.0);
}
