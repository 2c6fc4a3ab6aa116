// exercises: GLSL 1.10 array writes through a post-incremented index (a[n++] = ...), pre-increment in the index of a plain assignment, nested indexing a[order[i]], a const int index array, compound assignment on an indexed element
#version 110

varying vec3 color;
varying vec2 uv;

void main()
{
    float a[4];
    int n = 0;
    a[n++] = color.r;
    a[n++] = color.g;
    a[n++] = color.b;
    a[n] = uv.x;                      // n == 3
    int order[4];
    order[0] = 3; order[1] = 0; order[2] = 2; order[3] = 1;
    int k = 0;
    a[++k] = a[1] * 0.5;              // plain assignment through a pre-incremented index: a[1] halved
    a[k + 1] *= 0.9;                  // compound assignment on an indexed element (side-effect free index)
    vec4 shuffled = vec4(a[order[0]], a[order[1]], a[order[2]], a[order[3]]);
    gl_FragColor = vec4(shuffled.xyz * 0.8 + shuffled.w * 0.2, 1.0);
}
