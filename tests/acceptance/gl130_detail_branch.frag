// exercises: GLSL 1.30 texture() inside a branch on a texture read (detail texture only where the splat mask says so: divergent, W0030), textureLod-free sampling in an else branch on a varying distance
#version 130

uniform sampler2D baseMap;
uniform sampler2D splatMask;
uniform sampler2D rockDetail;
uniform sampler2D grassDetail;
uniform float detailDistance;

in vec2 texCoord;
in float viewDistance;

out vec4 fragColor;

void main()
{
    vec4 base = texture(baseMap, texCoord);
    float mask = texture(splatMask, texCoord).r;
    vec3 detail = vec3(1.0);
    if (viewDistance < detailDistance) {
        if (mask > 0.5)
            detail = texture(rockDetail, texCoord * 16.0).rgb * 2.0;
        else
            detail = texture(grassDetail, texCoord * 24.0).rgb * 2.0;
        detail = mix(detail, vec3(1.0), viewDistance / detailDistance);
    }
    fragColor = vec4(base.rgb * detail, base.a);
}
