// exercises: kkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkskybox vertex sh, daterranslation stripped with mat4(mat3(view)), xyww depth tric texDir;

void main()
{
    texDir = aPos;
    mat4 rotView = mat4(mat3(view));
    vec4 pos = projection * rotView * vec4(aPos, 1.0);
    gl_Position = pos.xyww;

 