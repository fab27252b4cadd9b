// lighting.glsl — normals (4.3.1), Blinn-Phong (3.3, 4.3.2), point/directional/spot lights
// summed with ambient tinted by their mean colour (4.3.4), hard and soft shadows (4.3.3)
// and ambient occlusion (4.3.5). Shadows and AO exist only under FX_SHADOWS /
// FX_SOFT_SHADOWS / FX_AO.

uniform float uNormalEps = 0.0005;  // @slider(1e-6, 0.1, log)
uniform bool uNormalTetra = true;
uniform float uAmbient = 0.15;      // @slider(0, 1)
#ifndef SHADOW_MIN_STEP
#define SHADOW_MIN_STEP 0.01
#endif
#if defined(FX_SHADOWS) || defined(FX_SOFT_SHADOWS)
uniform int uShadowSteps = 64;      // @slider(4, 512)
uniform float uShadowMaxDist = 20.0; // @slider(0.5, 200, log)
#endif
#ifdef FX_SOFT_SHADOWS
uniform float uShadowK = 12.0;      // @slider(1, 128, log)
uniform bool uShadowImproved = true;
#endif
#ifdef FX_AO
uniform int uAoSamples = 5;         // @slider(1, 32)
uniform float uAoRadius = 0.4;      // @slider(0.01, 4, log)
uniform float uAoIntensity = 1.0;   // @slider(0, 4)
#endif

float normalEps(float t) {
    return uNormalEps * max(1.0, t);
}

vec3 safeNormalize(vec3 n) {
    float l = length(n);
    return l > 1e-30 ? n / l : vec3(0.0, 1.0, 0.0);
}

// Tap i of the tetrahedron (k.xyy, k.yyx, k.yxy, k.xxx with k = (1, -1); iq) or of the
// central differences (+x, -x, +y, -y, +z, -z).
vec3 normalTap(int i, bool tetra) {
    if (tetra) {
        return i == 0 ? vec3(1.0, -1.0, -1.0) : i == 1 ? vec3(-1.0, -1.0, 1.0)
            : i == 2 ? vec3(-1.0, 1.0, -1.0) : vec3(1.0);
    }
    vec3 axis = vec3(equal(ivec3(i / 2), ivec3(0, 1, 2)));
    return i % 2 == 0 ? axis : -axis;
}

// Sum of tap * field(p + tap * e): both estimators share one call site, in a loop the
// compiler cannot unroll (its start depends on a uniform), so the scene is inlined once
// here instead of ten times. Same sums in the same order as the written-out forms.
vec3 normalTaps(vec3 p, float t, bool tetra) {
    float e = normalEps(t);
    vec3 n = vec3(0.0);
    int taps = tetra ? 4 : 6;
#ifdef INSPECT_PASS
    traceBegin(TRACE_NORMAL, taps, p, vec3(0.0), 0.0);
#endif
    for (int i = uZero; i < taps; i++) {
        vec3 k = normalTap(i, tetra);
#ifdef INSPECT_PASS
        float d = map(p + k * e);
        n += k * d;
        traceStep(float(i), d, e, 0.0);
#else
        n += k * map(p + k * e);
#endif
    }
#ifdef INSPECT_PASS
    traceEnd(STOP_DONE, 0.0, 0.0);
    traceDirection(safeNormalize(n));
#endif
    return safeNormalize(n);
}

vec3 calcNormal(vec3 p, float t) {
    return normalTaps(p, t, uNormalTetra);
}

#ifdef MARCH_FORWARD_NORMALS
// forward_normals: one-sided differences (f(p + e axis) - f(p)) / e whose centre f(p) is the
// march's last evaluation, so a normal costs 3 evaluations, not 4. First-order in e where
// the tetrahedron is second-order: on a curved surface the error grows with e times the
// curvature (selftest forward_normals_f64 holds it against the exact normals).
vec3 forwardTaps(vec3 p, float t, float centre) {
    float e = normalEps(t);
    vec3 n = vec3(0.0);
#ifdef INSPECT_PASS
    traceBegin(TRACE_NORMAL, 3, p, vec3(0.0), 0.0);
#endif
    for (int i = uZero; i < 3; i++) {
        vec3 k = vec3(equal(ivec3(i), ivec3(0, 1, 2)));
#ifdef INSPECT_PASS
        float d = map(p + k * e);
        n += k * (d - centre);
        traceStep(float(i), d, e, 0.0);
#else
        n += k * (map(p + k * e) - centre);
#endif
    }
#ifdef INSPECT_PASS
    traceEnd(STOP_DONE, 0.0, 0.0);
    traceDirection(safeNormalize(n));
#endif
    return safeNormalize(n);
}
#endif

// The normal where march r ended at p (t: the epsilon's distance). With forward_normals a
// hit the march evaluated (not the analytic plane's, not one the march did not end on)
// reuses that evaluation; map() there is the marched field and the plane, the lower.
vec3 hitNormal(March r, vec3 p, float t) {
#ifdef MARCH_FORWARD_NORMALS
    if (r.hit && !r.plane && gLastAt == r.t) {
        float centre = gLastField;
#if defined(MARCH_ANALYTIC_PLANES) && defined(SCENE_PLANE_Y)
        centre = min(centre, p.y - SCENE_PLANE_Y);
#endif
        return forwardTaps(p, t, centre);
    }
#endif
    return calcNormal(p, t);
}

#if defined(FX_SHADOWS) || defined(FX_SOFT_SHADOWS)
// The field shadow rays march: without the ground plane when the ray rises, since a plane
// cannot occlude a point on or above it from a light above it (and its own grazing
// distances would only add a false penumbra).
bool shadowWithPlane(vec3 rd) {
    return rd.y < 0.0;
}

float mapShadow(vec3 p, vec3 rd) {
    return field(p, shadowWithPlane(rd));
}

// A shadow ray, one step at a time: hard (soft = false: 1 lit, 0 occluded) or soft. Soft:
// the thesis's k*h/t (Výpis 15), or the improved variant (Aaltonen / Quilez) that uses the
// previous step to estimate the closest approach and so avoids banding and leaks. mint > 0
// and t - y >= 1e-4 keep both away from division by zero; the result is clamped to [0, 1].
// shadowRay() and the shading loop (traceShade) both step it, so they agree exactly.
struct ShadowRay {
    vec3 ro;
    vec3 rd;
    float t;
    float maxt;
    float res;
    float ph;
    int i;
    bool soft;
    float k;
    bool done;
    float lit;     // the result once done
    float prevT;   // auto_relax: the last point whose sphere the next must overlap
    float prevH;
    float slope;
};

float shadowResult(ShadowRay s) {
    if (!s.soft) return 1.0;
    float res = clamp(s.res, 0.0, 1.0);
#ifdef FX_SOFT_SHADOWS
    if (uShadowImproved) res = res * res * (3.0 - 2.0 * res);
#endif
    return res;
}

void shadowCheckEnd(inout ShadowRay s) {
    if (!(s.i < uShadowSteps && s.t < s.maxt)) {
        s.done = true;
        s.lit = shadowResult(s);
    }
}

ShadowRay shadowBegin(vec3 ro, vec3 rd, float mint, float maxt, bool soft, float k) {
    float t0 = soft ? max(mint, 1e-4) : mint;
    ShadowRay s = ShadowRay(ro, rd, t0, maxt, 1.0, 1e20, 0, soft, k, false, 1.0, t0, 0.0, -1.0);
#ifdef TRACK_NUMERICS
    numericsBegin();
#endif
    shadowCheckEnd(s);
    return s;
}

vec3 shadowPoint(ShadowRay s) {
    return s.ro + s.rd * s.t;
}

// One step with h = the field at shadowPoint(s).
void shadowStep(inout ShadowRay s, float h) {
#ifdef TRACK_NUMERICS
    // A shadow step is at most h unless relaxed; the floor may exceed it (not a proof).
    bool plain = true;
#if defined(MARCH_AUTO_RELAX) || defined(MARCH_SHADOW_EXIT)
    plain = false;
#endif
    numericsSample(s.t, h, plain, false);
#endif
    if (h < 0.001 * max(1.0, s.t)) {
        s.done = true;
        s.lit = 0.0;
        return;
    }
#ifdef FX_SOFT_SHADOWS
    if (s.soft) {
        if (uShadowImproved) {
            // Closest approach estimated from the previous sphere; only valid while
            // h <= 2 ph, which a bound (not exact) SDF can break: then fall back to
            // k*h/t instead of reading d = 0 (a false full shadow).
            // Two spheres (ph at the last sample, h here) `gap` apart meet y before this
            // point: y = (h^2 - ph^2 + gap^2) / (2 gap); with gap = ph (plain steps) that
            // is iq's h^2 / (2 ph), and it stays right for relaxed or floored steps.
#if defined(MARCH_AUTO_RELAX) || defined(MARCH_SHADOW_EXIT)
            float gap = s.t - s.prevT;
            float y = gap > 0.0 ? (h * h - s.ph * s.ph + gap * gap) / (2.0 * gap) : 0.0;
            bool valid = s.ph < 1e19 && gap > 0.0 && y > 0.0 && y < h;
#else
            float y = h * h / (2.0 * s.ph);
            bool valid = y < h;
#endif
            float d = valid ? sqrt(h * h - y * y) : h;
            s.res = min(s.res, s.k * d / max(1e-4, valid ? s.t - y : s.t));
            s.ph = h;
        } else {
            s.res = min(s.res, s.k * h / s.t);
        }
#ifdef MARCH_SHADOW_EXIT
        // Fully dark (the result would round to 0 in 8 bits): nothing left to learn.
        if (s.res < 1e-3) {
            s.res = 0.0;
            s.done = true;
            s.lit = shadowResult(s);
            return;
        }
#endif
    }
#endif
    float step = h;
#ifndef MARCH_AUTO_RELAX
    s.prevT = s.t;
#else
    // Relaxed like the primary marcher: omega = 2 / (1 - slope) from the averaged slope of
    // h; when this point's sphere misses the last one's, go back to that point's own
    // (safe) sphere, so no occluder is stepped over.
    float gap = s.t - s.prevT;
    if (s.prevH > 0.0 && h + s.prevH < gap) {
        s.t = s.prevT + s.prevH;
        s.slope = -1.0;
        s.ph = 1e20;
        s.i++;
        shadowCheckEnd(s);
        return;
    }
    if (s.prevH > 0.0 && gap > 0.0) {
        s.slope = mix(s.slope, clamp((h - s.prevH) / gap, -1.0, 0.0), 0.3);
    }
    s.prevT = s.t;
    s.prevH = h;
    step = h * 2.0 / (1.0 - s.slope); // omega in [1, 2], as for primary rays
    // A relaxed step past maxt would end the ray with its last stretch unchecked (an
    // occluder just before the light missed): the last step is the safe one.
    if (s.t + step >= s.maxt) step = h;
#endif
#ifdef MARCH_SHADOW_EXIT
    // A floor on the step (iq's clamp): grazing an occluder no longer crawls.
    step = max(step, SHADOW_MIN_STEP * max(1.0, s.t));
#endif
    s.t += step;
    s.i++;
    shadowCheckEnd(s);
}

float shadowRay(vec3 ro, vec3 rd, float mint, float maxt, bool soft, float k) {
    ShadowRay s = shadowBegin(ro, rd, mint, maxt, soft, k);
    for (int i = 0; i < uShadowSteps && !s.done; i++) {
        shadowStep(s, mapShadow(shadowPoint(s), s.rd));
    }
    return s.lit;
}

float hardShadow(vec3 ro, vec3 rd, float mint, float maxt) {
    return shadowRay(ro, rd, mint, maxt, false, 0.0);
}
#endif

#ifdef FX_SOFT_SHADOWS
float softShadow(vec3 ro, vec3 rd, float mint, float maxt, float k) {
    return shadowRay(ro, rd, mint, maxt, true, k);
}
#endif

#ifdef FX_AO
// Thesis Výpis 16, normalised by the sample count and clamped to [0, 1]. The samples split
// a fixed radius (step = uAoRadius / uAoSamples), so more samples converge instead of
// probing farther. Sample i (1-based) sits at aoDist(i) along the normal.
float aoDist(int i) {
    return uAoRadius * float(i) / float(max(uAoSamples, 1));
}

float aoTerm(int i, float d) {
    float dist = aoDist(i);
    return max(0.0, (dist - d) / dist);
}

float aoResult(float ao) {
    return clamp(1.0 - ao * uAoIntensity / float(max(uAoSamples, 1)), 0.0, 1.0);
}

float ambientOcclusion(vec3 p, vec3 n) {
    float ao = 0.0;
#ifdef INSPECT_PASS
    traceBegin(TRACE_AO, uAoSamples, p, n, 0.0);
#endif
    for (int i = 1; i <= uAoSamples; i++) {
#ifdef INSPECT_PASS
        // The sample read once more for the record (recorded as the one evaluation the
        // line below makes; not counted twice).
        int evals = gEvals;
        float d = map(p + n * aoDist(i));
        traceStep(aoDist(i), d, aoTerm(i, d), 0.0);
        gEvals = evals;
#endif
        ao += aoTerm(i, map(p + n * aoDist(i)));
#ifdef MARCH_AO_EXIT
        // Fully occluded already: more samples only add to a term clamped at 0.
        if (aoResult(ao) <= 0.0) break;
#endif
    }
#ifdef INSPECT_PASS
    traceEnd(STOP_DONE, 0.0, aoResult(ao));
#endif
    return aoResult(ao);
}
#endif

// Light direction (towards the light), distance and cone factor at p.
vec3 toLight(Light l, vec3 p, out float dist, out float cone) {
    cone = 1.0;
    if (l.kind == 1) {
        dist = INF;
        return -l.dir;
    }
    vec3 v = l.pos - p;
    dist = length(v);
    vec3 L = v / max(dist, 1e-6);
    if (l.kind == 2) cone = smoothstep(l.cosOuter, l.cosInner, dot(-L, l.dir));
    return L;
}

#if defined(FX_SHADOWS) || defined(FX_SOFT_SHADOWS)
// The shadow ray towards a light at p, or one already done (lit) when no ray is needed.
ShadowRay shadowSetup(vec3 p, vec3 n, vec3 L, float dist, ShadeOptions o) {
    vec3 ro = p + n * 0.002 * max(1.0, length(p - uCamPos));
    float maxt = min(dist, uShadowMaxDist);
    ShadowRay lit = ShadowRay(ro, L, 0.0, maxt, 1.0, 1e20, 0, false, 0.0, true, 1.0, 0.0, 0.0, -1.0);
#if defined(MARCH_BOUNDING) && defined(SCENE_BOUND)
    // Bounding sphere (3.4.1) for shadow rays: a ray that misses every object's bound is
    // lit. A ground plane cannot shadow a point on or above it from a light above it.
    // A soft shadow darkens wherever k*h/t < 1, so its reach extends maxt/k beyond the
    // objects: inflate the bound by that much.
    vec4 bound = SCENE_BOUND;
#ifdef FX_SOFT_SHADOWS
    if (o.shadows == 2) bound.w += maxt / uShadowK;
#endif
    vec2 span = sphereSpan(ro, L, bound);
    bool planeSafe = true;
#ifdef SCENE_PLANE_Y
    planeSafe = L.y >= 0.0;
#endif
    if (planeSafe && (span.y < 0.0 || span.x > maxt)) return lit;
#ifdef MARCH_SHADOW_EXIT
    // Past the (penumbra-inflated) bound nothing can darken the ray: stop there.
    if (planeSafe) maxt = min(maxt, span.y);
#endif
#endif
    bool casts = o.shadows == 1;
    float k = 0.0;
#ifdef FX_SOFT_SHADOWS
    casts = casts || o.shadows == 2;
    k = uShadowK;
#endif
    if (!casts) return lit;
    return shadowBegin(ro, L, 0.01, maxt, o.shadows == 2, k);
}
#endif

// One light's Blinn-Phong term, shadow factor sh applied.
vec3 lightTerm(Light l, vec3 L, vec3 n, vec3 rd, Material m, float diff, float cone, float sh, ShadeOptions o) {
    vec3 halfway = normalize(L - rd);
    float spec = diff > 0.0 ? pow(max(0.0, dot(n, halfway)), m.shininess) * m.specular : 0.0;
    vec3 c = vec3(0.0);
    if (o.diffuse) c += m.color * diff;
    if (o.specular) c += vec3(spec);
    return c * l.color * l.intensity * cone * sh;
}
