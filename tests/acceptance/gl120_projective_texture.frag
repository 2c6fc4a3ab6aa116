// exercises: texture2DProj, back-projection guard on q, lambert term, uniform vec3 projectorPos
#version 120

uniform sampler2D projectedTexture;
uniform vec3 projectorPos;
uniform vec3 baseColor;

varying vec4 projCoord;
varying vec3 worldNormal;
varying vec3 worldPos;

void main()
{
    vec3 n = normalize(worldNormal);
    vec3 l = normalize(projectorPos - worldPos);
    float ndotl = max(dot(n, l), 0.0);

    vec3 projected = vec3(0.0);
    if (projCoord.q > 0.0)
        projected = texture2DProj(projectedTexture, projCoord).rgb;

    gl_FragColor = vec4(baseColor * 0.2 + projected * ndotl, 1.0);
}
