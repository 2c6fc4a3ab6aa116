// exercises: GLSL 1.40 sampler2DArray terrain splatting: texture(sampler2DArray, vec3(uv, layer)) with the layer from a material id and a weight map, textureSize on the array (ivec3)
#version 140

uniform sampler2DArray terrainLayers;
uniform sampler2D weightMap;
uniform float tiling;

in vec2 texCoord;
in float slope;

out vec4 fragColor;

void main()
{
    vec4 w = texture(weightMap, texCoord);
    vec2 uv = texCoord * tiling;
    vec3 c = texture(terrainLayers, vec3(uv, 0.0)).rgb * w.r
           + texture(terrainLayers, vec3(uv, 1.0)).rgb * w.g
           + texture(terrainLayers, vec3(uv, 2.0)).rgb * w.b;
    float rockLayer = float(textureSize(terrainLayers, 0).z - 1);
    vec3 rock = texture(terrainLayers, vec3(uv * 0.5, rockLayer)).rgb;
    c = mix(c, rock, smoothstep(0.6, 0.8, slope));
    fragColor = vec4(c, 1.0);
}
