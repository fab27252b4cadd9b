// core.glsl — everything after the scene: map() from the scene, the marcher, lighting,
// optics and the bounce loop render(). main.glsl adds main(); selftest probes include this
// file directly. The scene must define:
//   Hit sceneObjects(vec3 p)              everything but an optional ground plane
//   int sceneLightCount(); Light sceneLight(int i)
// and may define SCENE_PLANE_Y + Material scenePlaneMaterial(vec3 p) (ground plane),
// SCENE_BOUND (vec4 bounding sphere), SCENE_BACKGROUND + vec3 sceneBackground(vec3 rd),
// SCENE_TEXTURES + vec3 sceneTexture(int id, vec3 p, vec3 n, vec3 base) (used only with the
// textures effect),
// SCENE_OPTIONS + void sceneOptions(vec2 uv, inout ShadeOptions o), and SCENE_GRID (vec2:
// the view repeated in cols x rows cells; sceneOptions then gets each cell's centre).

#ifndef VIEW_MODE
#define VIEW_MODE VIEW_COLOR   // the host defines VIEW_<NAME> for each debug view
#endif

#ifdef FX_FOG
uniform float uFogDensity = 0.02;   // @slider(0, 0.5)
#endif

// The one function that evaluates the scene's distance: every ray query (march, normal
// taps, shadow rays, AO) calls it from a single site of its own, so the driver compiles the
// scene SDF once per query kind rather than once per tap — compile time grows with the
// number of inlined copies. Scenes divide stretched shapes by their Lipschitz factor
// themselves (transforms.glsl), so it stays a bound. withPlane: include the ground plane.
float field(vec3 p, bool withPlane) {
    gEvals++;
    float d = sceneObjects(p).d;
#ifdef SCENE_PLANE_Y
    if (withPlane) d = min(d, p.y - SCENE_PLANE_Y);
#endif
    return d;
}

// The field every algorithm samples.
float map(vec3 p) {
    return field(p, true);
}

// What the primary marcher samples: without the plane when it is intersected analytically.
float mapMarch(vec3 p) {
#if defined(MARCH_ANALYTIC_PLANES) && defined(SCENE_PLANE_Y)
    return field(p, false);
#else
    return field(p, true);
#endif
}

#include "inspect.glsl"
#include "marcher.glsl"
#include "lighting.glsl"
#include "shading.glsl"
#include "optics.glsl"

vec3 background(vec3 rd) {
#ifdef SCENE_BACKGROUND
    return sceneBackground(rd);
#else
    return mix(vec3(0.75, 0.82, 0.9), vec3(0.3, 0.5, 0.85), clamp(rd.y * 1.5 + 0.3, 0.0, 1.0));
#endif
}

float surfaceOffset(float t) {
    return max(0.002, 2.0 * hitThreshold(t)) * max(1.0, t * 0.01);
}

#ifdef FX_REFRACTION
// Entering a refractive object hit at p (outward normal n) along rd: the ray inside.
void refractEnter(vec3 p, vec3 rd, vec3 n, float ior, float off, out vec3 q, out vec3 d) {
    bool tir;
    d = refractDir(rd, n, 1.0, ior, tir);
    q = p - n * off;
}

// Inside, after marching t along d to the far side (outward normal nOut there): leave
// (returns true) or reflect internally (total internal reflection).
bool refractInsideStep(inout vec3 q, inout vec3 d, float t, vec3 nOut, float ior, float off) {
    q += d * t;
    bool tir;
    d = refractDir(d, -nOut, ior, 1.0, tir);
    if (!tir) {
        q += nOut * off;
        return true;
    }
    q -= nOut * off;
    return false;
}

// Through a refractive object hit at p (outward normal n) along rd: enter, march the
// inverted field inside, leave; total internal reflection reflects inside, up to
// uInternalBounces times. Returns the distance travelled inside; exitPos/exitDir continue.
// render() takes the same steps one segment at a time.
float refractThrough(vec3 p, vec3 rd, vec3 n, float ior, float off, float t0, out vec3 exitPos, out vec3 exitDir) {
    vec3 q, d;
    refractEnter(p, rd, n, ior, off, q, d);
    float inside = 0.0;
    for (int k = 0; k <= uInternalBounces; k++) {
        March ir = march(q, d, 0.0, uMaxDist, -1.0);
        inside += ir.t;
        vec3 nOut = calcNormal(q + d * ir.t, t0 + inside);
        if (refractInsideStep(q, d, ir.t, nOut, ior, off)) break;
    }
    exitPos = q;
    exitDir = d;
    return inside;
}
#endif

// Ray segments of render(): a primary or bounced ray, a Fresnel reflection (shaded with no
// further bounces), a march inside a refractive object.
#define SEG_MAIN 0
#define SEG_FRESNEL 1
#define SEG_INSIDE 2

// The bounce loop, one segment per iteration and one traceShade() call for all of them,
// so the scene is compiled once however many kinds of rays the effects ask for.
vec3 render(vec3 ro, vec3 rd, ShadeOptions o, out March first, out vec3 firstNormal) {
    vec3 color = vec3(0.0);
    vec3 through = vec3(1.0);
    firstNormal = vec3(0.0);
    first = March(0.0, false, false, false, 0, false);
    int bounces = 0;
#if defined(FX_REFLECTION) || defined(FX_REFRACTION)
    bounces = uBounces;
#endif
    int internal = 0;
#ifdef FX_REFRACTION
    internal = uInternalBounces;
#endif
    int kind = SEG_MAIN;
    int b = 0;
    // A refraction in progress: where it entered, its shares, and the ray inside.
    vec3 pEnter = vec3(0.0), nEnter = vec3(0.0), rdEnter = vec3(0.0);
    Material mEnter = mat(vec3(1.0));
    float refr = 0.0, fres = 0.0, hitFog = 1.0, off = 0.0, tEnter = 0.0, inside = 0.0;
    vec3 q = vec3(0.0), d = vec3(0.0);
    int k = 0;
    int budget = (bounces + 1) * (internal + 3);
    for (int seg = uZero; seg < budget; seg++) {
        vec3 sro = ro, srd = rd;
        float sgn = 1.0, tBase = 0.0;
        bool normalOnly = false;
        if (kind == SEG_FRESNEL) {
            sro = pEnter + nEnter * off;
            srd = reflect(rdEnter, nEnter);
        } else if (kind == SEG_INSIDE) {
            sro = q;
            srd = d;
            sgn = -1.0;
            normalOnly = true;
            tBase = tEnter + inside;
        }
#ifdef INSPECT_PASS
        gTraceKind = kind == SEG_FRESNEL ? TRACE_FRESNEL : kind == SEG_INSIDE ? TRACE_INSIDE
            : b == 0 ? TRACE_PRIMARY : TRACE_BOUNCE;
#endif
        Trace tr = traceShade(sro, srd, sgn, normalOnly, tBase, o);
        if (kind == SEG_MAIN) {
            March r = tr.r;
            if (b == 0) first = r;
            if (!r.hit) {
                color += through * background(rd);
                break;
            }
            vec3 p = ro + rd * r.t;
            vec3 n = tr.n;
            Material m = tr.m;
            vec3 local = tr.local;
            if (b == 0) firstNormal = n;
            float refl = 0.0;
            refr = 0.0;
#ifdef FX_REFLECTION
            refl = m.reflectivity;
#endif
#ifdef FX_REFRACTION
            refr = m.refractivity;
#endif
            hitFog = 1.0;
#ifdef FX_FOG
            hitFog = exp(-uFogDensity * r.t);
            local = mix(background(rd), local, hitFog);
#endif
            color += through * local * max(0.0, 1.0 - refl - refr);
            if (b == bounces || (refl <= 0.0 && refr <= 0.0)) break;
            off = surfaceOffset(r.t);
#ifdef FX_REFRACTION
            if (refr > 0.0) {
                fres = 0.0;
                pEnter = p;
                nEnter = n;
                rdEnter = rd;
                mEnter = m;
                tEnter = r.t;
                inside = 0.0;
                k = 0;
                refractEnter(p, rd, n, m.ior, off, q, d);
                kind = SEG_INSIDE;
#ifdef FX_FRESNEL
                fres = fresnelSchlick(-dot(rd, n), 1.0, m.ior);
                kind = SEG_FRESNEL;
#endif
                continue;
            }
#endif
            through *= refl * mix(vec3(1.0), m.color, 0.3) * hitFog;
            ro = p + n * off;
            rd = reflect(rd, n);
            b++;
        }
#ifdef FX_REFRACTION
        else if (kind == SEG_FRESNEL) {
            vec3 c = tr.r.hit ? tr.local : background(srd);
            color += through * refr * fres * c;
            kind = SEG_INSIDE;
        } else {
            inside += tr.r.t;
            bool left = refractInsideStep(q, d, tr.r.t, tr.n, mEnter.ior, off);
            k++;
            if (left || k > internal) {
                through *= refr * (1.0 - fres) * mEnter.color * exp(-uAbsorption * inside) * hitFog;
                ro = q;
                rd = d;
                b++;
                kind = SEG_MAIN;
            }
        }
#endif
    }
#ifdef FX_FOG
    if (!first.hit) color = background(rd);
#endif
    return color;
}
