#version 120
uniform sampler2D diffuseMap;
varying vec3 normal;
varying vec3 eyePosition;
varying vec3 halfVector;
varying vec2 uv;

void main()
{
    vec3 n = normalize(normal);
    vec3 l0 = normalize(gl_LightSource[0].position.xyz - eyePosition);
    vec3 l1 = normalize(gl_LightSource[1].position.xyz - eyePosition);
    float diffuse = 0.7 * max(dot(n, l0), 0.0) + 0.3 * max(dot(n, l1), 0.0);
    float specular = pow(max(dot(n, normalize(halfVector)), 0.0), 24.0);
    gl_FragColor = vec4(texture2D(diffuseMap, uv).rgb * (0.15 + diffuse) + vec3(0.5 * specular), 1.0);
}
