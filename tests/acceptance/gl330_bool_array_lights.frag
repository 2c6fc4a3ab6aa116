// exercises: uniform bool array (lights switched on and off) read with a varying-free index, uniform vec3 arrays, loop over a const int count
#version 330 core
const int LIGHTS = 4;
in vec3 vPosition;
in vec3 vNormal;
out vec4 fragColor;
uniform bool lightOn[LIGHTS];
uniform vec3 lightPosition[LIGHTS];
uniform vec3 lightColor[LIGHTS];
uniform bvec2 flags;
void main() {
    vec3 n = normalize(vNormal);
    vec3 c = vec3(0.05);
    for (int i = 0; i < LIGHTS; i++) {
        if (!lightOn[i])
            continue;
        vec3 l = normalize(lightPosition[i] - vPosition);
        c += max(dot(n, l), 0.0) * lightColor[i];
    }
    if (flags.y)
        c = vec3(1.0) - c;
    fragColor = vec4(c, 1.0);
}
