// exercises: GLSL 1.10 Gooch cool-to-warm technical illustration shading (the OpenGL Shading Language book's gooch.frag): mix of warm and cool colours by N.L, Phong highlight, uniform colour constants
#version 110

uniform vec3 surfaceColor;
uniform vec3 warmColor;
uniform vec3 coolColor;
uniform float diffuseWarm;
uniform float diffuseCool;

varying float NdotL;
varying vec3 reflectVec;
varying vec3 viewVec;

void main()
{
    vec3 kcool = min(coolColor + diffuseCool * surfaceColor, 1.0);
    vec3 kwarm = min(warmColor + diffuseWarm * surfaceColor, 1.0);
    vec3 kfinal = mix(kcool, kwarm, NdotL);

    vec3 nreflect = normalize(reflectVec + vec3(0.0, 0.0, 0.5));
    vec3 nview = normalize(viewVec + vec3(0.0, 0.0, 0.5));
    float spec = max(dot(nreflect, nview), 0.0);
    spec = pow(spec, 32.0);

    gl_FragColor = vec4(min(kfinal + spec, 1.0), 1.0);
}
