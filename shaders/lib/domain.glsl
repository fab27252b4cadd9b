// domain.glsl — hg_sdf's domain operators (Mercury, hg_sdf.glsl), with its names and
// semantics: each changes p in place and returns the cell index (pMod*) or the side
// (pMirror*, pReflect). Angles in radians.

float sgn(float x) { return (x < 0.0) ? -1.0 : 1.0; }
vec2 sgn(vec2 v) { return vec2((v.x < 0.0) ? -1.0 : 1.0, (v.y < 0.0) ? -1.0 : 1.0); }

// Rotate by a radians (positive: from +x towards -y, hg_sdf's sense).
void pR(inout vec2 p, float a) { p = cos(a) * p + sin(a) * vec2(p.y, -p.x); }

// Rotate by 45 degrees.
void pR45(inout vec2 p) { p = (p + vec2(p.y, -p.x)) * sqrt(0.5); }

// Repeat every size along one axis; returns the cell.
float pMod1(inout float p, float size) {
    float halfsize = size * 0.5;
    float c = floor((p + halfsize) / size);
    p = mod(p + halfsize, size) - halfsize;
    return c;
}

// pMod1 mirrored every other cell.
float pModMirror1(inout float p, float size) {
    float halfsize = size * 0.5;
    float c = floor((p + halfsize) / size);
    p = mod(p + halfsize, size) - halfsize;
    p *= mod(c, 2.0) * 2.0 - 1.0;
    return c;
}

// Repeat only on the positive side.
float pModSingle1(inout float p, float size) {
    float halfsize = size * 0.5;
    float c = floor((p + halfsize) / size);
    if (p >= 0.0) p = mod(p + halfsize, size) - halfsize;
    return c;
}

// Repeat only cells start..stop.
float pModInterval1(inout float p, float size, float start, float stop) {
    float halfsize = size * 0.5;
    float c = floor((p + halfsize) / size);
    p = mod(p + halfsize, size) - halfsize;
    if (c > stop) {
        p += size * (c - stop);
        c = stop;
    }
    if (c < start) {
        p += size * (c - start);
        c = start;
    }
    return c;
}

// Repeat around the origin `repetitions` times; the first copy is centred on +x.
float pModPolar(inout vec2 p, float repetitions) {
    float angle = 2.0 * PI / repetitions;
    float a = atan(p.y, p.x) + angle / 2.0;
    float r = length(p);
    float c = floor(a / angle);
    a = mod(a, angle) - angle / 2.0;
    p = vec2(cos(a), sin(a)) * r;
    if (abs(c) >= (repetitions / 2.0)) c = abs(c);
    return c;
}

// Repeat in two dimensions.
vec2 pMod2(inout vec2 p, vec2 size) {
    vec2 c = floor((p + size * 0.5) / size);
    p = mod(p + size * 0.5, size) - size * 0.5;
    return c;
}

// pMod2 mirrored every other cell.
vec2 pModMirror2(inout vec2 p, vec2 size) {
    vec2 halfsize = size * 0.5;
    vec2 c = floor((p + halfsize) / size);
    p = mod(p + halfsize, size) - halfsize;
    p *= mod(c, vec2(2.0)) * 2.0 - vec2(1.0);
    return c;
}

// A grid of mirrored cells with the diagonal folded: one shape makes a grid pattern.
vec2 pModGrid2(inout vec2 p, vec2 size) {
    vec2 c = floor((p + size * 0.5) / size);
    p = mod(p + size * 0.5, size) - size * 0.5;
    p *= mod(c, vec2(2.0)) * 2.0 - vec2(1.0);
    p -= size / 2.0;
    if (p.x > p.y) p.xy = p.yx;
    return floor(c / 2.0);
}

// Repeat in three dimensions.
vec3 pMod3(inout vec3 p, vec3 size) {
    vec3 c = floor((p + size * 0.5) / size);
    p = mod(p + size * 0.5, size) - size * 0.5;
    return c;
}

// Mirror at an axis-aligned plane dist from the origin; returns the side.
float pMirror(inout float p, float dist) {
    float s = sgn(p);
    p = abs(p) - dist;
    return s;
}

// Mirror in both axes and at the diagonal.
vec2 pMirrorOctant(inout vec2 p, vec2 dist) {
    vec2 s = sgn(p);
    pMirror(p.x, dist.x);
    pMirror(p.y, dist.y);
    if (p.y > p.x) p.xy = p.yx;
    return s;
}

// Reflect space at a plane (unit normal, offset); returns the side.
float pReflect(inout vec3 p, vec3 planeNormal, float offset) {
    float t = dot(p, planeNormal) + offset;
    if (t < 0.0) p = p - (2.0 * t) * planeNormal;
    return sgn(t);
}
