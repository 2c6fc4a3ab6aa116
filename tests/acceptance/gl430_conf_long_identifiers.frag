// exercises: GLSL 4.30 long identifiers (over 200 characters, two that differ only in their last character, a 206-character function name), identifiers with digits and underscores (_x, x_1, __x is reserved so not used), UTF-8 text in comments (allowed from 4.20), mixed-case names that differ only by case
#version 430 core

// Ünïcödé in a comment: λ = 2π/ω, ∑ wᵢ·xᵢ, 日本語のコメント, emoji 🎨 — all ignored by the compiler.
/* a block comment with UTF-8 too: «Grüße», Ωmega, ½ */

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 fragColor;
uniform sampler2D tex;

float shade_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx(float v) { return v * 0.5 + 0.25; }

void main()
{
    float a_very_long_identifier_that_keeps_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_end = uv.x;
    float a_very_long_identifier_that_keeps_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_enD = uv.y;
    float _x = 0.1;
    float x_1 = 0.2;
    float Value = 0.3;
    float value = 0.05;     // differs from Value by case only
    vec3 t = texture(tex, uv).rgb;
    vec3 col = t * 0.5 + vec3(shade_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx(a_very_long_identifier_that_keeps_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_end) * 0.5, a_very_long_identifier_that_keeps_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_and_going_enD * 0.4 + _x, x_1 + Value * value);
    fragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
