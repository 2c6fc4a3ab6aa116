// exercises: #version 400 core double-precision types: double and dvec2 locals, lf literals, a dmat2, double(float) and float(double) conversions, a deep Mandelbrot zoom iterated in doubles with a constant bound
// pending: E0300 GLSL error: NotSupported64BitLiteral; Unknown variable: lf (double, dvec2, dmat2 and lf literals)
#version 400 core
uniform dvec2 center;
uniform double zoom;

in vec2 vUv;
out vec4 FragColor;

void main()
{
    dvec2 c = dvec2(-0.743643887037151lf, 0.131825904205330lf) + (dvec2(vUv) - 0.5lf) * 0.0002lf + center * 1e-9lf;
    dvec2 z = dvec2(0.0lf);
    dmat2 rot = dmat2(1.0lf);
    int n = 0;
    for (int i = 0; i < 64; ++i) {
        z = dvec2(z.x * z.x - z.y * z.y, 2.0lf * z.x * z.y) + c;
        if (dot(z, z) > 4.0lf)
            break;
        n++;
    }
    double t = double(n) / 64.0lf + zoom * 0.0lf;
    vec2 r = vec2(rot * z);
    FragColor = vec4(float(t), float(t * t), 0.5 + 0.0 * r.x, 1.0);
}
