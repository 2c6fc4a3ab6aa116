// exercises: no #version line, vertex texture fetch with texture2DLod (core in ES 1.00 and desktop 1.10 vertex shaders; the extension line is only for glslang's desktop check), #ifdef GL_ES, attribute/varying, flag-wave displacement
#ifndef GL_ES
#extension GL_ARB_shader_texture_lod : enable
#endif

uniform sampler2D windMap;
uniform mat4 mvpMatrix;
uniform float time;

attribute vec3 position;
attribute vec2 texCoord;

varying vec2 vTexCoord;
varying float vShade;

void main()
{
    float wind = texture2DLod(windMap, vec2(texCoord.x + time * 0.1, 0.5), 0.0).r;
    float wave = sin(texCoord.x * 10.0 + time * 3.0) * texCoord.x * wind;
    vTexCoord = texCoord;
    vShade = 0.75 + 0.25 * cos(texCoord.x * 10.0 + time * 3.0);
    gl_Position = mvpMatrix * vec4(position.x, position.y + wave * 0.2, position.z + wave * 0.1, 1.0);
}
