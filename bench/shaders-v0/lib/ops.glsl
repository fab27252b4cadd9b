// ops.glsl — combining SDFs (thesis 3.1.4, 4.2.6): union, intersection, difference and
// their smooth versions with smoothness k, on distances and on Hits (materials blend).
// The smooth versions are iq's polynomial smin; they keep the field a bound.

float opUnion(float a, float b) { return min(a, b); }
float opIntersect(float a, float b) { return max(a, b); }
float opSubtract(float a, float b) { return max(a, -b); }   // a minus b

float opSmoothUnion(float a, float b, float k) {
    float h = clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
    return mix(b, a, h) - k * h * (1.0 - h);
}

float opSmoothIntersect(float a, float b, float k) {
    float h = clamp(0.5 - 0.5 * (b - a) / k, 0.0, 1.0);
    return mix(b, a, h) + k * h * (1.0 - h);
}

float opSmoothSubtract(float a, float b, float k) {
    float h = clamp(0.5 - 0.5 * (a + b) / k, 0.0, 1.0);
    return mix(a, -b, h) + k * h * (1.0 - h);
}

Hit hit(float d, Material m) { return Hit(d, m); }

Hit opUnion(Hit a, Hit b) { return a.d < b.d ? a : b; }
Hit opIntersect(Hit a, Hit b) { return a.d > b.d ? a : b; }
Hit opSubtract(Hit a, Hit b) { return a.d > -b.d ? a : Hit(-b.d, a.m); }

Hit opSmoothUnion(Hit a, Hit b, float k) {
    float h = clamp(0.5 + 0.5 * (b.d - a.d) / k, 0.0, 1.0);
    return Hit(mix(b.d, a.d, h) - k * h * (1.0 - h), mixMaterial(b.m, a.m, h));
}

Hit opSmoothIntersect(Hit a, Hit b, float k) {
    float h = clamp(0.5 - 0.5 * (b.d - a.d) / k, 0.0, 1.0);
    return Hit(mix(b.d, a.d, h) + k * h * (1.0 - h), mixMaterial(b.m, a.m, h));
}

Hit opSmoothSubtract(Hit a, Hit b, float k) {
    float h = clamp(0.5 - 0.5 * (a.d + b.d) / k, 0.0, 1.0);
    return Hit(mix(a.d, -b.d, h) + k * h * (1.0 - h), a.m);
}

// Bounding volume (thesis 3.4.1) inside map(): when p is farther than `margin` from the
// cheap bound `dBound`, return the bound instead of evaluating the expensive shape.
// Usage: float b = sdSphere(p - c, r); if (b > margin) return b; return expensive(p);
bool outsideBound(float dBound, float margin) { return dBound > margin; }
