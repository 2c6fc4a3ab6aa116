// exercises: #version 450 core a user clip plane written to the implicitly sized built-in gl_ClipDistance[0] (no redeclaration), the plane from a uniform, gl_Position through modelViewProjection
// pending: E0301 gl_ClipDistance without a redeclaration: Type [N] '' is invalid: Field 'gl_ClipDistance' can't be dynamically-sized
#version 450 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aUv;

uniform mat4 modelViewProjection;
uniform vec4 clipPlane;

out vec2 vUv;

void main()
{
    gl_ClipDistance[0] = dot(aPos.xy, normalize(clipPlane.xy + 0.1)) + (clipPlane.w - 0.5) * 0.5;
    vUv = aUv;
    gl_Position = modelViewProjection * vec4(aPos, 1.0);
}
