// exercises: GLSL 1.10 user identifiers that are keywords, reserved words or built-in names in WGSL (var, let, fn, loop, select, ptr, array, f32, override, alias, bitcast, target, self, local, fragColor) and names like a translator's temporaries, in globals, functions, parameters, struct types and members
#version 110

struct array {
    vec3 let;
    float fn;
};

uniform float override;
uniform vec3 target;

varying vec2 loop;
varying vec3 self;

float select(float f32, float ptr)
{
    return mix(f32, ptr, 0.5);
}

vec3 bitcast(array alias)
{
    return alias.let * alias.fn;
}

void main()
{
    float var = select(loop.x, loop.y);
    array local = array(self, 0.5 + 0.5 * override);
    vec3 fragColor = bitcast(local) + target * 0.2;
    float _e3 = var * 0.3;
    float main_1 = 0.1;
    gl_FragColor = vec4(clamp(fragColor + vec3(_e3, main_1, 0.0), 0.0, 1.0), 1.0);
}
