#version 150
// ---------------------------------------------------------------------------
// multitexture_light.frag -- choose dayMap or nightMap by diffuse light.
//
// Diffuse (Lambert) lighting from two point lights
//   L_i = normalize(lightPosition_i - P)
//   E   = max(N.L0, 0) * lightColor0 + max(N.L1, 0) * lightColor1
//   E is the irradiance colour; its luminance
//   lit = dot(E, (0.2126, 0.7152, 0.0722))   (Rec. 709 weights)
//   is a single "how lit is this texel" number.
//
// The switch
//   w = smoothstep(0, transitionWidth, lit)
//   colour = mix(night, day * E, w)
//   smoothstep is 0 below 0, 1 above transitionWidth, and a smooth S-curve
//   (3t^2 - 2t^3) in between.  A hard step (lit > 0) would give an aliased,
//   pixel-sharp terminator; the S-curve gives a twilight band whose width is
//   transitionWidth in units of luminance.  The day colour is shaded by E;
//   the night colour is emissive and used as is.
// ---------------------------------------------------------------------------

in vec2 uv;
in vec3 worldPosition;
in vec3 worldNormal;

uniform sampler2D dayMap;
uniform sampler2D nightMap;
uniform vec3 lightPosition0;     // world space
uniform vec3 lightPosition1;     // world space
uniform vec3 lightColor0;
uniform vec3 lightColor1;
uniform float transitionWidth;   // width of the twilight band, in luminance

out vec4 fragColor;

void main()
{
    vec3 N = normalize(worldNormal);
    vec3 L0 = normalize(lightPosition0 - worldPosition);
    vec3 L1 = normalize(lightPosition1 - worldPosition);

    vec3 E = max(dot(N, L0), 0.0) * lightColor0
           + max(dot(N, L1), 0.0) * lightColor1;
    float lit = dot(E, vec3(0.2126, 0.7152, 0.0722));

    // max() keeps smoothstep's edges ordered (edge0 < edge1) even if the
    // width is set to 0.
    float w = smoothstep(0.0, max(transitionWidth, 1e-4), lit);

    vec3 day = texture(dayMap, uv).rgb * E;
    vec3 night = texture(nightMap, uv).rgb;
    fragColor = vec4(mix(night, day, w), 1.0);
}
