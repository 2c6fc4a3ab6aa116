// exercises: ES 1.00 fragment, precision mediump float, Phong with point light, uniform bool useTexture, texture2D
#version 100
precision mediump float;

uniform sampler2D uSampler;
uniform bool uUseTexture;
uniform vec3 uLightPosition;
uniform vec3 uAmbientColor;
uniform vec3 uPointLightColor;
uniform float uShininess;

varying vec3 vNormal;
varying vec3 vEyePos;
varying vec2 vTextureCoord;

void main()
{
    vec3 n = normalize(vNormal);
    vec3 l = normalize(uLightPosition - vEyePos);
    vec3 e = normalize(-vEyePos);
    vec3 r = reflect(-l, n);

    float diffuse = max(dot(n, l), 0.0);
    float specular = pow(max(dot(r, e), 0.0), uShininess);
    vec3 weight = uAmbientColor + uPointLightColor * diffuse;

    vec4 base = vec4(1.0);
    if (uUseTexture)
        base = texture2D(uSampler, vec2(vTextureCoord.s, vTextureCoord.t));

    gl_FragColor = vec4(base.rgb * weight + uPointLightColor * specular, base.a);
}
