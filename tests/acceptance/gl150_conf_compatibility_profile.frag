// exercises: GLSL 1.50 compatibility profile (#version 150 compatibility): gl_FragColor, texture2D and the varying keyword still available next to 1.50 features (texture(), inverse() of a built-in-free matrix), a uniform sampler2D
#version 150 compatibility

uniform sampler2D tex;
varying vec2 uv;

void main()
{
    vec4 a = texture2D(tex, uv);
    vec4 b = texture(tex, uv.yx);
    mat2 m = inverse(mat2(2.0, 0.0, 0.0, 4.0));
    vec2 s = m * vec2(1.0);
    gl_FragColor = vec4(a.rgb * 0.6 + b.rgb * 0.3 + vec3(s, 0.0) * 0.2, 1.0);
}
