// exercises: #version 150 compatibility fragment stage writing gl_FragColor with user `in` varyings, gl_FragCoord.z blended in, texture() on a sampler2D
#version 150 compatibility

uniform sampler2D tex;

in vec2 uv;
in vec3 shade;

void main()
{
    float d = gl_FragCoord.z;
    vec3 c = texture(tex, uv).rgb * shade;
    c = mix(c, vec3(d), 0.2);
    gl_FragColor = vec4(c, 1.0);
}
