// exercises: GLSL 1.30 gl_FragCoord.z (window depth in [0, 1] from the default depth range) and gl_FragCoord.w (1 / clip w) for depth fog and eye-distance recovery, gl_FragCoord.xy in pixels
#version 130

uniform sampler2D tex;

in vec2 uv;
out vec4 fragColor;

void main()
{
    float windowDepth = gl_FragCoord.z;             // 0.29 .. 0.69 here
    float eyeDistance = 1.0 / gl_FragCoord.w;       // clip w: 1.4 .. 2.6
    float fog = smoothstep(1.4, 2.6, eyeDistance);
    vec3 c = texture(tex, uv).rgb;
    c = mix(c, vec3(0.6, 0.7, 0.8), fog * 0.7);
    c.r += 0.3 * (windowDepth - 0.3);
    c.b += 0.002 * gl_FragCoord.x;
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
