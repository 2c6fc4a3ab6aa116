// exercises: GLSL 1.10 a loose uniform mat2 (a texture-coordinate rotation and scale set with glUniformMatrix2fv) applied about the texture centre, plus a uniform vec2 offset
// pending: E0300 a loose uniform mat2 goes into effectc's std140 uniform block, where naga refuses matCx2: unsupported matrix of the form matCx2 (in this case mat2x2) in std140 block layout (gfx-rs/wgpu#4375)
#version 110

uniform sampler2D tex;
uniform mat2 uvTransform;
uniform vec2 uvOffset;

varying vec2 uv;

void main()
{
    mat2 m = uvTransform + mat2(1.0);          // the oracle's zero matrix still maps somewhere
    vec2 p = m * (uv - 0.5) + 0.5 + (uvOffset - 0.5) * 0.1;
    gl_FragColor = vec4(texture2D(tex, p).rgb, 1.0);
}
