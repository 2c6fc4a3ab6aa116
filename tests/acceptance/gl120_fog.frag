// exercises: linear/exp/exp2 fog selected by uniform int, uniform bool in if, exp, clamp, mix
#version 120

uniform sampler2D diffuseMap;
uniform vec3 fogColor;
uniform float fogStart;
uniform float fogEnd;
uniform float fogDensity;
uniform int fogMode; // 0 = linear, 1 = exp, 2 = exp2
uniform bool fogEnabled;

varying vec2 uv;
varying float eyeDepth;

void main()
{
    vec4 color = texture2D(diffuseMap, uv);

    if (fogEnabled) {
        float f;
        if (fogMode == 0)
            f = (fogEnd - eyeDepth) / (fogEnd - fogStart);
        else if (fogMode == 1)
            f = exp(-fogDensity * eyeDepth);
        else
            f = exp(-(fogDensity * eyeDepth) * (fogDensity * eyeDepth));
        f = clamp(f, 0.0, 1.0);
        color.rgb = mix(fogColor, color.rgb, f);
    }

    gl_FragColor = color;
}
