#version 120
// Multitexturing: grass below, rock above, blended by height; diffuse light from light 0.

uniform sampler2D grassTex;
uniform sampler2D rockTex;
uniform float heightScale;

varying vec2 texCoord;
varying vec3 exNormal;
varying vec3 exSurface;
varying float height;

void main(void)
{
    vec3 n = normalize(exNormal);
    vec3 toLight = normalize(gl_LightSource[0].position.xyz - exSurface);
    float diffuse = max(dot(n, toLight), 0.0);
    float shade = 0.25 + 0.75 * diffuse;

    float k = smoothstep(0.35, 0.65, height / heightScale);
    vec4 ground = mix(texture2D(grassTex, texCoord * 8.0), texture2D(rockTex, texCoord * 4.0), k);
    gl_FragColor = vec4(ground.rgb * shade * gl_LightSource[0].diffuse.rgb, 1.0);
}
