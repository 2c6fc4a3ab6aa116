#version 150
in vec2 uv;
out vec4 fragColor;
// B10 doubles A ten times, but A is defined after it: when B10 is defined its estimate is
// 1024 tokens. A is then defined as C15, 32768 tokens, and B10 grows to 2^25.
#define B1 A A
#define B2 B1 B1
#define B3 B2 B2
#define B4 B3 B3
#define B5 B4 B4
#define B6 B5 B5
#define B7 B6 B6
#define B8 B7 B7
#define B9 B8 B8
#define B10 B9 B9
#define C1 x x
#define C2 C1 C1
#define C3 C2 C2
#define C4 C3 C3
#define C5 C4 C4
#define C6 C5 C5
#define C7 C6 C6
#define C8 C7 C7
#define C9 C8 C8
#define C10 C9 C9
#define C11 C10 C10
#define C12 C11 C11
#define C13 C12 C12
#define C14 C13 C13
#define C15 C14 C14
#define A C15
void main()
{
    fragColor = vec4(B10);
}
