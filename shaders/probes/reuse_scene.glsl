// reuse_scene.glsl — selftest's depth_reuse cases: in front of a far wall, poles far
// thinner than a pixel, a thin sheet turned 30 degrees whose edge passes between pixel
// centres, and from time 1 on a thin strip that appears between two samples.
#include "../lib/prelude.glsl"

Hit sceneObjects(vec3 p) {
    float wall = sdBox(p - vec3(0.0, 0.0, -2.1), vec3(20.0, 20.0, 0.1));
    vec3 q = p;
    q.x -= 0.13 * clamp(round(q.x / 0.13), -12.0, 12.0);
    float pole = max(length(q.xz) - 0.003, abs(p.y + 0.4) - 0.5);
    vec3 s = p - vec3(0.013, 0.55, 0.5);
    s.xz = mat2(0.8660254, -0.5, 0.5, 0.8660254) * s.xz;
    float sheet = sdBox(s - vec3(0.7, 0.0, 0.0), vec3(0.7, 0.25, 0.0015));
    float strip = iTime >= 1.0 ? sdBox(p - vec3(0.0, -0.15, 1.0), vec3(3.0, 0.004, 0.004)) : INF;
    return Hit(min(min(wall, pole), min(sheet, strip)), mat(vec3(0.9)));
}

int sceneLightCount() { return 1; }

Light sceneLight(int i) {
    return pointLight(vec3(3.0, 5.0, 4.0), vec3(1.0), 1.0);
}

#include "../lib/main.glsl"
