// exercises: #version 450 core gl_HelperInvocation (skipping side-effect-free work in helper lanes is legal; the result colour does not depend on it), gl_Layer and gl_ViewportIndex read in a fragment shader (GLSL 4.30)
// pending: E0300 GLSL error: Unknown variable: gl_Layer (gl_ViewportIndex, gl_HelperInvocation in the same file)
#version 450 core
uniform sampler2D baseMap;
in vec2 vUv;
out vec4 FragColor;

void main()
{
    vec3 c = texture(baseMap, vUv).rgb;
    float layerTint = float(gl_Layer + gl_ViewportIndex) * 0.1;
    FragColor = vec4(gl_HelperInvocation ? vec3(0.0) : c + layerTint, 1.0);
}
