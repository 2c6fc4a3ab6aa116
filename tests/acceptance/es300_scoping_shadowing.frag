#version 300 es
// exercises: ESSL 3.00 name scoping: a local shadowing a global const and a uniform's name in a nested block, a for-loop variable shadowing an outer local, a function parameter named like a global, a nested block redeclaring a variable, a struct type and a variable in different scopes
precision highp float;

const float scale = 0.5;
uniform float u_gain;
uniform sampler2D u_tex;

in vec2 v_uv;
out vec4 o_color;

float scaled(float scale) {       // the parameter hides the global const
    return scale * 2.0;
}

void main() {
    float x = scale;              // 0.5 (global)
    float i = 0.25;
    float acc = 0.0;
    for (int i = 0; i < 3; i++)   // the loop's int i hides the float i
        acc += float(i) * 0.1;    // 0.3
    {
        float scale = 0.1;        // hides the global in this block
        x += scale;               // 0.6
        {
            float u_gain = 2.0;   // hides the uniform in this block
            x *= u_gain * 0.5;    // 0.6
        }
    }
    float y = scaled(0.2);        // 0.4
    vec3 tex = texture(u_tex, v_uv).rgb;
    vec3 c = tex * (x + u_gain * 0.2);
    c += vec3(acc, y, i) * 0.3 + vec3(scale * 0.1);
    o_color = vec4(clamp(c, 0.0, 1.0), 1.0);
}
