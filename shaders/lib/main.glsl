// main.glsl — include at the end of a scene: core.glsl (map, marcher, lighting, optics,
// render) plus main(): camera ray, debug views and the stats output.
#include "core.glsl"

vec3 heat(float x) {
    x = clamp(x, 0.0, 1.0);
    return clamp(vec3(1.5 * x, 1.5 * x - 0.5, 3.0 * x - 2.0) + vec3(0.0, 0.0, 0.3 * (1.0 - x) * step(x, 0.33)), 0.0, 1.0);
}

// The primary ray through pixel coordinate fc of an image res pixels large.
vec3 cameraRay(vec2 fc, vec2 res) {
    vec2 uv = (2.0 * fc - res) / res.y;
    return normalize(uCamRot * vec3(uv * uCamTanHalfFov, -1.0));
}

// The ray and shading options of pixel coordinate fragCoord in an image res pixels large.
void pixelRay(vec2 fragCoord, vec2 res, out vec3 rd, out ShadeOptions o) {
    vec2 fc = fragCoord;
    vec2 optionsUv = fragCoord / res;
#ifdef SCENE_GRID
    // Side-by-side figures: the whole view repeated in a grid of cells, options per cell.
    vec2 cellSize = res / SCENE_GRID;
    vec2 cellIndex = min(floor(fc / cellSize), SCENE_GRID - 1.0);
    fc -= cellIndex * cellSize;
    res = cellSize;
    optionsUv = (cellIndex + 0.5) / SCENE_GRID;
#endif
    rd = cameraRay(fc, res);
    o = defaultOptions();
#ifdef SCENE_OPTIONS
    sceneOptions(optionsUv, o);
#endif
}

// CONE_TILE (pixels per pre-pass tile side) is defined by the host with MARCH_CONE_PREPASS
// (scene::CONE_TILE), which sizes the pre-pass target from the same number.
#if defined(MARCH_CONE_PREPASS) && !defined(SCENE_GRID)
#define CONE_ON
uniform sampler2D uConeStart;   // x: start distance, y: the cone's evaluations
// 0: uConeStart was drawn for this image's first sample and is read again by a later one
// (depth_reuse): its evaluations were that sample's, not this one's.
uniform int uConeDrawn = 1;
#endif

// depth_reuse: the first sample of a refinement writes, per pixel, how far four cones around
// its ray are proven empty (fragReuse, marcher.glsl freeCone); the later samples of the same
// image read them (uReuseDepth) and start at the farthest proof of a cone that holds them.
// The widest covers every later ray of the pixel (jitter within half a pixel: at most 0.7072
// of a pixel from the centre) with a margin: REUSE_CONE_PIXELS. So a surface no later ray
// may meet before its start is there to meet: thin sheets, sub-pixel poles and edges any
// later ray could see stop the proof before them (selftest depth_reuse_*). It holds for a
// 1-Lipschitz field: a scene whose field over-estimates breaks this proof as it breaks
// sphere tracing itself.
#if defined(MARCH_DEPTH_REUSE) && !defined(SCENE_GRID)
#define REUSE_ON
uniform sampler2D uReuseDepth;  // the first sample's fragReuse: each cone's proof (reusePack)
uniform int uReuseOn;           // 1: uReuseDepth is the first sample drawn into this target
uniform vec3 uReuseCamPos;      // that sample's camera (position, up and back) and time
uniform vec3 uReuseCamUp;
uniform vec3 uReuseCamBack;
uniform float uReuseTime;
// The cones' half-angles in pixels (tan-space): the widest holds the farthest later ray
// plus a margin; the narrower ones the later rays nearer the pixel's centre, whose proofs go
// on farther (a cone stops at the first edge within it: the narrower, the later). The
// window's first 16 samples (R2 offsets 0.17 to 0.63 pixel) each fall just inside one.
const float REUSE_CONE_PIXELS = 0.75;
const vec4 REUSE_CONES = vec4(REUSE_CONE_PIXELS, 0.56, 0.45, 0.29);
// uReuseOn 2: a moving frame. uReuseDepth is then the last moving frame's fragReuse (each
// pixel's proven-empty cone, as a first sample writes it), drawn with this camera and time:
uniform vec3 uReusePrevPos;
uniform vec3 uReusePrevRotX;    // its world_from_view's columns
uniform vec3 uReusePrevRotY;
uniform vec3 uReusePrevRotZ;
uniform float uReusePrevTan;
uniform vec2 uReusePrevLow;     // its size
uniform vec2 uReusePrevJitter;  // its samples' offset, pixels
uniform float uReusePrevTime;
// The widest window of last frame's cones read (pixels either side of where this ray was).
const int REUSE_MOVE_PIXELS = 4;
float movingStart(vec3 ro, vec3 rd);

// Where this pixel's primary ray rd may start, 0 when nothing is known (the first sample,
// a frame of its own). Checked: the field there must be positive (a start inside a surface,
// from a field that is not a bound, falls back to the camera). The march resumes the first
// sample's: its step count starts at the steps that one took to get there (gStartStep), so
// a grazing ray runs out of steps where it would have, and the image does not change.
float reuseChecked(vec3 ro, vec3 rd, float free, int steps);

// tan of the first sample's cones' half-angles (REUSE_CONES) at the image's centre.
vec4 reuseConeTan() {
    return REUSE_CONES * 2.0 * uCamTanHalfFov / iResolution.y;
}

// A cone's proof in one float of fragReuse: the distance rounded down to 11 bits of mantissa
// (never farther than proven), the steps taken to it in the 12 bits below; 0 for none.
float reusePack(float to, int steps) {
    if (!(to > 0.0) || steps < 0 || steps > 4095) return 0.0;
    return uintBitsToFloat((floatBitsToUint(to) & ~0xFFFu) | uint(steps));
}

// The cones this march proved, packed for fragReuse.
vec4 reuseKept() {
    return vec4(reusePack(gFreeTo.x, gFreeSteps.x), reusePack(gFreeTo.y, gFreeSteps.y),
        reusePack(gFreeTo.z, gFreeSteps.z), reusePack(gFreeTo.w, gFreeSteps.w));
}

// (distance, steps) of a packed proof.
vec2 reuseUnpack(float kept) {
    uint bits = floatBitsToUint(kept);
    return vec2(uintBitsToFloat(bits & ~0xFFFu), float(bits & 0xFFFu));
}
ivec2 reuseCentre(vec2 at, int i);
bool reuseHolds(vec2 at, ivec2 q, float pixels);
vec2 reuseBest(vec2 best, vec2 at, ivec2 q, vec4 kept);

float reuseStart(vec3 ro, vec3 rd) {
    if (uReuseOn == 2) return movingStart(ro, rd);
    // Only for a later sample of that very image: not after the camera moved or time ran on.
    bool same = uReuseCamPos == uCamPos && uReuseCamUp == uCamRot[1]
        && uReuseCamBack == uCamRot[2] && uReuseTime == iTime;
    if (uReuseOn != 1 || !same) return 0.0;
    // Any first-sample cone that holds this ray proves its stretch empty: of the 2x2 pixel
    // centres around it, those within a cone's half-angle (tan-space distances in pixels
    // overstate the angle off the image's centre), the one that proved the most.
    ivec2 size = textureSize(uReuseDepth, 0);
    vec2 at = gl_FragCoord.xy - 0.5 + uJitter;
    vec2 best = vec2(0.0);
    for (int i = 0; i < 4; i++) {
        ivec2 q = reuseCentre(at, i);
        if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
        best = reuseBest(best, at, q, texelFetch(uReuseDepth, q, 0));
    }
    return reuseChecked(ro, rd, best.x, int(best.y));
}

// best (distance, steps) or what pixel q's cones (kept: packed, as REUSE_CONES) prove for
// the ray through `at`, whichever goes farther.
vec2 reuseBest(vec2 best, vec2 at, ivec2 q, vec4 kept) {
    for (int c = 0; c < 4; c++) {
        vec2 proof = reuseUnpack(kept[c]);
        if (reuseHolds(at, q, REUSE_CONES[c]) && proof.x > best.x) best = proof;
    }
    return best;
}

// Centre i (0..3) of the 2x2 pixel centres around `at` (pixel units, centres at integers).
ivec2 reuseCentre(vec2 at, int i) {
    return ivec2(floor(at)) + ivec2(i & 1, i >> 1);
}

// Whether the first-sample cone of pixel q of that half-angle holds the ray through `at`.
bool reuseHolds(vec2 at, ivec2 q, float pixels) {
    return length(at - vec2(q)) <= pixels;
}

// Start the primary ray rd at `free` (a proven free distance, `steps` marched to it):
// before this ray's own analytic plane crossing, and only where the field is positive.
float reuseChecked(vec3 ro, vec3 rd, float free, int steps) {
    float start = min(free, uMaxDist);
#if defined(MARCH_ANALYTIC_PLANES) && defined(SCENE_PLANE_Y)
    // The plane is not in the marched field: stay before this ray's own crossing.
    float tp = (SCENE_PLANE_Y - ro.y) / rd.y;
    if (tp > 0.0) start = min(start, tp * 0.999);
#endif
    if (!(start > 0.0)) return 0.0;
    // map() there, as the field the march samples and the plane (min of the two): the
    // march's first step is at this very point and takes the value (gKnownAt).
    vec3 p = ro + rd * start;
    float field = mapMarch(p);
#if defined(MARCH_ANALYTIC_PLANES) && defined(SCENE_PLANE_Y)
    if (p.y - SCENE_PLANE_Y < 0.0) return 0.0;
#endif
    if (field < 0.0) return 0.0;
    gKnownAt = start;
    gKnownField = field;
    gStartStep = steps;
    gStartFrom = 1;
    return start;
}

// A moving frame's start from the last moving frame's cones. Each of its pixels proved a cone
// of half-angle a (REUSE_CONE_PIXELS) around its ray empty up to its free distance f; the
// cones of neighbouring pixels overlap, so every point that frame's camera saw within its
// image lies in some pixel's cone, nearer than whose f it cannot be. This ray's cone (the
// same a, so the march can go on proving it) meets a surface point P at distance t from
// here; from last frame's camera P's direction is within a + moved / (t - moved) radians of
// rd's (rotation only), and t >= map(ro): so the pixels within that angle of where rd was
// hold a cone containing P, whose f <= |P - prev| <= t + moved. The start, the least f of
// that window less the move, is then before every surface the cone meets. It holds for a
// field that is a bound and does not change (the same time and values: the engine keeps
// the proofs per values, the time is checked here), and for points last frame saw (a
// window reaching outside its image starts at the camera).
float movingStart(vec3 ro, vec3 rd) {
    if (uReusePrevTime != iTime) return 0.0;
    float moved = length(ro - uReusePrevPos);
    float near = map(ro);
    if (!(near > moved)) return 0.0;
    vec3 v = vec3(dot(uReusePrevRotX, rd), dot(uReusePrevRotY, rd), dot(uReusePrevRotZ, rd));
    if (v.z > -1e-3) return 0.0;
    vec2 uv = v.xy / (-v.z) / uReusePrevTan;
    vec2 at = (uv * uReusePrevLow.y + uReusePrevLow) * 0.5 - 0.5 - uReusePrevJitter;
    // Angles as tan-space pixels of last frame: at most (1 + r^2) / spacing per radian.
    float perRadian = (1.0 + dot(uv, uv) * uReusePrevTan * uReusePrevTan)
        * uReusePrevLow.y / (2.0 * uReusePrevTan);
    float angle = 2.0 * atan(reuseConeTan().x) + moved / (near - moved);
    int reach = int(ceil(angle * perRadian));
    if (reach > REUSE_MOVE_PIXELS) return 0.0;
    ivec2 c = ivec2(floor(at + 0.5));
    if (any(lessThan(c - reach, ivec2(0))) || any(greaterThanEqual(c + reach, ivec2(uReusePrevLow)))) return 0.0;
    float least = 1e30;
    for (int dy = -REUSE_MOVE_PIXELS; dy <= REUSE_MOVE_PIXELS; dy++) {
        for (int dx = -REUSE_MOVE_PIXELS; dx <= REUSE_MOVE_PIXELS; dx++) {
            if (max(abs(dx), abs(dy)) > reach) continue;
            least = min(least, reuseUnpack(texelFetch(uReuseDepth, c + ivec2(dx, dy), 0).x).x);
        }
    }
    // A proof, not a guess: no check of the field there (the march's first step is one). A
    // fresh march: its own step budget (last frame's counts belong to other rays).
    float start = min(least - moved, uMaxDist);
#if defined(MARCH_ANALYTIC_PLANES) && defined(SCENE_PLANE_Y)
    float tp = (SCENE_PLANE_Y - ro.y) / rd.y;
    if (tp > 0.0) start = min(start, tp * 0.999);
#endif
    if (!(start > 0.0)) return 0.0;
    gStartStep = 0;
    gStartFrom = 1;
    return start;
}

#ifdef INSPECT_PASS
// The inspector's later sample (uJitter not 0): the first sample's centre rays around it are
// marched here unrecorded for the distances they prove, as refinement keeps them (the 2x2
// of reuseStart); the recorded ray then starts where the best that holds it ends.
void inspectReuse(vec2 centre, vec3 rd) {
    int want = gWantRay;
    int traced = gTraceRay;
    int evals = gEvals;
    int steps = gSteps;
    gWantRay = -1;
    gFreeTan = reuseConeTan();
    vec2 at = centre - 0.5 + uJitter;
    vec2 best = vec2(0.0);
    for (int i = 0; i < 4; i++) {
        ivec2 q = reuseCentre(at, i);
        if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, ivec2(iResolution.xy)))) continue;
        vec3 rd0;
        ShadeOptions o0;
        pixelRay(vec2(q) + 0.5, iResolution.xy, rd0, o0);
        gFreeTrack = true;
        march(uCamPos, rd0, 0.0, uMaxDist, 1.0);
        gFreeTrack = false;
        best = reuseBest(best, at, q, reuseKept());
    }
    gWantRay = want;
    gTraceRay = traced;
    gEvals = evals;
    gSteps = steps;
    gConeStart = reuseChecked(uCamPos, rd, best.x, int(best.y));
}
#endif
#endif

#ifdef CONE_PREPASS_PASS
// The pre-pass: one cone per CONE_TILE x CONE_TILE tile, its half-angle covering the tile's
// pixels plus a pixel of jitter. At a point t on the centre ray with free radius d every
// ray of the cone is free within d - t tan(a); stepping (d - r) / (1 + tan(a)) keeps the
// spheres covering the whole cone, so each ray of the tile may start at the t reached.
// The 1 / (1 + tan(a)) is a margin no scene can tell: a step of the whole d - t tan(a)
// also keeps the cone in the sphere it was measured in while d <= 2 t and tan(a) < 1/2
// (true after the first step, the field being 1-Lipschitz), and the first step ends in the
// camera's own sphere. A step past the sphere is caught (selftest cone_prepass_starts_outside).
void main() {
#ifdef SCENE_GRID
    // Side-by-side cells have cameras of their own: no cone, every ray starts at 0.
    fragColor = vec4(0.0);
    fragStats = vec4(0.0);
#else
    vec2 centre = (floor(gl_FragCoord.xy) + 0.5) * float(CONE_TILE);
    vec3 rd = cameraRay(centre, iResolution.xy);
    float pixel = 2.0 * uCamTanHalfFov / iResolution.y;
    float tanA = (0.7072 * float(CONE_TILE) + 1.5) * pixel;
    float t = 0.0;
    int n = 0;
    for (int i = uZero; i < 96; i++) {
        float d = map(uCamPos + rd * t);
        n++;
        float free = d - t * tanA;
        if (free < 1e-4 * (1.0 + t) || t > uMaxDist) break;
        t += free / (1.0 + tanA);
    }
    fragColor = vec4(min(t, uMaxDist), float(n), 0.0, 1.0);
    fragStats = vec4(0.0);
#endif
}
#elif defined(INSPECT_PASS)
// The ray inspector (inspect.glsl). uInspectSlice 0: cell (column, row) of the record runs
// render() for pixel (uInspectX, uInspectY) (GL rows, from the bottom; its centre, no
// jitter) and keeps its one record. 1: the field on a plane (the thesis's Obr. 4), point
// uSliceOrigin + u uSliceU + v uSliceV for (u, v) across uSliceWindow (u0, v0, u1, v1);
// stats hold the signed field and (u, v).
uniform int uInspectX;
uniform int uInspectY;
uniform int uInspectSlice;
uniform vec3 uSliceOrigin;
uniform vec3 uSliceU;
uniform vec3 uSliceV;
uniform vec4 uSliceWindow;
void main() {
    if (uInspectSlice == 1) {
        vec2 f = gl_FragCoord.xy / iResolution.xy;
        float u = mix(uSliceWindow.x, uSliceWindow.z, f.x);
        float v = mix(uSliceWindow.y, uSliceWindow.w, f.y);
        float d = map(uSliceOrigin + uSliceU * u + uSliceV * v);
        // Outside warm, inside cool, bands every 1/24 of the width, black at the zero contour.
        float span = uSliceWindow.z - uSliceWindow.x;
        float band = 0.75 + 0.25 * cos(6.2831853 * d / (span / 24.0));
        vec3 c = (d > 0.0 ? vec3(0.95, 0.75, 0.5) : vec3(0.45, 0.6, 0.95)) * band;
        float px = span / iResolution.x;
        c = mix(vec3(0.0), c, smoothstep(0.5 * px, 1.5 * px, abs(d)));
        fragColor = vec4(c, 1.0);
        fragStats = vec4(d, u, v, 0.0);
        return;
    }
    gWantCell = int(gl_FragCoord.x);
    gWantRay = int(gl_FragCoord.y);
    vec3 rd;
    ShadeOptions o;
    vec2 centre = vec2(float(uInspectX), float(uInspectY)) + 0.5;
    pixelRay(centre + uJitter, iResolution.xy, rd, o);
#ifdef REUSE_ON
    if (uJitter != vec2(0.0)) inspectReuse(centre, rd);
#endif
    March first;
    vec3 n;
    render(uCamPos, rd, o, first, n);
    traceFinish();
    fragColor = gCellColor;
    fragStats = gCellStats;
}
#else
void main() {
    vec2 fragCoord = gl_FragCoord.xy + uTileOffset + uJitter;
#ifdef CONE_ON
    ivec2 coneSize = textureSize(uConeStart, 0);
    vec4 cone = texelFetch(uConeStart, clamp(ivec2(floor(fragCoord / float(CONE_TILE))), ivec2(0), coneSize - 1), 0);
    gConeStart = cone.x;
    gEvalsShared = uConeDrawn == 1 ? cone.y / float(CONE_TILE * CONE_TILE) : 0.0;
#endif
    vec3 rd;
    ShadeOptions o;
    pixelRay(fragCoord, iResolution.xy, rd, o);
    vec3 ro = uCamPos;
#ifdef REUSE_ON
    gConeStart = max(gConeStart, reuseStart(ro, rd));
    gFreeTan = reuseConeTan();
    // A later sample of a refinement writes no proofs (nothing is attached for it).
    gFreeTrack = uReuseOn != 1;
#endif
    March first;
    vec3 n;
    vec3 color = render(ro, rd, o, first, n);
    bool bad = any(isnan(color)) || any(isinf(color)) || isnan(first.t) || isinf(first.t);
    color = pow(max(color, 0.0), vec3(1.0 / 2.2));
    float legend = fragCoord.y < iResolution.y * 0.04 ? fragCoord.x / iResolution.x : -1.0;
#if VIEW_MODE == VIEW_STEPS
    color = heat(legend >= 0.0 ? legend : float(gSteps) / float(uMaxSteps));
#elif VIEW_MODE == VIEW_EVALS
    color = heat(legend >= 0.0 ? legend : float(gEvals) / float(2 * uMaxSteps));
#elif VIEW_MODE == VIEW_DISTANCE
    // Thesis Obr. 11: distance travelled as greyscale (near dark, far bright).
    color = vec3(first.hit ? clamp(first.t / min(uMaxDist, 30.0), 0.0, 1.0) : 1.0);
#elif VIEW_MODE == VIEW_NORMALS
    color = first.hit ? n * 0.5 + 0.5 : vec3(0.0);
#elif VIEW_MODE == VIEW_NAN
    color = bad ? vec3(1.0, 0.0, 1.0) : vec3(0.5);
#elif VIEW_MODE == VIEW_LIPSCHITZ
    // The largest secant slope on the heat scale: 1 (a distance's bound) sits at the middle.
    color = heat(legend >= 0.0 ? legend : gMaxSlope / 2.0);
#elif VIEW_MODE == VIEW_OVERSHOOT
    // Red: a proven overshoot; magenta: NaN/Inf in the field; else the image, greyed.
    color = gOvershoot ? vec3(1.0, 0.0, 0.0) : gBadField ? vec3(1.0, 0.0, 1.0)
        : vec3(dot(color, vec3(0.3, 0.5, 0.2)) * 0.6);
#endif
    fragColor = vec4(clamp(color, 0.0, 1.0), 1.0);
#ifdef NUMERICS_PASS
    fragColor = vec4(gSlopeT, first.hit ? first.t : -1.0, first.exhausted ? 1.0 : 0.0, 1.0);
    fragStats = vec4(gMaxSlope, gOvershoot ? 1.0 : 0.0, gBadField ? 1.0 : 0.0, 0.0);
    return;
#endif
    // z: the hit's distance, or for a miss -(1 + the distance it reached) (depth_reuse).
    float reached = -1.0 - min(first.t, 2.0 * uMaxDist);
    fragStats = vec4(float(gEvals) + gEvalsShared, float(gSteps), first.hit ? first.t : reached, bad ? 1.0 : 0.0);
#ifdef REUSE_ON
    fragReuse = reuseKept();
#endif
}
#endif
