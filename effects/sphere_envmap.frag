#version 150
// ---------------------------------------------------------------------------
// sphere_envmap.frag -- reflect in eye space, then map the reflection to the
// sphere-map image.
//
// The math (as in OpenGL's GL_SPHERE_MAP texgen)
//   u = normalize(eye-space position)       eye -> surface, eye at the origin
//   r = reflect(u, n)                       unit reflection vector
//   m = 2 * sqrt(rx^2 + ry^2 + (rz + 1)^2)
//   uv = r.xy / m + 0.5
//
// Why this formula
//   On the mirror ball seen along -z, the ball's normal at a point is the
//   half-way vector between the reflected direction r and the direction back
//   to the viewer, (0, 0, 1): h = (r + (0,0,1)) / |r + (0,0,1)|.  The image
//   position of that point is just h.xy in [-1, 1], and
//   |r + (0,0,1)| = sqrt(rx^2 + ry^2 + (rz+1)^2) = m / 2.  So
//   h.xy = 2 r.xy / m, and scaling [-1,1] to [0,1] gives uv = r.xy/m + 0.5.
//
// The singular direction (m -> 0)
//   m = 0 exactly when r = (0, 0, -1): a ray reflected straight away from the
//   viewer, which happens at grazing angles near silhouettes.  The whole
//   outer rim circle of the map is that single direction, so the mapping has
//   no unique answer there, and r.xy / m is 0/0.  We clamp m to 1e-6: this
//   cannot make the image right at that point (nothing can), but it turns a
//   NaN/Inf into a finite uv on or near the rim, and ClampToEdge keeps the
//   lookup inside the image.  The derivatives of uv explode there, so the
//   hardware also picks a very coarse mip level along silhouettes -- a
//   blurry but stable fringe instead of sparkling garbage.
// ---------------------------------------------------------------------------

in vec3 viewPosition;
in vec3 viewNormal;

uniform sampler2D sphereMap;

out vec4 fragColor;

void main()
{
    vec3 u = normalize(viewPosition);
    vec3 n = normalize(viewNormal);
    vec3 r = reflect(u, n);

    float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
    vec2 uv = r.xy / max(m, 1e-6) + 0.5;

    fragColor = vec4(texture(sphereMap, uv).rgb, 1.0);
}
