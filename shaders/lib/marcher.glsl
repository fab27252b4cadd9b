// marcher.glsl — sphere tracing (thesis 3.1.5, 4.2.3) and the improved variants, each
// compiled in by a preset's `marcher = [...]` list:
//   (none)           the thesis's plain marcher: fixed epsilon uHitEps
//   relative_eps     hit when d < uRelEps * t (distance-scaled, ~pixel footprint)
//   overrelax        step omega * d with the Keinert et al. 2014 fallback
//   bounding         skip to / stop at the scene's bounding sphere (SCENE_BOUND, 3.4.1)
//   analytic_planes  the ground plane SCENE_PLANE_Y is intersected exactly (3.4.2)
//   auto_relax       step omega * d with omega set by a moving average of the distance
//                    slope (Ban & Valasek 2023), with the same overlap fallback
//   shadow_exit      shadow rays stop once fully dark and at the scene bound (lighting.glsl)
//   ao_exit          AO stops once fully occluded (lighting.glsl)
//   cone_prepass     a pass at 1/CONE_TILE resolution marches one cone per tile and each
//                    primary ray starts where its tile's cone first came near a surface
//                    (the pre-pass and the start lookup are in main.glsl)
//   depth_reuse      the first refinement sample proves how far each pixel's cone is
//                    empty (freeCone below); the later samples start there (main.glsl)
// Needs map() / mapMarch() (core.glsl defines them before including this file).

uniform int uMaxSteps = 256;      // @slider(8, 2048)
uniform float uHitEps = 0.001;    // @slider(1e-6, 0.1, log)
uniform float uRelEps = 0.0001;   // @slider(1e-6, 0.05, log)
uniform float uMaxDist = 100.0;   // @slider(1, 100000, log)
uniform float uOmega = 1.6;       // @slider(1, 2)

// A few float32 ulps relative to t: distances below FLOAT_RES * t are rounding noise.
const float FLOAT_RES = 4.0 * 1.1920929e-7;

struct March {
    float t;          // distance travelled
    bool hit;
    bool exhausted;   // ran out of steps before hitting or leaving
    bool stalled;     // epsilon below float resolution at t: stopped, not looped
    int steps;
    bool plane;       // hit the analytic plane
};

float hitThreshold(float t) {
#ifdef MARCH_RELATIVE_EPS
    return uRelEps * max(t, 1e-3);
#else
    return uHitEps;
#endif
}

// Ray-sphere entry/exit (tmin, tmax), or (INF, -INF) when missed.
vec2 sphereSpan(vec3 ro, vec3 rd, vec4 sphere) {
    vec3 oc = ro - sphere.xyz;
    float b = dot(oc, rd);
    float c = dot(oc, oc) - sphere.w * sphere.w;
    float h = b * b - c;
    if (h < 0.0) return vec2(INF, -INF);
    h = sqrt(h);
    return vec2(-b - h, -b + h);
}

// A march in progress, one step at a time, so that march() and the shading loop
// (shading.glsl) share every line of it: marchBegin, then while !done marchStep with the
// field (times sgn is applied here) at marchPoint, then read .r.
struct MarchState {
    vec3 ro;
    vec3 rd;
    float sgn;
    float t;
    float tmax;
    float planeT;
    int i;
    bool done;
    March r;
    float omega;
    float prevRadius;
    float stepLength;
    float slope;      // auto_relax: moving average of d's slope along the ray
};

void marchFinish(inout MarchState s) {
    s.r.t = s.t;
    if (!s.r.hit && s.planeT < INF && (s.t >= s.tmax || s.r.exhausted)) {
        s.r.t = s.planeT;
        s.r.hit = true;
        s.r.plane = true;
        s.r.exhausted = false;
    }
    gSteps += s.r.steps;
    s.done = true;
}

// Stop before the next evaluation when the loop of the written-out marcher would.
void marchCheck(inout MarchState s) {
    if (!s.done && (s.i >= uMaxSteps || s.t > s.tmax)) marchFinish(s);
}

// March from ro along unit rd. sgn = -1 marches the inverted field (inside objects).
MarchState marchBegin(vec3 ro, vec3 rd, float tmin, float tmax, float sgn) {
    MarchState s = MarchState(ro, rd, sgn, tmin, tmax, INF, gStartStep, false,
                              March(tmin, false, false, false, 0, false), 1.0, 0.0, 0.0, -1.0);
#ifdef MARCH_DEPTH_REUSE
    // The march's start is free for the cone: the camera, or a start proven for it.
    if (gFreeTrack) {
        gFreeTo = vec4(tmin);
        gFreeSteps = ivec4(gStartStep);
    }
#endif
#if defined(MARCH_ANALYTIC_PLANES) && defined(SCENE_PLANE_Y)
    if (sgn > 0.0) {
        float tp = (SCENE_PLANE_Y - ro.y) / rd.y;
        if (tp > tmin && tp <= tmax && rd.y != 0.0) s.planeT = tp;
        s.tmax = min(s.tmax, s.planeT);
    }
#endif
#if defined(MARCH_BOUNDING) && defined(SCENE_BOUND) && (!defined(SCENE_PLANE_Y) || defined(MARCH_ANALYTIC_PLANES))
    // The bound encloses the objects, not an infinite ground plane: only usable when the
    // plane is intersected analytically (or there is none).
    if (sgn > 0.0) {
        vec2 span = sphereSpan(ro, rd, SCENE_BOUND);
#ifdef MARCH_DEPTH_REUSE
        // Outside the bound is empty: the cone is, while its ray is farther out than the
        // cone's radius at the far end (the bound grown by it; missed: up to tmax).
        if (gFreeTrack) {
            float far = span.y < tmin ? s.tmax : min(span.y, s.tmax);
            for (int c = 0; c < 4; c++) {
                vec2 grown = sphereSpan(ro, rd, vec4(SCENE_BOUND.xyz, SCENE_BOUND.w + far * gFreeTan[c]));
                gFreeTo[c] = max(gFreeTo[c], grown.y < tmin ? s.tmax : min(grown.x, s.tmax));
            }
        }
#endif
        if (span.y < tmin || span.x > s.tmax) {
            s.r.t = s.planeT;
            s.r.hit = s.planeT < INF;
            s.r.plane = s.r.hit;
            s.done = true;
            return s;
        }
        s.r.t = max(tmin, span.x);
        s.tmax = min(s.tmax, span.y);
    }
#endif
    s.t = s.r.t;
#ifdef MARCH_OVERRELAX
    s.omega = uOmega;
#endif
#ifdef TRACK_NUMERICS
    if (sgn > 0.0) numericsBegin();
#endif
    marchCheck(s);
    return s;
}

vec3 marchPoint(MarchState s) {
    return s.ro + s.rd * s.t;
}

#ifdef MARCH_DEPTH_REUSE
// The primary ray's free sphere of radius d at t, for depth_reuse. A cone of half-angle
// atan(gFreeTan[c]) around this ray has at t' the cross-section of radius r = t' gFreeTan[c];
// the sphere holds it while (t' - t)^2 + r^2 <= d^2 (the field is 1-Lipschitz, so nothing is
// nearer p(t) than d), a quadratic in t' whose roots give the span. Spans that reach back
// to the proven part [start, gFreeTo[c]] extend it; one that does not (a relaxed step past
// the last span, a sphere near a surface) is skipped, so what is proven stays one piece
// from the march's start. No evaluation is added: the march's own are used. A narrower
// cone lies inside a wider one, so it is proven at least as far.
void freeCone(float t, float d, int i) {
    if (!gFreeTrack || d <= 0.0) return;
    // The four cones at once (0/1 masks select exactly).
    vec4 k = gFreeTan * gFreeTan;
    vec4 h = d * d * (1.0 + k) - t * t * k;
    vec4 held = vec4(greaterThan(h, vec4(0.0)));
    h = sqrt(max(h, 0.0));
    vec4 back = (t * k + h) / (1.0 + k);
    vec4 ahead = (h - t * k) / (1.0 + k);
    vec4 grows = held * vec4(greaterThan(ahead, vec4(0.0)))
        * vec4(lessThanEqual(t - back, gFreeTo)) * vec4(greaterThan(t + ahead, gFreeTo));
    gFreeTo = mix(gFreeTo, t + ahead, grows);
    gFreeSteps = ivec4(mix(vec4(gFreeSteps), vec4(float(i + 1)), grows));
}
#endif

// One step; field = the marched field (mapMarch) at marchPoint(s).
void marchStep(inout MarchState s, float field) {
    int i = s.i;
    float t = s.t;
    s.r.steps++;
    float d = s.sgn * field;
#ifdef MARCH_DEPTH_REUSE
    freeCone(t, d, i);
#endif
#ifdef TRACK_NUMERICS
    // Inside objects (sgn < 0) the field is marched inverted: only outside rays count.
    if (s.sgn > 0.0) numericsSample(t, d, s.omega <= 1.0, true);
#endif
#if defined(MARCH_OVERRELAX) || defined(MARCH_AUTO_RELAX)
    if (i == 0 && d < 0.0) {
        // Origin inside an object: a hit at tmin, as the plain marcher reports.
        s.r.hit = true;
        marchFinish(s);
        return;
    }
    float radius = abs(d);
    bool sorFail = s.omega > 1.0 && (radius + s.prevRadius) < s.stepLength;
    if (sorFail) {
        // The enlarged step overshot: step back and continue unrelaxed.
        s.stepLength -= s.omega * s.stepLength;
        s.omega = 1.0;
#ifdef MARCH_AUTO_RELAX
        s.slope = -1.0;
#endif
    } else {
#ifdef MARCH_AUTO_RELAX
        // A field linear along the ray with slope m keeps consecutive spheres overlapping
        // up to a step of 2 d / (1 - m): omega = 2 / (1 - m), m averaged over steps and
        // held in [-1, 0] (omega in [1, 2]).
        if (i > 0 && s.stepLength > 0.0) {
            float m = clamp((radius - s.prevRadius) / s.stepLength, -1.0, 0.0);
            s.slope = mix(s.slope, m, 0.3);
            s.omega = 2.0 / (1.0 - s.slope);
        }
#endif
        s.stepLength = d * s.omega;
    }
    s.prevRadius = radius;
    // |d|: a relaxed step may land inside a surface; then d < 0 and the next
    // (negative) step walks back out instead of reporting a hit inside.
    if (!sorFail && radius < hitThreshold(t)) {
        s.r.hit = true;
        marchFinish(s);
        return;
    }
    // A relaxed step must not jump past tmax (the analytic plane or the far plane)
    // before the fallback check at the next point has had a chance to run.
    if (s.stepLength > d && t + s.stepLength > s.tmax) s.stepLength = max(d, s.tmax - t);
    float step = s.stepLength;
#else
    if (d < hitThreshold(t)) {
        s.r.hit = true;
        marchFinish(s);
        return;
    }
    float step = d;
#endif
    if (abs(d) < FLOAT_RES * max(t, 1.0)) {
        // Epsilon below float resolution at t: d is rounding noise now and further
        // steps would not move t reliably (t + d == t), so stop and report it. Written
        // as a comparison, not `t + d == t`, which fast-math compilers fold to d == 0.
        s.r.stalled = true;
        s.r.hit = true;
        marchFinish(s);
        return;
    }
    s.t = t + step;
    if (i == uMaxSteps - 1) s.r.exhausted = true;
    s.i = i + 1;
    marchCheck(s);
}

// The marched field at the march's point: evaluated, or the value a check there already
// took (gKnownAt; a start from depth_reuse), used once.
float marchField(MarchState s) {
    float field;
    if (s.sgn > 0.0 && s.t == gKnownAt) {
        gKnownAt = -1.0;
        field = gKnownField;
    } else {
        field = mapMarch(marchPoint(s));
    }
#ifdef MARCH_FORWARD_NORMALS
    gLastAt = s.t;
    gLastField = field;
#endif
    return field;
}

March march(vec3 ro, vec3 rd, float tmin, float tmax, float sgn) {
    MarchState s = marchBegin(ro, rd, tmin, tmax, sgn);
#ifdef INSPECT_PASS
    traceBegin(gTraceKind, 0, ro, rd, s.t);
#endif
    for (int i = 0; i < uMaxSteps && !s.done; i++) {
#ifdef INSPECT_PASS
        float t = s.t;
        float d = marchField(s);
        marchStep(s, d);
        traceStep(t, s.sgn * d, s.omega, s.t - t);
#else
        marchStep(s, marchField(s));
#endif
    }
#ifdef INSPECT_PASS
#if defined(MARCH_ANALYTIC_PLANES) && defined(SCENE_PLANE_Y)
    // The analytic plane hit is the ray's last row: t where it meets the plane and the
    // plane's signed distance there (no field evaluation, no step).
    if (s.r.plane) traceStep(s.r.t, ro.y + rd.y * s.r.t - SCENE_PLANE_Y, s.omega, 0.0);
#endif
    traceEnd(s.r.hit ? (s.r.stalled ? STOP_STALL : s.r.plane ? STOP_PLANE : STOP_HIT)
        : s.r.exhausted ? STOP_STEP_LIMIT : STOP_FAR, s.r.t,
             s.r.hit ? 1.0 : 0.0);
#endif
    return s.r;
}
