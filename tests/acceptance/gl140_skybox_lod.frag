// exercises: GLSL 1.40 skybox with a blurred horizon: textureLod on a samplerCube with the LOD from the direction's elevation, texture() on the cube, a sun disc with smoothstep on a dot product
#version 140

uniform samplerCube sky;
uniform vec3 sunDir;

in vec3 dir;
out vec4 fragColor;

void main()
{
    vec3 d = normalize(dir * 2.0 - 1.0 + vec3(0.0, 0.0, 0.8));
    float lod = 3.0 * (1.0 - abs(d.y));
    vec3 c = mix(texture(sky, d).rgb, textureLod(sky, d, lod).rgb, 0.6);
    vec3 s = normalize(sunDir + vec3(0.0, 0.2, 0.5));
    float sun = smoothstep(0.97, 0.995, dot(d, s));
    fragColor = vec4(c + vec3(1.0, 0.9, 0.6) * sun, 1.0);
}
