// exercises: #version 110, varying input, gl_FragColor, loose uniform float
#version 110

uniform float alpha;

varying vec3 vColor;

void main()
{
    gl_FragColor = vec4(vColor, alpha);
}
