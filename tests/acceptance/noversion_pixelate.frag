// exercises: no #version line, pixelation post effect: floor-quantised texture coordinates at cell centres (texture2D with a negative LOD bias against the derivative spikes at cell borders), a smooth cell border darkening via fract and smoothstep, GL_ES precision guard
#ifdef GL_ES
precision mediump float;
#endif

uniform sampler2D u_texture;
uniform float u_cells;

varying vec2 v_texCoord;

void main()
{
    float cells = 6.0 + u_cells * 8.0;
    vec2 cell = floor(v_texCoord * cells);
    vec2 centre = (cell + 0.5) / cells;
    // the quantised coordinate jumps at cell borders, where its derivatives (and so the
    // implicit LOD) spike; a strong negative bias keeps every cell on the base level
    vec3 c = texture2D(u_texture, centre, -4.0).rgb;
    vec2 f = fract(v_texCoord * cells);
    float border = smoothstep(0.0, 0.15, f.x) * smoothstep(0.0, 0.15, f.y);
    gl_FragColor = vec4(c * (0.7 + 0.3 * border), 1.0);
}
