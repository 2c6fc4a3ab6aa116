// exercises: GLSL 1.10 object-space Blinn-Phong from interpolated vectors, a texture on gl_TexCoord[0].st and a factor from gl_TexCoord[0].p, gl_FrontMaterial diffuse/specular/shininess, gl_LightSource[0].diffuse
#version 110

uniform sampler2D albedo;

varying vec3 objNormal;
varying vec3 objView;
varying vec3 objLight;

void main()
{
    vec3 n = normalize(objNormal);
    vec3 l = normalize(objLight);
    vec3 v = normalize(objView);
    vec3 h = normalize(l + v);
    vec3 tex = texture2D(albedo, gl_TexCoord[0].st).rgb;
    float diff = max(dot(n, l), 0.0);
    float spec = pow(max(dot(n, h), 0.0), max(gl_FrontMaterial.shininess, 4.0));
    vec3 c = tex * (0.2 + gl_FrontMaterial.diffuse.rgb * gl_LightSource[0].diffuse.rgb * diff)
           + gl_FrontMaterial.specular.rgb * spec * 0.5;
    gl_FragColor = vec4(clamp(c * gl_TexCoord[0].p, 0.0, 1.0), 1.0);
}
