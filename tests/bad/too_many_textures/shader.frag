#version 150
in vec2 uv;
out vec4 fragColor;
// 17 textures: WebGPU has 16 per stage.
uniform sampler2D map0;
uniform sampler2D map1;
uniform sampler2D map2;
uniform sampler2D map3;
uniform sampler2D map4;
uniform sampler2D map5;
uniform sampler2D map6;
uniform sampler2D map7;
uniform sampler2D map8;
uniform sampler2D map9;
uniform sampler2D map10;
uniform sampler2D map11;
uniform sampler2D map12;
uniform sampler2D map13;
uniform sampler2D map14;
uniform sampler2D map15;
uniform sampler2D map16;
void main()
{
    vec4 sum = vec4(0.0);
    sum += texture(map0, uv);
    sum += texture(map1, uv);
    sum += texture(map2, uv);
    sum += texture(map3, uv);
    sum += texture(map4, uv);
    sum += texture(map5, uv);
    sum += texture(map6, uv);
    sum += texture(map7, uv);
    sum += texture(map8, uv);
    sum += texture(map9, uv);
    sum += texture(map10, uv);
    sum += texture(map11, uv);
    sum += texture(map12, uv);
    sum += texture(map13, uv);
    sum += texture(map14, uv);
    sum += texture(map15, uv);
    sum += texture(map16, uv);
    fragColor = sum / 17.0;
}
