// common.glsl
vec4 tint(vec4 c, vec2 t)
{
    return c * t.xyz.x;
}
