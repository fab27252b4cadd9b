// marcher.glsl — sphere tracing (thesis 3.1.5, 4.2.3) and the improved variants, each
// compiled in by a preset's `marcher = [...]` list:
//   (none)           the thesis's plain marcher: fixed epsilon uHitEps
//   relative_eps     hit when d < uRelEps * t (distance-scaled, ~pixel footprint)
//   overrelax        step omega * d with the Keinert et al. 2014 fallback
//   bounding         skip to / stop at the scene's bounding sphere (SCENE_BOUND, 3.4.1)
//   analytic_planes  the ground plane SCENE_PLANE_Y is intersected exactly (3.4.2)
// Needs map() / mapMarch() (main.glsl defines them before including this file).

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

// March from ro along unit rd. sgn = -1 marches the inverted field (inside objects).
March march(vec3 ro, vec3 rd, float tmin, float tmax, float sgn) {
    March r = March(tmin, false, false, false, 0, false);
    float planeT = INF;
#if defined(MARCH_ANALYTIC_PLANES) && defined(SCENE_PLANE_Y)
    if (sgn > 0.0) {
        float tp = (SCENE_PLANE_Y - ro.y) / rd.y;
        if (tp > tmin && tp <= tmax && rd.y != 0.0) planeT = tp;
        tmax = min(tmax, planeT);
    }
#endif
#if defined(MARCH_BOUNDING) && defined(SCENE_BOUND) && (!defined(SCENE_PLANE_Y) || defined(MARCH_ANALYTIC_PLANES))
    // The bound encloses the objects, not an infinite ground plane: only usable when the
    // plane is intersected analytically (or there is none).
    if (sgn > 0.0) {
        vec2 span = sphereSpan(ro, rd, SCENE_BOUND);
        if (span.y < tmin || span.x > tmax) {
            r.t = planeT;
            r.hit = planeT < INF;
            r.plane = r.hit;
            return r;
        }
        r.t = max(tmin, span.x);
        tmax = min(tmax, span.y);
    }
#endif
    float t = r.t;
#ifdef MARCH_OVERRELAX
    float omega = uOmega;
    float prevRadius = 0.0;
    float stepLength = 0.0;
#endif
    for (int i = 0; i < uMaxSteps; i++) {
        if (t > tmax) break;
        r.steps++;
        float d = sgn * mapMarch(ro + rd * t);
#ifdef MARCH_OVERRELAX
        if (i == 0 && d < 0.0) {
            // Origin inside an object: a hit at tmin, as the plain marcher reports.
            r.hit = true;
            break;
        }
        float radius = abs(d);
        bool sorFail = omega > 1.0 && (radius + prevRadius) < stepLength;
        if (sorFail) {
            // The enlarged step overshot: step back and continue unrelaxed.
            stepLength -= omega * stepLength;
            omega = 1.0;
        } else {
            stepLength = d * omega;
        }
        prevRadius = radius;
        // |d|: a relaxed step may land inside a surface; then d < 0 and the next
        // (negative) step walks back out instead of reporting a hit inside.
        if (!sorFail && radius < hitThreshold(t)) {
            r.hit = true;
            break;
        }
        // A relaxed step must not jump past tmax (the analytic plane or the far plane)
        // before the fallback check at the next point has had a chance to run.
        if (stepLength > d && t + stepLength > tmax) stepLength = max(d, tmax - t);
        float step = stepLength;
#else
        if (d < hitThreshold(t)) {
            r.hit = true;
            break;
        }
        float step = d;
#endif
        if (abs(d) < FLOAT_RES * max(t, 1.0)) {
            // Epsilon below float resolution at t: d is rounding noise now and further
            // steps would not move t reliably (t + d == t), so stop and report it. Written
            // as a comparison, not `t + d == t`, which fast-math compilers fold to d == 0.
            r.stalled = true;
            r.hit = true;
            break;
        }
        t += step;
        if (i == uMaxSteps - 1) r.exhausted = true;
    }
    r.t = t;
    if (!r.hit && planeT < INF && (t >= tmax || r.exhausted)) {
        r.t = planeT;
        r.hit = true;
        r.plane = true;
        r.exhausted = false;
    }
    gSteps += r.steps;
    return r;
}
