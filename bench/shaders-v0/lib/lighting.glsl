// lighting.glsl — normals (4.3.1), Blinn-Phong (3.3, 4.3.2), point/directional/spot lights
// summed with ambient tinted by their mean colour (4.3.4), hard and soft shadows (4.3.3)
// and ambient occlusion (4.3.5). Shadows and AO exist only under FX_SHADOWS /
// FX_SOFT_SHADOWS / FX_AO.

uniform float uNormalEps = 0.0005;  // @slider(1e-6, 0.1, log)
uniform bool uNormalTetra = true;
uniform float uAmbient = 0.15;      // @slider(0, 1)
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

vec3 normalCentral(vec3 p, float t) {
    float e = normalEps(t);
    return safeNormalize(vec3(
        map(p + vec3(e, 0, 0)) - map(p - vec3(e, 0, 0)),
        map(p + vec3(0, e, 0)) - map(p - vec3(0, e, 0)),
        map(p + vec3(0, 0, e)) - map(p - vec3(0, 0, e))));
}

vec3 normalTetra(vec3 p, float t) {
    float e = normalEps(t);
    const vec2 k = vec2(1.0, -1.0);
    return safeNormalize(k.xyy * map(p + k.xyy * e) + k.yyx * map(p + k.yyx * e)
        + k.yxy * map(p + k.yxy * e) + k.xxx * map(p + k.xxx * e));
}

vec3 calcNormal(vec3 p, float t) {
    return uNormalTetra ? normalTetra(p, t) : normalCentral(p, t);
}

#if defined(FX_SHADOWS) || defined(FX_SOFT_SHADOWS)
// The field shadow rays march: without the ground plane when the ray rises, since a plane
// cannot occlude a point on or above it from a light above it (and its own grazing
// distances would only add a false penumbra).
float mapShadow(vec3 p, vec3 rd) {
#ifdef SCENE_PLANE_Y
    if (rd.y >= 0.0) {
        gEvals++;
        return sceneObjects(p).d;
    }
#endif
    return map(p);
}

// 1 lit, 0 occluded.
float hardShadow(vec3 ro, vec3 rd, float mint, float maxt) {
    float t = mint;
    for (int i = 0; i < uShadowSteps && t < maxt; i++) {
        float h = mapShadow(ro + rd * t, rd);
        if (h < 0.001 * max(1.0, t)) return 0.0;
        t += h;
    }
    return 1.0;
}
#endif

#ifdef FX_SOFT_SHADOWS
// The thesis's k*h/t (Výpis 15), and the improved variant (Aaltonen / Quilez) that uses the
// previous step to estimate the closest approach and so avoids banding and leaks. mint > 0
// and t - y >= 1e-4 keep both away from division by zero; the result is clamped to [0, 1].
float softShadow(vec3 ro, vec3 rd, float mint, float maxt, float k) {
    float res = 1.0;
    float t = max(mint, 1e-4);
    float ph = 1e20;
    for (int i = 0; i < uShadowSteps && t < maxt; i++) {
        float h = mapShadow(ro + rd * t, rd);
        if (h < 0.001 * max(1.0, t)) return 0.0;
        if (uShadowImproved) {
            // Closest approach estimated from the previous sphere; only valid while
            // h <= 2 ph, which a bound (not exact) SDF can break: then fall back to k*h/t
            // instead of reading d = 0 (a false full shadow).
            float y = h * h / (2.0 * ph);
            bool valid = y < h;
            float d = valid ? sqrt(h * h - y * y) : h;
            res = min(res, k * d / max(1e-4, valid ? t - y : t));
            ph = h;
        } else {
            res = min(res, k * h / t);
        }
        t += h;
    }
    res = clamp(res, 0.0, 1.0);
    return uShadowImproved ? res * res * (3.0 - 2.0 * res) : res;
}
#endif

#ifdef FX_AO
// Thesis Výpis 16, normalised by the sample count and clamped to [0, 1]. The samples split
// a fixed radius (step = uAoRadius / uAoSamples), so more samples converge instead of
// probing farther.
float ambientOcclusion(vec3 p, vec3 n) {
    float ao = 0.0;
    for (int i = 1; i <= uAoSamples; i++) {
        float dist = uAoRadius * float(i) / float(max(uAoSamples, 1));
        ao += max(0.0, (dist - map(p + n * dist)) / dist);
    }
    return clamp(1.0 - ao * uAoIntensity / float(max(uAoSamples, 1)), 0.0, 1.0);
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

float shadowFactor(vec3 p, vec3 n, vec3 L, float dist, ShadeOptions o) {
    float s = 1.0;
#if defined(FX_SHADOWS) || defined(FX_SOFT_SHADOWS)
    vec3 ro = p + n * 0.002 * max(1.0, length(p - uCamPos));
    float maxt = min(dist, uShadowMaxDist);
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
    if (planeSafe && (span.y < 0.0 || span.x > maxt)) return 1.0;
#endif
    if (o.shadows == 1) s = hardShadow(ro, L, 0.01, maxt);
#endif
#ifdef FX_SOFT_SHADOWS
    if (o.shadows == 2) s = softShadow(ro, L, 0.01, maxt, uShadowK);
#endif
    return s;
}

// Blinn-Phong from every scene light, ambient tinted by their mean colour.
vec3 shade(vec3 p, vec3 n, vec3 rd, Material m, ShadeOptions o) {
    vec3 sum = vec3(0.0);
    vec3 meanColor = vec3(0.0);
    int count = sceneLightCount();
    for (int i = 0; i < count; i++) {
        Light l = sceneLight(i);
        meanColor += l.color / float(count);
        float dist, cone;
        vec3 L = toLight(l, p, dist, cone);
        float diff = max(0.0, dot(L, n));
        if (diff <= 0.0 && !o.specular) continue;
        float sh = (o.diffuse || o.specular) && diff > 0.0 ? shadowFactor(p, n, L, dist, o) : 1.0;
        vec3 halfway = normalize(L - rd);
        float spec = diff > 0.0 ? pow(max(0.0, dot(n, halfway)), m.shininess) * m.specular : 0.0;
        vec3 c = vec3(0.0);
        if (o.diffuse) c += m.color * diff;
        if (o.specular) c += vec3(spec);
        sum += c * l.color * l.intensity * cone * sh;
    }
    float occ = 1.0;
#ifdef FX_AO
    if (o.ao) occ = ambientOcclusion(p, n);
#endif
    if (o.ambient) sum += uAmbient * meanColor * m.color * occ;
    return sum;
}
