// exercises: multiple render targets via gl_FragData[0..2], normal encoding, gloss from alpha
#version 120

uniform sampler2D albedoMap;
uniform float specularIntensity;

varying vec3 worldPos;
varying vec3 worldNormal;
varying vec2 uv;

void main()
{
    vec4 albedo = texture2D(albedoMap, uv);
    gl_FragData[0] = vec4(albedo.rgb, specularIntensity);
    gl_FragData[1] = vec4(normalize(worldNormal) * 0.5 + 0.5, 1.0);
    gl_FragData[2] = vec4(worldPos, 1.0);
}
