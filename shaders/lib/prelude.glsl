// prelude.glsl — include at the top of a scene: common types and uniforms plus the pure
// function libraries (SDFs in 3D and 2D, operators, transforms, hg_sdf's domain operators,
// combinators and polyhedra, textures, fractals); the convention is atop sdf.glsl.
#include "common.glsl"
#include "sdf.glsl"
#include "sdf2d.glsl"
#include "ops.glsl"
#include "transforms.glsl"
#include "domain.glsl"
#include "combinators.glsl"
#include "polyhedra.glsl"
#include "textures.glsl"
#include "fractal.glsl"
#include "lights.glsl"
