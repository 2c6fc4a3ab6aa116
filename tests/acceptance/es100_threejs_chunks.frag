// exercises: ES 1.00 three.js-style chunked shader library: feature #defines (USE_MAP, USE_FOG, FOG_EXP2), chunk macros with #ifdef blocks, `#define saturate(a)` helper, LinearToGamma and sRGB helpers, ambient + hemisphere light, uniform diffuse/opacity
#version 100
precision highp float;
precision highp int;

#define USE_MAP
#define USE_FOG
#define FOG_EXP2
#define RECIPROCAL_PI 0.3183098861837907
#define saturate(a) clamp(a, 0.0, 1.0)

uniform vec3 diffuse;
uniform float opacity;
uniform vec3 ambientLightColor;
uniform vec3 hemisphereSkyColor;
uniform vec3 hemisphereGroundColor;
uniform vec3 fogColor;
uniform float fogDensity;
#ifdef USE_MAP
uniform sampler2D map;
#endif

varying vec2 vUv;
varying vec3 vNormal;
varying vec3 vViewPosition;

vec4 LinearToGamma(in vec4 value, in float gammaFactor) {
    return vec4(pow(value.rgb, vec3(1.0 / gammaFactor)), value.a);
}
vec4 sRGBToLinear(in vec4 value) {
    return vec4(mix(pow(value.rgb * 0.9478672986 + vec3(0.0521327014), vec3(2.4)), value.rgb * 0.0773993808,
                    vec3(lessThanEqual(value.rgb, vec3(0.04045)))), value.a);
}

void main() {
    vec4 diffuseColor = vec4(diffuse, opacity);
#ifdef USE_MAP
    vec4 texelColor = texture2D(map, vUv);
    texelColor = sRGBToLinear(texelColor);
    diffuseColor *= texelColor;
#endif
    vec3 normal = normalize(vNormal + vec3(0.0, 0.0, 1e-3));
    float hemi = 0.5 * dot(normal, vec3(0.0, 1.0, 0.0)) + 0.5;
    vec3 irradiance = ambientLightColor + mix(hemisphereGroundColor, hemisphereSkyColor, hemi);
    vec3 outgoingLight = diffuseColor.rgb * irradiance * RECIPROCAL_PI * 3.0;
    gl_FragColor = vec4(saturate(outgoingLight), diffuseColor.a);
#ifdef USE_FOG
    float fogDepth = length(vViewPosition);
  #ifdef FOG_EXP2
    float fogFactor = 1.0 - exp(-fogDensity * fogDensity * fogDepth * fogDepth);
  #else
    float fogFactor = smoothstep(1.0, 10.0, fogDepth);
  #endif
    gl_FragColor.rgb = mix(gl_FragColor.rgb, fogColor, saturate(fogFactor) * 0.5);
#endif
    gl_FragColor = LinearToGamma(gl_FragColor, 2.2);
}
