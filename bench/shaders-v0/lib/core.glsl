// core.glsl — everything after the scene: map() from the scene, the marcher, lighting,
// optics and the bounce loop render(). main.glsl adds main(); selftest probes include this
// file directly. The scene must define:
//   Hit sceneObjects(vec3 p)              everything but an optional ground plane
//   int sceneLightCount(); Light sceneLight(int i)
// and may define SCENE_PLANE_Y + Material scenePlaneMaterial(vec3 p) (ground plane),
// SCENE_BOUND (vec4 bounding sphere), SCENE_BACKGROUND + vec3 sceneBackground(vec3 rd),
// SCENE_TEXTURES + vec3 sceneTexture(int id, vec3 p, vec3 n, vec3 base),
// SCENE_OPTIONS + void sceneOptions(vec2 uv, inout ShadeOptions o), and SCENE_GRID (vec2:
// the view repeated in cols x rows cells; sceneOptions then gets each cell's centre).

#ifndef VIEW_MODE
#define VIEW_MODE 0   // 0 color, 1 steps, 2 evals, 3 distance, 4 normals, 5 nan
#endif

#ifdef FX_FOG
uniform float uFogDensity = 0.02;   // @slider(0, 0.5)
#endif

Hit sceneHit(vec3 p) {
#ifdef SCENE_PLANE_Y
    return opUnion(sceneObjects(p), Hit(p.y - SCENE_PLANE_Y, scenePlaneMaterial(p)));
#else
    return sceneObjects(p);
#endif
}

// The field every algorithm samples (scenes divide stretched shapes by their Lipschitz
// factor themselves, see transforms.glsl, so it stays a bound).
float map(vec3 p) {
    gEvals++;
    return sceneHit(p).d;
}

// What the primary marcher samples: without the plane when it is intersected analytically.
float mapMarch(vec3 p) {
#if defined(MARCH_ANALYTIC_PLANES) && defined(SCENE_PLANE_Y)
    gEvals++;
    return sceneObjects(p).d;
#else
    return map(p);
#endif
}

#include "marcher.glsl"
#include "lighting.glsl"
#include "optics.glsl"

vec3 background(vec3 rd) {
#ifdef SCENE_BACKGROUND
    return sceneBackground(rd);
#else
    return mix(vec3(0.75, 0.82, 0.9), vec3(0.3, 0.5, 0.85), clamp(rd.y * 1.5 + 0.3, 0.0, 1.0));
#endif
}

Material surface(vec3 p, vec3 n) {
    Material m = sceneHit(p).m;
#ifdef SCENE_TEXTURES
    if (m.texture > 0) m.color = sceneTexture(m.texture, p, n, m.color);
#endif
    return m;
}

float surfaceOffset(float t) {
    return max(0.002, 2.0 * hitThreshold(t)) * max(1.0, t * 0.01);
}

// One shaded sample along a ray with no further bounces (Fresnel reflections).
vec3 shadeOnce(vec3 ro, vec3 rd, ShadeOptions o) {
    March r = march(ro, rd, 0.0, uMaxDist, 1.0);
    if (!r.hit) return background(rd);
    vec3 p = ro + rd * r.t;
    vec3 n = calcNormal(p, r.t);
    return shade(p, n, rd, surface(p, n), o);
}

#ifdef FX_REFRACTION
// Through a refractive object hit at p (outward normal n) along rd: enter, march the
// inverted field inside, leave; total internal reflection reflects inside, up to
// uInternalBounces times. Returns the distance travelled inside; exitPos/exitDir continue.
float refractThrough(vec3 p, vec3 rd, vec3 n, float ior, float off, float t0, out vec3 exitPos, out vec3 exitDir) {
    bool tir;
    vec3 d = refractDir(rd, n, 1.0, ior, tir);
    vec3 q = p - n * off;
    float inside = 0.0;
    for (int k = 0; k <= uInternalBounces; k++) {
        March ir = march(q, d, 0.0, uMaxDist, -1.0);
        inside += ir.t;
        q += d * ir.t;
        vec3 nOut = calcNormal(q, t0 + inside);
        d = refractDir(d, -nOut, ior, 1.0, tir);
        if (!tir) {
            q += nOut * off;
            break;
        }
        q -= nOut * off;
    }
    exitPos = q;
    exitDir = d;
    return inside;
}
#endif

vec3 render(vec3 ro, vec3 rd, ShadeOptions o, out March first, out vec3 firstNormal) {
    vec3 color = vec3(0.0);
    vec3 through = vec3(1.0);
    firstNormal = vec3(0.0);
    first = March(0.0, false, false, false, 0, false);
    int bounces = 0;
#if defined(FX_REFLECTION) || defined(FX_REFRACTION)
    bounces = uBounces;
#endif
    for (int b = 0; b <= bounces; b++) {
        March r = march(ro, rd, 0.0, uMaxDist, 1.0);
        if (b == 0) first = r;
        if (!r.hit) {
            color += through * background(rd);
            break;
        }
        vec3 p = ro + rd * r.t;
        vec3 n = calcNormal(p, r.t);
        if (b == 0) firstNormal = n;
        Material m = surface(p, n);
        vec3 local = shade(p, n, rd, m, o);
        float refl = 0.0, refr = 0.0;
#ifdef FX_REFLECTION
        refl = m.reflectivity;
#endif
#ifdef FX_REFRACTION
        refr = m.refractivity;
#endif
        float hitFog = 1.0;
#ifdef FX_FOG
        hitFog = exp(-uFogDensity * r.t);
        local = mix(background(rd), local, hitFog);
#endif
        color += through * local * max(0.0, 1.0 - refl - refr);
        if (b == bounces || (refl <= 0.0 && refr <= 0.0)) break;
        float off = surfaceOffset(r.t);
#ifdef FX_REFRACTION
        if (refr > 0.0) {
            float fres = 0.0;
#ifdef FX_FRESNEL
            fres = fresnelSchlick(-dot(rd, n), 1.0, m.ior);
            color += through * refr * fres * shadeOnce(p + n * off, reflect(rd, n), o);
#endif
            vec3 q, d;
            float inside = refractThrough(p, rd, n, m.ior, off, r.t, q, d);
            through *= refr * (1.0 - fres) * m.color * exp(-uAbsorption * inside) * hitFog;
            ro = q;
            rd = d;
            continue;
        }
#endif
        through *= refl * mix(vec3(1.0), m.color, 0.3) * hitFog;
        ro = p + n * off;
        rd = reflect(rd, n);
    }
#ifdef FX_FOG
    if (!first.hit) color = background(rd);
#endif
    return color;
}
