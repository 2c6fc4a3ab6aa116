// exercises: GLSL 1.10 texture2D in uniform control flow only: branches on uniform bools (useNormalMap, useSpecularMap), a constant-bounded loop of lightmap taps, an if on a uniform float (no W0030)
#version 110

uniform sampler2D diffuseMap;
uniform sampler2D normalMap;
uniform sampler2D specularMap;
uniform sampler2D lightMap;
uniform bool useNormalMap;
uniform bool useSpecularMap;
uniform float lightMapScale;
uniform vec3 lightDir; // tangent space

varying vec2 texCoord;
varying vec2 lightCoord;
varying vec3 halfDir;

void main()
{
    vec3 n = vec3(0.0, 0.0, 1.0);
    if (useNormalMap)
        n = normalize(texture2D(normalMap, texCoord).xyz * 2.0 - 1.0);

    float gloss = 0.5;
    if (useSpecularMap) {
        gloss = texture2D(specularMap, texCoord).r;
    }

    vec3 baked = vec3(0.0);
    for (int i = 0; i < 4; i++) {
        vec2 offset = vec2(float(i - 2) + 0.5, 0.0) / 256.0;
        baked += texture2D(lightMap, lightCoord + offset).rgb;
    }
    baked *= 0.25;
    if (lightMapScale > 0.0)
        baked *= lightMapScale;

    vec4 base = texture2D(diffuseMap, texCoord);
    float diffuse = max(dot(n, normalize(lightDir)), 0.0);
    float spec = pow(max(dot(n, normalize(halfDir)), 0.0), 32.0) * gloss;
    gl_FragColor = vec4(base.rgb * (baked + diffuse) + vec3(spec), base.a);
}
