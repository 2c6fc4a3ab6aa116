// exercises: GLSL 1.50 built-in constants gl_MaxDrawBuffers, gl_MaxTextureImageUnits, gl_MaxVertexAttribs, gl_MaxClipDistances, gl_MaxVaryingComponents, gl_MaxCombinedTextureImageUnits, gl_MaxFragmentUniformComponents, used in constant expressions clamped to the spec's minimums so every driver computes the same value
// pending: E0300 GLSL error: Unknown variable: gl_MaxDrawBuffers (built-in implementation constants)
#version 150

const int drawBuffers = min(gl_MaxDrawBuffers, 8);                   // >= 8
const int units = min(gl_MaxTextureImageUnits, 16);                  // >= 16
const int attribs = min(gl_MaxVertexAttribs, 16);                    // >= 16
const int clips = min(gl_MaxClipDistances, 8);                       // >= 8
const int varyings = min(gl_MaxVaryingComponents, 60);               // >= 60
const int combined = min(gl_MaxCombinedTextureImageUnits, 48);       // >= 48
const int fragUniforms = min(gl_MaxFragmentUniformComponents, 1024); // >= 1024

uniform sampler2D image;

in vec2 uv;
out vec4 fragColor;

void main()
{
    float k = float(drawBuffers + units + attribs + clips) / 48.0;            // 1.0
    float m = float(varyings + combined) / 108.0 * float(fragUniforms) / 1024.0; // 1.0
    vec3 c = texture(image, uv).rgb * k * m;
    fragColor = vec4(c, 1.0);
}
