// exercises: GLSL 1.10 texture2D (no Lod suffix) in a vertex shader: the vertex stage has no derivatives, so the base level is read (GLSL 1.10 section 8.7), used for height displacement; textureCube in the vertex stage for a per-vertex sky colour
#version 110

uniform sampler2D heightMap;
uniform samplerCube sky;
uniform mat4 modelViewProjection;
uniform float heightScale;

attribute vec3 position;
attribute vec3 normal;
attribute vec2 texcoord;

varying vec3 vColor;

void main()
{
    float h = texture2D(heightMap, texcoord).r;
    vec3 skyColor = textureCube(sky, normal + vec3(position.xy * 0.5, 0.0)).rgb;
    vColor = mix(vec3(h), skyColor, 0.4);
    gl_Position = modelViewProjection * vec4(position + normal * h * heightScale * 0.2, 1.0);
}
