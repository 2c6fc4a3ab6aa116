// exercises: #version 430 core array sizes from constant expressions (KERNEL = 2 * RADIUS + 1, a uniform struct array of CASCADES), .length() on arrays, const float array with an initializer list sized by expression, isnan guard
#version 430 core
const int RADIUS = 3;
const int KERNEL = 2 * RADIUS + 1;
const int CASCADES = KERNEL / 2 - 1; // 2

struct Cascade {
    vec3 tint;
    float splitDepth;
};

const float weights[KERNEL] = float[](0.036, 0.113, 0.216, 0.27, 0.216, 0.113, 0.036);

uniform Cascade cascades[CASCADES];
uniform sampler2D sceneColor;
uniform vec2 direction; // texel step, horizontal or vertical

in vec2 uv;
in float viewDepth;
out vec4 fragColor;

void main()
{
    vec3 sum = vec3(0.0);
    for (int i = 0; i < weights.length(); ++i) {
        vec2 offset = float(i - RADIUS) * direction;
        sum += weights[i] * texture(sceneColor, uv + offset).rgb;
    }
    vec3 tint = vec3(1.0);
    for (int c = 0; c < cascades.length(); ++c) {
        if (viewDepth < cascades[c].splitDepth) {
            tint = cascades[c].tint;
            break;
        }
    }
    if (any(isnan(sum)))
        sum = vec3(0.0);
    fragColor = vec4(sum * tint, 1.0);
}
