// exercises: GLSL 1.50 post-processing selector: switch on a uniform int with texture() in each case (uniform control flow, no W0030), a constant 3x3 loop of texelFetch-free taps, sepia and grayscale
#version 150

uniform sampler2D scene;
uniform int effect; // 0 none, 1 grayscale, 2 sepia, 3 sharpen
uniform vec2 texelSize;

in vec2 uv;
out vec4 fragColor;

void main()
{
    vec3 c = vec3(0.0);
    switch (effect) {
    case 1:
        c = vec3(dot(texture(scene, uv).rgb, vec3(0.299, 0.587, 0.114)));
        break;
    case 2: {
        vec3 s = texture(scene, uv).rgb;
        c = vec3(dot(s, vec3(0.393, 0.769, 0.189)),
                 dot(s, vec3(0.349, 0.686, 0.168)),
                 dot(s, vec3(0.272, 0.534, 0.131)));
        break;
    }
    case 3:
        for (int y = -1; y <= 1; y++) {
            for (int x = -1; x <= 1; x++) {
                float k = (x == 0 && y == 0) ? 9.0 : -1.0;
                c += k * texture(scene, uv + vec2(x, y) * texelSize).rgb;
            }
        }
        break;
    default:
        c = texture(scene, uv).rgb;
        break;
    }
    fragColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
