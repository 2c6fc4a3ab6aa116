// exercises: GLSL 1.20 sky from a cube map along an unprojected view ray, sun disc from gl_LightSource[0].position, horizon gradient with mix and smoothstep
#version 120

uniform samplerCube skyMap;
uniform vec3 horizonColor;

varying vec3 viewDir;
varying vec3 eyeRay;

void main()
{
    vec3 d = normalize(viewDir);
    vec3 sky = textureCube(skyMap, d).rgb;
    vec3 sunDir = normalize(gl_LightSource[0].position.xyz);
    float sun = smoothstep(0.995, 0.999, dot(normalize(eyeRay), sunDir));
    float horizon = 1.0 - smoothstep(0.0, 0.25, d.y);
    gl_FragColor = vec4(mix(sky, horizonColor, horizon) + sun * gl_LightSource[0].diffuse.rgb, 1.0);
}
