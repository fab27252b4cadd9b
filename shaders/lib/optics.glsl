// optics.glsl — reflection and refraction (thesis 3.1.7, 4.4). Directions here are pure
// functions (tested by `marchlab selftest`); the bounce loop lives in core.glsl and exists
// only under FX_REFLECTION / FX_REFRACTION.

#if defined(FX_REFLECTION) || defined(FX_REFRACTION)
uniform int uBounces = 3;           // @slider(0, 8)
#endif
#ifdef FX_REFRACTION
uniform float uAbsorption = 0.3;    // @slider(0, 5)
uniform int uInternalBounces = 4;   // @slider(0, 8)
#endif

// Schlick's approximation of the Fresnel reflectance for cosTheta = cos of the incidence
// angle, between media n1 -> n2. Beyond the critical angle it is 1.
float fresnelSchlick(float cosTheta, float n1, float n2) {
    float r0 = (n1 - n2) / (n1 + n2);
    r0 *= r0;
    if (n1 > n2) {
        float n = n1 / n2;
        float sinT2 = n * n * (1.0 - cosTheta * cosTheta);
        if (sinT2 > 1.0) return 1.0;
        cosTheta = sqrt(1.0 - sinT2);
    }
    float x = 1.0 - clamp(cosTheta, 0.0, 1.0);
    return clamp(r0 + (1.0 - r0) * x * x * x * x * x, 0.0, 1.0);
}

// Refract unit direction d at unit normal n (facing against d) from n1 into n2 (thesis
// Výpis 19). Beyond the critical angle it returns the reflection (total internal
// reflection) instead of the thesis's zero vector, and sets tir.
vec3 refractDir(vec3 d, vec3 n, float n1, float n2, out bool tir) {
    float eta = n1 / n2;
    float cosI = -dot(n, d);
    float sinT2 = eta * eta * (1.0 - cosI * cosI);
    tir = sinT2 > 1.0;
    if (tir) return reflect(d, n);
    float cosT = sqrt(1.0 - sinT2);
    return normalize(eta * d + (eta * cosI - cosT) * n);
}
