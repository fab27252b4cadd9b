// common.glsl — what every marchlab scene shares: standard uniforms (Shadertoy names),
// the host camera, outputs, the Material/Hit types and the evaluation counters.
// Include first (prelude.glsl does).

uniform vec3 iResolution;      // full image size in pixels
uniform float iTime;           // seconds
uniform float iTimeDelta;
uniform int iFrame;
uniform vec4 iMouse;
uniform vec2 uTileOffset;      // pixel offset of this tile within the full image
uniform vec2 uJitter;          // subpixel offset of this sample (progressive refinement)
uniform int uZero;             // always 0: a loop starting at it is not unrolled, so the
                               // scene SDF inside is compiled once, not once per iteration
uniform vec3 uCamPos;          // camera position (host re-centres far cameras)
uniform mat3 uCamRot;          // world_from_view: columns right, up, back
uniform float uCamTanHalfFov;  // tan(vertical fov / 2)

layout(location = 0) out vec4 fragColor;
layout(location = 1) out vec4 fragStats;   // evals, steps, distance travelled, NaN/Inf flag
#ifdef MARCH_DEPTH_REUSE
// x: how far this pixel's cone is proven empty (depth_reuse; attached for a first sample only).
layout(location = 2) out vec4 fragReuse;
#endif

const float INF = 1e30;
const float PI = 3.14159265358979;

// Surface properties carried by Hit so materials blend through smooth combinations.
struct Material {
    vec3 color;
    float reflectivity;   // 0..1 share of the reflected ray
    float refractivity;   // 0..1 share of the refracted ray
    float ior;            // index of refraction
    float specular;       // Blinn-Phong specular strength
    float shininess;      // Blinn-Phong exponent
    int texture;          // 0 none, >0 scene-defined texture id
};

struct Hit {
    float d;       // signed distance
    Material m;
};

Material mat(vec3 color) {
    return Material(color, 0.0, 0.0, 1.5, 0.5, 32.0, 0);
}

Material matMirror(vec3 color, float reflectivity) {
    return Material(color, reflectivity, 0.0, 1.5, 1.0, 128.0, 0);
}

Material matGlass(vec3 tint, float refractivity, float ior) {
    return Material(tint, 0.0, refractivity, ior, 1.0, 128.0, 0);
}

Material matTextured(vec3 color, int tex) {
    return Material(color, 0.0, 0.0, 1.5, 0.3, 16.0, tex);
}

Material mixMaterial(Material a, Material b, float t) {
    return Material(mix(a.color, b.color, t), mix(a.reflectivity, b.reflectivity, t),
        mix(a.refractivity, b.refractivity, t), mix(a.ior, b.ior, t),
        mix(a.specular, b.specular, t), mix(a.shininess, b.shininess, t),
        t < 0.5 ? a.texture : b.texture);
}

// Counters written to fragStats; the marcher and map() increment them.
int gEvals = 0;
int gSteps = 0;
// cone_prepass: where this pixel's primary ray may start (free space up to there), and the
// pre-pass's evaluations for its tile shared out per pixel.
float gConeStart = 0.0;
float gEvalsShared = 0.0;
// depth_reuse: while gFreeTrack, the primary march extends gFreeTo, the distances up to which
// four cones of half-angles atan(gFreeTan) around its ray are proven empty (marcher.glsl):
// x the widest (every later ray of the pixel), then narrower ones (those nearer its centre).
bool gFreeTrack = false;
vec4 gFreeTan = vec4(0.0);
vec4 gFreeTo = vec4(0.0);
ivec4 gFreeSteps = ivec4(0);   // the march's steps taken when gFreeTo was last extended
int gStartStep = 0;      // the primary march resumes one: its step count starts here
int gStartFrom = 0;      // 1: the primary march starts where depth_reuse proved it may
// The marched field already evaluated at t = gKnownAt (depth_reuse's check of its start):
// the march's first step there takes it instead of evaluating again. -1: none.
float gKnownAt = -1.0;
float gKnownField = 0.0;
#ifdef MARCH_FORWARD_NORMALS
// The marched field's last evaluation (t along the march, the value): a hit's normal takes
// it as its centre tap (lighting.glsl hitNormal).
float gLastAt = -1.0;
float gLastField = 0.0;
#endif

#if defined(VIEW_MODE) && !defined(NUMERICS_PASS)
#if VIEW_MODE == VIEW_LIPSCHITZ || VIEW_MODE == VIEW_OVERSHOOT
#define NUMERICS_VIEW
#endif
#endif
#if defined(NUMERICS_PASS) || defined(NUMERICS_VIEW)
// The numerics check along every primary and shadow ray: the largest secant slope
// |d1 - d0| / |t1 - t0| between consecutive samples (above 1 the field is no distance
// there), where along the ray it was, and whether a step of at most d landed at d < 0.
#define TRACK_NUMERICS
float gMaxSlope = 0.0;
float gSlopeT = -1.0;
bool gOvershoot = false;
bool gBadField = false;
float gPrevT = 0.0;
float gPrevD = 0.0;
bool gHavePrev = false;
bool gPrevPlain = false;

// A new ray begins: no previous sample.
void numericsBegin() {
    gHavePrev = false;
}

// The field read d at t; plainStep: the step that led here was at most the previous d.
void numericsSample(float t, float d, bool plainStep, bool primary) {
    if (isnan(d) || isinf(d)) gBadField = true;
    if (gHavePrev) {
        float dt = abs(t - gPrevT);
        if (dt > 1e-4 * max(1.0, t)) {
            float slope = abs(d - gPrevD) / dt;
            if (slope > gMaxSlope) {
                gMaxSlope = slope;
                gSlopeT = primary ? t : -1.0;
            }
        }
        if (gPrevPlain && gPrevD > 0.0 && d < -1e-6 * max(1.0, t)) gOvershoot = true;
    }
    gPrevT = t;
    gPrevD = d;
    gHavePrev = true;
    gPrevPlain = plainStep;
}
#endif
