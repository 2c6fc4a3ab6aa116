#version 150
in vec2 uv;

uniform sampler2D diffuseMap;

out vec4 fragColor;
#define M0 x
#define M1 M0 M0
#define M2 M1 M1
#define M3 M2 M2
#define M4 M3 M3
#define M5 M4 M4
#define M6 M5 M5
#define M7 M6 M6
#define M8 M7 M7
#define M9 M8 M8
#define M10 M9 M9
#define M11 M10 M10
#define M12 M11 M11
#define M13 M12 M12
#define M14 M13 M13
#define M15 M14 M14
#define M16 M15 M15
#define M17 M16 M16
#define M18 M17 M17
#define M19 M18 M18
#define M20 M19 M19
#define M21 M20 M20
#define M22 M21 M21
#define M23 M22 M22
#define M24 M23 M23
#define M25 M24 M24
#define M26 M25 M25
#define M27 M26 M26
#define M28 M27 M27
#define M29 M28 M28
#define M30 M29 M29
#define M31 M30 M30
#define M32 M31 M31
#define M33 M32 M32
#define M34 M33 M33
#define M35 M34 M34
#define M36 M35 M35
#define M37 M36 M36
#define M38 M37 M37
#define M39 M38 M38
#define M40 M39 M39
#define M41 M40 M40
#define M42 M41 M41
#define M43 M42 M42
#define M44 M43 M43
#define M45 M44 M44
#define M46 M45 M45
#define M47 M46 M46
#define M48 M47 M47
#define M49 M48 M48
#define M50 M49 M49
#define M51 M50 M50
#define M52 M51 M51
#define M53 M52 M52
#define M54 M53 M53
#define M55 M54 M54
#define M56 M55 M55
#define M57 M56 M56
#define M58 M57 M57
#define M59 M58 M58
#define M60 M59 M59
#define M61 M60 M60
#define M62 M61 M61
#define M63 M62 M62

void main()
{
    fragColor = texture(diffuseMap, uv);
    float x = 0.0;
    x = M63;
}
