// polyhedra.glsl — hg_sdf's generalized distance functions (GDF; Akleman and Chen): a convex
// polyhedron as the largest distance to its face planes, r its inradius. BOUND outside near
// edges and vertices (exact inside and over the faces).

// The face normals: 3 cube, 4 octahedron, 6 dodecahedron, 6 icosahedron (normalised).
vec3 gdfVector(int i) {
    if (i < 3) return vec3(equal(ivec3(i), ivec3(0, 1, 2)));
    if (i == 3) return vec3(0.57735027, 0.57735027, 0.57735027);
    if (i == 4) return vec3(-0.57735027, 0.57735027, 0.57735027);
    if (i == 5) return vec3(0.57735027, -0.57735027, 0.57735027);
    if (i == 6) return vec3(0.57735027, 0.57735027, -0.57735027);
    if (i == 7) return vec3(0.0, 0.35682209, 0.93417236);
    if (i == 8) return vec3(0.0, -0.35682209, 0.93417236);
    if (i == 9) return vec3(0.93417236, 0.0, 0.35682209);
    if (i == 10) return vec3(-0.93417236, 0.0, 0.35682209);
    if (i == 11) return vec3(0.35682209, 0.93417236, 0.0);
    if (i == 12) return vec3(-0.35682209, 0.93417236, 0.0);
    if (i == 13) return vec3(0.0, 0.85065081, 0.52573111);
    if (i == 14) return vec3(0.0, -0.85065081, 0.52573111);
    if (i == 15) return vec3(0.52573111, 0.0, 0.85065081);
    if (i == 16) return vec3(-0.52573111, 0.0, 0.85065081);
    if (i == 17) return vec3(0.85065081, 0.52573111, 0.0);
    return vec3(-0.85065081, 0.52573111, 0.0);
}

float fGDF(vec3 p, float r, int begin, int end) {
    float d = 0.0;
    for (int i = begin; i <= end; ++i) d = max(d, abs(dot(p, gdfVector(i))));
    return d - r;
}

float fOctahedron(vec3 p, float r) { return fGDF(p, r, 3, 6); }
float fDodecahedron(vec3 p, float r) { return fGDF(p, r, 13, 18); }
float fIcosahedron(vec3 p, float r) { return fGDF(p, r, 3, 12); }
float fTruncatedOctahedron(vec3 p, float r) { return fGDF(p, r, 0, 6); }
float fTruncatedIcosahedron(vec3 p, float r) { return fGDF(p, r, 3, 18); }
