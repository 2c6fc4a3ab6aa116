// exercises: GLSL 1.20 early return from main on a varying before texture2D (the sample after it is in non-uniform control flow: W0030)
#version 120
uniform sampler2D tex;
varying vec2 uv;
varying float fade;

void main()
{
    if (fade <= 0.0) {
        gl_FragColor = vec4(0.0);
        return;
    }
    gl_FragColor = texture2D(tex, uv) * fade;
}
