// exercises: exponential-squared fog computed from gl_FragCoord.z/w depth, texture(), user out vec4
#version 130

uniform sampler2D diffuse;
uniform vec4 fogColor;
uniform float fogDensity;

in vec2 texcoord;

out vec4 fragColor;

void main()
{
    float z = gl_FragCoord.z / gl_FragCoord.w;
    float fogFactor = exp2(-fogDensity * fogDensity * z * z * 1.442695);
    fogFactor = clamp(fogFactor, 0.0, 1.0);
    vec4 c = texture(diffuse, texcoord);
    fragColor = mix(fogColor, c, fogFactor);
}
