#version 150
// ---------------------------------------------------------------------------
// gloss_map.frag -- Blinn-Phong shading, specular strength from a gloss map.
//
// Blinn-Phong, one point light, everything in world space
//   N = normalize(interpolated normal)
//   L = normalize(lightPosition0 - P)        towards the light
//   V = normalize(cameraPosition - P)        towards the eye
//   H = normalize(L + V)                     half-way vector
//   diffuse  = albedo * lightColor0 * max(N.L, 0)
//   specular = k * lightColor0 * max(N.H, 0)^shininess      (only if N.L > 0)
//   colour   = ambient * albedo + diffuse + specular
//
// Why the half-way vector: N.H is 1 exactly when N bisects L and V, i.e. when
// the surface would mirror the light into the eye; raising it to a power
// shrinks the highlight as shininess grows.  The highlight is suppressed on
// faces turned away from the light (N.L <= 0), where N.H can still be > 0.
//
// Where k comes from
//   #ifdef GLOSS   k = glossMap.r       per texel: shiny where the map is white
//   #else          k = specularStrength one constant for the whole surface
//   The sampler and the uniform are each declared only in the variant that
//   uses it, so neither variant has an unused declaration.
// ---------------------------------------------------------------------------

in vec2 uv;
in vec3 worldPosition;
in vec3 worldNormal;

uniform sampler2D diffuseMap;
#ifdef GLOSS
uniform sampler2D glossMap;          // red channel = specular strength
#else
uniform float specularStrength;      // constant specular strength
#endif
uniform float shininess;             // Blinn-Phong exponent
uniform vec3 cameraPosition;         // world space
uniform vec3 lightPosition0;         // world space
uniform vec3 lightColor0;
#ifdef SHADOW
uniform sampler2DShadow shadowMap;   // light 0's depth, compared (1: lit, 0: shadowed)
uniform mat4 lightWorldToClip;       // light 0's view (GL clip depth, as viewToClip)
uniform float shadowBias;            // depth offset against self-shadowing (acne)
uniform vec2 shadowTexel;            // one texel of the shadow map
#endif

out vec4 fragColor;

const float ambient = 0.05;          // a little constant fill light

#ifdef SHADOW
// How much of light 0 reaches world point p: p in the light's view, its depth compared with the
// map's at four taps half a texel around it, averaged (percentage-closer filtering: a soft edge
// one texel wide instead of a stair-step). The map is drawn upside down as GL's rows run, so
// NDC (x, y) maps to (s, t) as for any 2D texture. Outside the light's view: lit. All four taps
// are taken before the test, so the lookups stay in uniform control flow.
float lightReaches(vec3 p)
{
    vec4 c = lightWorldToClip * vec4(p, 1.0);
    vec3 q = c.xyz / c.w * 0.5 + 0.5;
    float reference = q.z - shadowBias;
    float sum = texture(shadowMap, vec3(q.xy + vec2(-0.5, -0.5) * shadowTexel, reference))
              + texture(shadowMap, vec3(q.xy + vec2( 0.5, -0.5) * shadowTexel, reference))
              + texture(shadowMap, vec3(q.xy + vec2(-0.5,  0.5) * shadowTexel, reference))
              + texture(shadowMap, vec3(q.xy + vec2( 0.5,  0.5) * shadowTexel, reference));
    bool inside = c.w > 0.0
        && all(greaterThanEqual(q, vec3(0.0))) && all(lessThanEqual(q, vec3(1.0)));
    return inside ? sum * 0.25 : 1.0;
}
#endif

void main()
{
    vec3 N = normalize(worldNormal);
    vec3 L = normalize(lightPosition0 - worldPosition);
    vec3 V = normalize(cameraPosition - worldPosition);
    vec3 H = normalize(L + V);

    vec3 albedo = texture(diffuseMap, uv).rgb;

#ifdef GLOSS
    float k = texture(glossMap, uv).r;
#else
    float k = specularStrength;
#endif

    float NdotL = max(dot(N, L), 0.0);
    float spec = NdotL > 0.0 ? pow(max(dot(N, H), 0.0), shininess) : 0.0;

#ifdef SHADOW
    float lit = lightReaches(worldPosition);
#else
    float lit = 1.0;
#endif

    vec3 colour = ambient * albedo
                + lit * (albedo * lightColor0 * NdotL
                         + k * lightColor0 * spec);
    fragColor = vec4(colour, 1.0);
}
