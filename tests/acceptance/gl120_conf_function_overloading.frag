// exercises: GLSL 1.20 function overloading on parameter types: one name for float, vec2, vec3, vec4, int, bool and a struct, overloads differing only in in/out-ness not being allowed (so not tried), a call with an int argument selecting the int overload over implicit conversion, an overload that calls another overload, user overloads of a name next to a built-in's (a user function named like no built-in)
#version 120

uniform sampler2D tex;
varying vec2 uv;

struct Pair { float a; float b; };

float weigh(float x) { return x * 0.5; }
float weigh(vec2 x)  { return dot(x, vec2(0.25)); }
float weigh(vec3 x)  { return dot(x, vec3(1.0 / 3.0)) * 0.8; }
float weigh(vec4 x)  { return weigh(x.xyz) * x.w; }
float weigh(int x)   { return float(x) * 0.1; }
float weigh(bool x)  { return x ? 0.2 : 0.05; }
float weigh(Pair p)  { return weigh(vec2(p.a, p.b)); }
float weigh(float x, float y) { return weigh(x) + weigh(y) * 0.5; }

void main()
{
    vec4 t = texture2D(tex, uv);
    vec3 col;
    col.r = weigh(uv.x) + weigh(3) + weigh(t);
    col.g = weigh(uv) + weigh(uv.y > 0.5) + weigh(Pair(uv.y, t.g));
    col.b = weigh(t.rgb) + weigh(uv.x, uv.y) * 0.5;
    gl_FragColor = vec4(clamp(col, 0.0, 1.0), 1.0);
}
