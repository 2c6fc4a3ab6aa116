// exercises: isnan/isinf on float and vectors (naga cannot write them to WGSL; effectc polyfills them exactly on the bits), bvec results with any()
#version 330 core
in vec2 vUv;
in vec3 vNormal;
out vec4 fragColor;
uniform sampler2D image;
void main() {
    float ratio = vUv.x / vUv.y;
    if (isnan(ratio) || isinf(ratio))
        ratio = 0.0;
    vec3 n = normalize(vNormal);
    if (any(isnan(n)) || any(isinf(n)))
        n = vec3(0.0, 0.0, 1.0);
    fragColor = texture(image, vUv) * vec4(n * 0.5 + 0.5, 1.0) * ratio;
}
