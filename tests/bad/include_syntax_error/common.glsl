// common.glsl
vec4 tint(vec4 c)
{
    return c * 0.5 +;
}
