// exercises: height-based colour ramp with smoothstep and mix, detail texture tiling
#version 120

uniform sampler2D detailMap;
uniform float detailRepeat;

varying vec2 uv;
varying float height;

void main()
{
    vec3 grass = vec3(0.2, 0.5, 0.1);
    vec3 rock  = vec3(0.45, 0.4, 0.35);
    vec3 snow  = vec3(0.95, 0.95, 1.0);

    vec3 color = mix(grass, rock, smoothstep(0.3, 0.6, height));
    color = mix(color, snow, smoothstep(0.75, 0.9, height));
    color *= texture2D(detailMap, uv * detailRepeat).rgb * 2.0;
    gl_FragColor = vec4(color, 1.0);
}
