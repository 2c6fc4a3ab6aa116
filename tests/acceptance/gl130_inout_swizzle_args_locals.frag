// exercises: GLSL 1.30 copy-in/copy-out parameter semantics: a swizzled l-value (c.zx) passed to an inout parameter and plain locals to out parameters, written back after the call; arguments evaluated left to right with side effects (i++ in two arguments), arr[i++] as an l-value
#version 130

void brighten(inout vec2 v, float amount) { v = v * (1.0 + amount) + 0.05; }
void split(float x, out float hi, out float lo) { hi = floor(x * 4.0) / 4.0; lo = x - hi; }
float pair(float a, float b) { return a * 0.7 + b * 0.3; }

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 c = vec3(uv, 0.3);
    brighten(c.zx, 0.5);                        // writes c.z and c.x back
    float hi, lo;
    split(uv.y, hi, lo);
    float hi2, lo2;
    split(uv.x, hi2, lo2);
    float parts[4] = float[4](hi, lo, hi2, lo2);
    float vals[3] = float[3](0.2, 0.5, 0.8);
    int i = 0;
    float p = pair(vals[i++], vals[i++]);       // pair(0.2, 0.5), i == 2 afterwards
    float slots[3] = float[3](0.0, 0.0, 0.0);
    int j = 0;
    slots[j++] = 0.25;
    slots[j++] = 0.5;
    vec3 col = c * 0.6 + vec3(parts[0] + parts[1], parts[2] + parts[3], p) * 0.3
             + vec3(slots[0], slots[1], float(i + j) * 0.025);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
