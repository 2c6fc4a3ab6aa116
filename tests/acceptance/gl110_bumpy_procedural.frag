// exercises: GLSL 1.10 procedural bump mapping (after the Orange Book's bumpy shader): a grid of hemispherical bumps from fract, the perturbed tangent-space normal scaled by inversesqrt, a smooth bump edge, light in tangent space
#version 110

uniform vec3 surfaceColor;
uniform float bumpDensity;

varying vec3 lightDir;
varying vec2 uv;

void main()
{
    vec2 c = (4.0 + bumpDensity * 4.0) * uv;
    vec2 p = fract(c) - vec2(0.5);
    float r2 = dot(p, p);
    float bump = 1.0 - smoothstep(0.12, 0.16, r2);       // inside a bump, softened at its rim
    vec3 n = vec3(p * bump, 1.0);
    n *= inversesqrt(dot(n, n));
    vec3 l = normalize(lightDir + vec3(0.0, 0.0, 1.0));
    float diffuse = max(dot(n, l), 0.0);
    gl_FragColor = vec4((surfaceColor + 0.2) * (0.2 + 0.8 * diffuse), 1.0);
}
