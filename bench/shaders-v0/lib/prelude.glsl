// prelude.glsl — include at the top of a scene: common types and uniforms plus the pure
// function libraries (SDFs, combinations, transforms, textures, fractals).
#include "common.glsl"
#include "sdf.glsl"
#include "ops.glsl"
#include "transforms.glsl"
#include "textures.glsl"
#include "fractal.glsl"
#include "lights.glsl"
