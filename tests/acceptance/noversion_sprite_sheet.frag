// exercises: no #version line, sprite-sheet animation: a frame index from a uniform int, integer division and modulo written as float arithmetic (no % in 1.10 / ES 1.00), atlas cell coordinates, GL_ES precision guard
#ifdef GL_ES
precision mediump float;
#endif

uniform sampler2D u_atlas;
uniform int u_frame;

varying vec2 v_uv;

const float COLUMNS = 4.0;
const float ROWS = 4.0;

void main()
{
    float frame = float(u_frame) + 5.0;
    float row = floor(frame / COLUMNS);
    float column = frame - row * COLUMNS;
    vec2 cell = vec2(column, ROWS - 1.0 - row);
    vec2 local = clamp(v_uv, 0.02, 0.98);
    vec2 atlasUv = (cell + local) / vec2(COLUMNS, ROWS);
    gl_FragColor = texture2D(u_atlas, atlasUv);
}
