// shading.glsl — one ray segment: march, then shade the hit (normal, material, each
// light with its shadow ray, AO). Drivers inline every call, so the scene SDF is compiled
// once per call site of the field: render() calls traceShade() from one place, and inside
// it each kind of query has one site in a loop the compiler does not unroll — five copies
// (march, normal taps, material, shadow rays, AO samples) instead of 17 (Demo 1) or 45
// (Demo 2) before. Fusing them further into one state-machine loop compiled faster still
// but made frames 2-5x slower on llvmpipe (SIMD lanes in different phases pay for every
// phase): measured and rejected, see README. The steps are marcher.glsl's and
// lighting.glsl's (marchStep, normalTap, shadowStep, aoTerm, lightTerm), which selftest
// checks.

// The scene with materials (distance-only queries use field()).
Hit fieldHit(vec3 p, bool withPlane) {
    Hit h = sceneObjects(p);
#ifdef SCENE_PLANE_Y
    if (withPlane) h = opUnion(h, Hit(p.y - SCENE_PLANE_Y, scenePlaneMaterial(p)));
#endif
    return h;
}

Material surfaceMaterial(Material m, vec3 p, vec3 n) {
#if defined(SCENE_TEXTURES) && defined(FX_TEXTURES)
    if (m.texture > 0) m.color = sceneTexture(m.texture, p, n, m.color);
#endif
    return m;
}

// What tracing one segment found.
struct Trace {
    March r;          // the march
    vec3 n;           // normal where it ended (when hit, or always for normalOnly)
    Material m;       // textured material (full shading only)
    vec3 local;       // shaded colour of the hit (full shading only)
};

// March from ro along rd (sgn = -1: inside objects); then, on a hit, shade it (normal,
// material, lights with shadows, AO) — or with normalOnly, just take the normal where the
// march ended, its epsilon scaled by tBase + t (refraction inside an object).
Trace traceShade(vec3 ro, vec3 rd, float sgn, bool normalOnly, float tBase, ShadeOptions o) {
    Trace tr;
    // The first segment is the primary ray: it starts where the cone pre-pass found space
    // free (0 without it); later segments start at their own origin.
    tr.r = march(ro, rd, gConeStart, uMaxDist, sgn);
    gConeStart = 0.0;
    gFreeTrack = false;
    gStartStep = 0;
    gStartFrom = 0;
    gKnownAt = -1.0;
    tr.n = vec3(0.0, 1.0, 0.0);
    tr.m = mat(vec3(1.0));
    tr.local = vec3(0.0);
    if (!normalOnly && !tr.r.hit) return tr;
    vec3 p = ro + rd * tr.r.t;
    tr.n = hitNormal(tr.r, p, tBase + tr.r.t);
    if (normalOnly) return tr;
    tr.m = surfaceMaterial(fieldHit(p, true).m, p, tr.n);
#ifdef INSPECT_PASS
    traceMaterial(tr.m);
#endif
    vec3 sum = vec3(0.0);
    vec3 meanColor = vec3(0.0);
    int count = sceneLightCount();
    // Not unrolled (the start depends on a uniform): one shadow ray for all lights.
    for (int j = uZero; j < count; j++) {
        Light l = sceneLight(j);
        meanColor += l.color / float(count);
        float dist, cone;
        vec3 L = toLight(l, p, dist, cone);
        float diff = max(0.0, dot(L, tr.n));
#if defined(INSPECT_PASS) && (defined(FX_SHADOWS) || defined(FX_SOFT_SHADOWS))
        if (diff <= 0.0) {
            traceBegin(TRACE_SHADOW, j, p, L, 0.0);
            traceEnd(STOP_LIGHT_BEHIND, 0.0, 0.0);
        }
#endif
        if (diff <= 0.0 && !o.specular) continue;
        float sh = 1.0;
#if defined(FX_SHADOWS) || defined(FX_SOFT_SHADOWS)
        if ((o.diffuse || o.specular) && diff > 0.0) {
            ShadowRay sr = shadowSetup(p, tr.n, L, dist, o);
#ifdef INSPECT_PASS
            bool needed = !sr.done;
            traceBegin(TRACE_SHADOW, j, sr.ro, sr.rd, sr.t);
#endif
            for (int i = 0; i < uShadowSteps && !sr.done; i++) {
#ifdef INSPECT_PASS
                float t = sr.t;
                float h = mapShadow(shadowPoint(sr), sr.rd);
                shadowStep(sr, h);
                traceStep(t, h, sr.res, sr.t - t);
#else
                shadowStep(sr, mapShadow(shadowPoint(sr), sr.rd));
#endif
            }
            sh = sr.lit;
#ifdef INSPECT_PASS
            traceEnd(!needed ? STOP_NOT_NEEDED : sr.lit <= 0.0 ? STOP_OCCLUDED
                : sr.t < sr.maxt ? STOP_STEP_LIMIT : STOP_REACHED_LIGHT, sr.t, sr.lit);
#endif
        }
#endif
        sum += lightTerm(l, L, tr.n, rd, tr.m, diff, cone, sh, o);
    }
    float occ = 1.0;
#ifdef FX_AO
    if (o.ao) occ = ambientOcclusion(p, tr.n);
#endif
    if (o.ambient) sum += uAmbient * meanColor * tr.m.color * occ;
    tr.local = sum;
    return tr;
}
