// exercises: GLSL 1.30 hemisphere lighting (sky and ground colours mixed by the normal's up component), rim light from the view vector, ambient occlusion from a texture channel
#version 130

uniform vec3 skyColor;
uniform vec3 groundColor;
uniform sampler2D aoMap;

in vec3 worldNormal;
in vec3 viewDir;
in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 n = normalize(worldNormal * 2.0 - 1.0 + vec3(0.0, 0.3, 0.5));
    vec3 v = normalize(viewDir * 2.0 - 1.0 + vec3(0.0, 0.0, 1.2));
    float up = n.y * 0.5 + 0.5;
    vec3 hemi = mix(groundColor, skyColor, up);
    float rim = pow(1.0 - max(dot(n, v), 0.0), 3.0);
    float ao = texture(aoMap, uv).g;
    fragColor = vec4(hemi * (0.5 + 0.5 * ao) + rim * vec3(0.3, 0.35, 0.5), 1.0);
}
