// transforms.glsl — space transforms applied to the point before an SDF (thesis 3.1.6,
// 4.2.5), angles in radians. Distance-preserving: translate, rotate, symmetry, repetition.
// Uniform scale needs the distance multiplied back (opScaled). Bend, twist and non-uniform
// scale break the Lipschitz bound: divide the shape's distance by twistLipschitz /
// bendLipschitz (or use opScaledNonUniform) so the field stays a bound everywhere the
// marcher, shadows and AO sample it (set uLipschitzFix = false to see the overshoot). iq's
// names (opSymX, opRepetition, opTwist, opCheapBend, opTx) do what his page does.

uniform bool uLipschitzFix = true;

vec3 translate(vec3 p, vec3 t) { return p - t; }

// Rotate p by `angle` radians about unit `axis` (Rodrigues, as the thesis's rot3D).
vec3 rotate(vec3 p, vec3 axis, float angle) {
    return mix(dot(axis, p) * axis, p, cos(angle)) + cross(axis, p) * sin(angle);
}

// Rotate p by `angle` radians about y.
vec3 rotateY(vec3 p, float angle) {
    float c = cos(angle), s = sin(angle);
    return vec3(c * p.x + s * p.z, p.y, -s * p.x + c * p.z);
}

// iq's opTx: the point in the frame of transform t (a rigid motion keeps distances).
vec3 opTx(vec3 p, mat4 t) { return (inverse(t) * vec4(p, 1.0)).xyz; }

// Uniform scale: evaluate sd(p / s) and multiply the distance by s.
vec3 scaleUniform(vec3 p, float s) { return p / s; }
float opScaled(float d, float s) { return d * s; }

// Non-uniform scale (BOUND): d(p / s) * min(s) never overestimates.
vec3 scaleNonUniform(vec3 p, vec3 s) { return p / s; }
float opScaledNonUniform(float d, vec3 s) { return d * min(s.x, min(s.y, s.z)); }

// Mirror symmetry across the planes whose mask component is 1.
vec3 symmetry(vec3 p, vec3 mask) { return mix(p, abs(p), mask); }

// iq's symmetry: mirrored in x, and in x and z.
vec3 opSymX(vec3 p) { return vec3(abs(p.x), p.y, p.z); }
vec3 opSymXZ(vec3 p) { return vec3(abs(p.x), p.y, abs(p.z)); }

// Infinite repetition with period s (thesis Výpis 22; iq's opRepetition; hg_sdf's pMod3 in
// domain.glsl also returns the cell).
vec3 opRepetition(vec3 p, vec3 s) { return p - s * round(p / s); }

// Limited repetition (iq): period s, copies at -l..l cells.
vec3 opLimitedRepetition(vec3 p, float s, vec3 l) { return p - s * clamp(round(p / s), -l, l); }

// Spectral norm of a unit shear by a: the Lipschitz factor of twist and bend.
float shearLipschitz(float a) { return 0.5 * (abs(a) + sqrt(a * a + 4.0)); }

// Twist about y by k radians per unit of y (the point stays in xyz order; iq's opTwist
// below returns (xz twisted, y)).
vec3 twist(vec3 p, float k) {
    float c = cos(k * p.y), s = sin(k * p.y);
    return vec3(c * p.x - s * p.z, p.y, s * p.x + c * p.z);
}

// iq's opTwist, as on his page.
vec3 opTwist(vec3 p, float k) {
    float c = cos(k * p.y), s = sin(k * p.y);
    mat2 m = mat2(c, -s, s, c);
    return vec3(m * p.xz, p.y);
}

// Local Lipschitz factor of twist at p (the shear grows with the radius |p.xz|): divide the
// twisted shape's distance by it. 1 when uLipschitzFix is off.
float twistLipschitz(vec3 p, float k) {
    return uLipschitzFix ? shearLipschitz(k * length(p.xz)) : 1.0;
}

// iq's opCheapBend: bend in the xy plane by k radians per unit of x (rotation by k x about z).
vec3 opCheapBend(vec3 p, float k) {
    float c = cos(k * p.x), s = sin(k * p.x);
    vec2 q = mat2(c, -s, s, c) * p.xy;
    return vec3(q, p.z);
}

// Local Lipschitz factor of opCheapBend at p: Jacobian R * [[1 - k y, 0], [k x, 1]], norm at
// most shear(k |p.xy|) + |k y|. Divide the bent shape's distance by it; 1 when the fix is off.
float bendLipschitz(vec3 p, float k) {
    return uLipschitzFix ? shearLipschitz(k * length(p.xy)) + abs(k * p.y) : 1.0;
}

// Both d / lipschitz and the distance to a sphere enclosing the shape are lower bounds, so
// their max is one too: far from a bent or twisted shape the local factor grows with the
// radius and d / L alone would crawl (and fake soft-shadow penumbrae). Bend and twist keep
// the shape inside the sphere of radius r that encloses the unbent shape.
float opLipschitzBounded(float d, float lipschitzFactor, vec3 q, float r) {
    return max(d / lipschitzFactor, length(q) - r);
}
