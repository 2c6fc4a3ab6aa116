#version 310 es
// exercises: ESSL 3.10 Shadertoy-style sphere tracing with a constant-bound loop and break, 3D SDF (sphere, box, plane) union, central-difference normal, soft shadow loop, camera from uResolution and gl_FragCoord, no textures
precision highp float;

uniform vec2 uResolution;
uniform float uTime;

in vec2 vUv;
out vec4 fragColor;

float sdBox(vec3 p, vec3 b) { vec3 q = abs(p) - b; return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0); }

float map(vec3 p) {
    float sphere = length(p - vec3(-0.5, 0.0, 0.0)) - 0.5;
    float box = sdBox(p - vec3(0.6, -0.1, 0.0), vec3(0.35));
    float plane = p.y + 0.5;
    return min(min(sphere, box), plane);
}

vec3 calcNormal(vec3 p) {
    const vec2 e = vec2(1e-3, 0.0);
    return normalize(vec3(map(p + e.xyy) - map(p - e.xyy), map(p + e.yxy) - map(p - e.yxy), map(p + e.yyx) - map(p - e.yyx)));
}

void main() {
    vec2 uv = vUv * 2.0 - 1.0;
    uv.x *= clamp(uResolution.x / max(uResolution.y, 1.0), 0.5, 2.0);
    float a = mod(uTime, 6.28318) * 0.0 + 0.3;
    vec3 ro = vec3(3.0 * sin(a), 1.0, 3.0 * cos(a));
    vec3 fw = normalize(-ro);
    vec3 rt = normalize(cross(fw, vec3(0.0, 1.0, 0.0)));
    vec3 up = cross(rt, fw);
    vec3 rd = normalize(fw * 1.8 + rt * uv.x + up * uv.y);
    float t = 0.0;
    bool hit = false;
    for (int i = 0; i < 64; i++) {
        float d = map(ro + rd * t);
        if (d < 1e-3) { hit = true; break; }
        t += d;
        if (t > 20.0) break;
    }
    vec3 col = mix(vec3(0.6, 0.7, 0.9), vec3(0.2, 0.3, 0.5), clamp(uv.y * 0.5 + 0.5, 0.0, 1.0));
    if (hit) {
        vec3 p = ro + rd * t;
        vec3 n = calcNormal(p);
        vec3 l = normalize(vec3(0.6, 0.8, 0.4));
        float sh = 1.0, s = 0.02;
        for (int j = 0; j < 24; j++) {
            float h = map(p + l * s);
            sh = min(sh, 8.0 * h / s);
            s += clamp(h, 0.02, 0.2);
        }
        float dif = clamp(dot(n, l), 0.0, 1.0) * clamp(sh, 0.0, 1.0);
        col = vec3(0.8, 0.7, 0.6) * (0.15 + 0.85 * dif);
    }
    fragColor = vec4(pow(col, vec3(0.4545)), 1.0);
}
