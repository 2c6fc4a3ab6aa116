// exercises: GLSL 1.10 sphere tracing a signed-distance scene in a fixed 32-step loop (no data-dependent exit), a sphere and a plane SDF combined with min, a normal by central differences of the SDF, Lambert shading of the hit point
#version 110

uniform vec3 lightDir;

varying vec2 uv;

float sdf(vec3 p)
{
    float sphere = length(p - vec3(0.0, 0.0, 3.0)) - 1.0;
    float floorPlane = p.y + 1.0;
    return min(sphere, floorPlane);
}

void main()
{
    vec3 ro = vec3(0.0);
    vec3 rd = normalize(vec3(uv * 2.0 - 1.0, 1.5));
    float t = 0.0;
    for (int i = 0; i < 32; i++)
        t += sdf(ro + rd * t) * 0.9;           // always a step, converging onto the surface
    vec3 p = ro + rd * min(t, 20.0);
    vec2 e = vec2(0.01, 0.0);
    vec3 n = normalize(vec3(sdf(p + e.xyy) - sdf(p - e.xyy),
                            sdf(p + e.yxy) - sdf(p - e.yxy),
                            sdf(p + e.yyx) - sdf(p - e.yyx)) + vec3(0.0, 0.0, -0.001));
    float diff = max(dot(n, normalize(lightDir + vec3(0.2, 1.0, -0.5))), 0.0);
    float fog = exp(-0.1 * t);
    gl_FragColor = vec4(mix(vec3(0.6, 0.7, 0.8), vec3(0.9, 0.6, 0.4) * (0.2 + 0.8 * diff), fog), 1.0);
}
