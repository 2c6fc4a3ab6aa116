// exercises: GLSL 1.50 triplanar mapping that skips projections whose blend weight is negligible: texture() inside branches on weights from a varying normal (divergent, W0030), interface block input
#version 150

uniform sampler2D topMap;
uniform sampler2D sideMap;
uniform float tiling;

in VS_OUT {
    vec3 worldPos;
    vec3 worldNormal;
} fs_in;

out vec4 fragColor;

void main()
{
    vec3 n = normalize(fs_in.worldNormal);
    vec3 w = pow(abs(n), vec3(4.0));
    w /= (w.x + w.y + w.z);
    vec3 p = fs_in.worldPos * tiling;

    vec3 color = vec3(0.0);
    if (w.x > 0.01)
        color += w.x * texture(sideMap, p.zy).rgb;
    if (w.y > 0.01)
        color += w.y * texture(topMap, p.xz).rgb;
    if (w.z > 0.01)
        color += w.z * texture(sideMap, p.xy).rgb;

    float light = 0.4 + 0.6 * max(dot(n, normalize(vec3(0.3, 1.0, 0.2))), 0.0);
    fragColor = vec4(color * light, 1.0);
}
