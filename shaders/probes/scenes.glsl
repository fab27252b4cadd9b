// scenes.glsl — probe scenes (uScene picks one; PROBE_PLANE adds the ground plane y = 0).
uniform int uScene;
uniform vec4 uSphere = vec4(0.0, 0.0, 0.0, 1.0);
uniform float uTwistK = 1.5;
uniform float uBendK = 0.5;
uniform float uPlateHalf = 0.005;

#ifdef PROBE_BOUND
#define SCENE_BOUND uSphere   // the bound is the probe sphere itself: as tight as it gets
#endif

#ifdef PROBE_PLANE
#define SCENE_PLANE_Y 0.0
Material scenePlaneMaterial(vec3 p) { return mat(vec3(0.5)); }
#endif

Hit sceneObjects(vec3 p) {
    Material m = mat(vec3(0.8));
    if (uScene == 0) return Hit(sdSphere(p - uSphere.xyz, uSphere.w), matGlass(vec3(1.0), 1.0, 1.5));
    if (uScene == 1) return Hit(opLipschitzBounded(sdBox(twist(p, uTwistK), vec3(0.5, 2.0, 0.5)), twistLipschitz(p, uTwistK), p, 2.13), m);
    if (uScene == 2) return Hit(opLipschitzBounded(sdBox(opCheapBend(p, uBendK), vec3(2.0, 0.1, 0.5)), bendLipschitz(p, uBendK), p, 2.07), m);
    if (uScene == 3) return Hit(sdBox(p - vec3(0.0, 0.0, -5.0), vec3(2.0, 2.0, uPlateHalf)), m);
    if (uScene == 4) return Hit(sdBox(p, vec3(1.0)), m);
    if (uScene == 5) return Hit(min(p.x, min(p.y, p.z)), m);
    if (uScene == 6) return Hit(sdMenger(opRepetition(p, vec3(3.0)), 8), m);
    if (uScene == 7) return Hit(sdCone(p, normalize(vec2(0.5, 1.0)), 1.0), m);
    if (uScene == 8) return Hit(sdOctahedron(p, 1.0), m);
    if (uScene == 10) return Hit(sdSphere(p - uSphere.xyz, uSphere.w), matMirror(vec3(1.0), 1.0));
    if (uScene == 11) {
        // Features thinner than a pixel at these distances: poles 0.006 wide every 0.2,
        // a bead on each, and a slab 0.004 thick above them.
        vec3 q = p - vec3(0.0, 0.0, -3.0);
        q.x -= 0.2 * clamp(round(q.x / 0.2), -5.0, 5.0);
        float pole = max(length(q.xz) - 0.003, abs(p.y) - 1.0);
        float bead = length(q - vec3(0.0, -0.5, 0.3)) - 0.004;
        float slab = sdBox(p - vec3(0.0, 1.3, -4.0), vec3(1.5, 0.002, 1.0));
        return Hit(min(pole, min(bead, slab)), m);
    }
    if (uScene == 9) return Hit(opLipschitzBounded(sdBox(opCheapBend(p, uBendK), vec3(1.0, 0.8, 0.3)), bendLipschitz(p, uBendK), p, 1.5), m);
    return Hit(1e9, m);
}

int sceneLightCount() { return 1; }
Light sceneLight(int i) { return pointLight(vec3(3.0, 5.0, 4.0), vec3(1.0), 1.0); }
