// b.glsl
#include "a.glsl"
