// exercises: inverse() in a #version 140 shader (glium tutorial style); GLSL 1.40 spec section 8.5 lists inverse()
// REJECTED by glslangValidator 12.0.0: "'inverse' : no matching overloaded function found" -- glslang (like NVIDIA drivers) only declares inverse() from #version 150. Accepted variant: ../gl140_normal_map.vert (normal matrix uploaded as a uniform).
#version 140

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform vec3 lightPos;
uniform vec3 viewPos;

in vec3 position;
in vec3 normal;
in vec3 tangent;
in vec2 uv;

out vec2 texCoord;
out vec3 tangentLightPos;
out vec3 tangentViewPos;
out vec3 tangentFragPos;

void main()
{
    mat3 normalMatrix = transpose(inverse(mat3(model)));
    vec3 T = normalize(normalMatrix * tangent);
    vec3 N = normalize(normalMatrix * normal);
    T = normalize(T - dot(T, N) * N);
    vec3 B = cross(N, T);
    mat3 TBN = transpose(mat3(T, B, N));

    vec3 fragPos = vec3(model * vec4(position, 1.0));
    tangentLightPos = TBN * lightPos;
    tangentViewPos = TBN * viewPos;
    tangentFragPos = TBN * fragPos;
    texCoord = uv;

    gl_Position = projection * view * vec4(fragPos, 1.0);
}
