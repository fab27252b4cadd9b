// combinators.glsl — hg_sdf's combinators (Mercury, hg_sdf.glsl) with its names and
// argument order (a and b are distances; difference is a minus b). r is the size of the
// rounding, chamfer, columns or stairs; n their count. The columns ones skip their work
// away from the seam, which hg_sdf notes makes the field discontinuous there.

float fOpUnionChamfer(float a, float b, float r) {
    return min(min(a, b), (a - r + b) * sqrt(0.5));
}

float fOpIntersectionChamfer(float a, float b, float r) {
    return max(max(a, b), (a + r + b) * sqrt(0.5));
}

float fOpDifferenceChamfer(float a, float b, float r) {
    return fOpIntersectionChamfer(a, -b, r);
}

float fOpUnionRound(float a, float b, float r) {
    vec2 u = max(vec2(r - a, r - b), vec2(0.0));
    return max(r, min(a, b)) - length(u);
}

float fOpIntersectionRound(float a, float b, float r) {
    vec2 u = max(vec2(r + a, r + b), vec2(0.0));
    return min(-r, max(a, b)) + length(u);
}

float fOpDifferenceRound(float a, float b, float r) {
    return fOpIntersectionRound(a, -b, r);
}

float fOpUnionColumns(float a, float b, float r, float n) {
    if ((a < r) && (b < r)) {
        vec2 p = vec2(a, b);
        float columnradius = r * sqrt(2.0) / ((n - 1.0) * 2.0 + sqrt(2.0));
        pR45(p);
        p.x -= sqrt(2.0) / 2.0 * r;
        p.x += columnradius * sqrt(2.0);
        if (mod(n, 2.0) == 1.0) p.y += columnradius;
        pMod1(p.y, columnradius * 2.0);
        float result = length(p) - columnradius;
        result = min(result, p.x);
        result = min(result, a);
        return min(result, b);
    }
    return min(a, b);
}

float fOpDifferenceColumns(float a, float b, float r, float n) {
    a = -a;
    float m = min(a, b);
    if ((a < r) && (b < r)) {
        vec2 p = vec2(a, b);
        float columnradius = r * sqrt(2.0) / ((n - 1.0) * 2.0 + sqrt(2.0));
        pR45(p);
        p.y += columnradius;
        p.x -= sqrt(2.0) / 2.0 * r;
        p.x += -columnradius * sqrt(2.0) / 2.0;
        if (mod(n, 2.0) == 1.0) p.y += columnradius;
        pMod1(p.y, columnradius * 2.0);
        float result = -length(p) + columnradius;
        result = max(result, p.x);
        result = min(result, a);
        return -min(result, b);
    }
    return -m;
}

float fOpIntersectionColumns(float a, float b, float r, float n) {
    return fOpDifferenceColumns(a, -b, r, n);
}

float fOpUnionStairs(float a, float b, float r, float n) {
    float s = r / n;
    float u = b - r;
    return min(min(a, b), 0.5 * (u + a + abs((mod(u - a + s, 2.0 * s)) - s)));
}

float fOpIntersectionStairs(float a, float b, float r, float n) {
    return -fOpUnionStairs(-a, -b, r, n);
}

float fOpDifferenceStairs(float a, float b, float r, float n) {
    return -fOpUnionStairs(-a, b, r, n);
}

// iq's polynomial smooth minimum under hg_sdf's name.
float fOpUnionSoft(float a, float b, float r) {
    float e = max(r - abs(a - b), 0.0);
    return min(a, b) - e * e * 0.25 / r;
}

// A pipe of radius r where the surfaces of a and b meet.
float fOpPipe(float a, float b, float r) {
    return length(vec2(a, b)) - r;
}

// Engrave the surface of b into a, depth r.
float fOpEngrave(float a, float b, float r) {
    return max(a, (a + r - abs(b)) * sqrt(0.5));
}

// A groove of depth ra and width rb along b's surface into a.
float fOpGroove(float a, float b, float ra, float rb) {
    return max(a, min(a + ra, rb - abs(b)));
}

// A tongue of height ra and width rb along b's surface out of a.
float fOpTongue(float a, float b, float ra, float rb) {
    return min(a, max(a - ra, abs(b) - rb));
}
