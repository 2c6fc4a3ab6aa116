#version 330
uniform float big[100000];
out vec4 o;
void main() { o = vec4(big[7]); }
