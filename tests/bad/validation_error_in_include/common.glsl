// common.glsl
vec4 tint(vec4 c)
{
    vec4 r = c.rgb * 0.5;
    return r;
}
