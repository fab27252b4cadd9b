// fractal.glsl — thesis scene "Fraktál" (4.6.1, Obr. 15): a Menger sponge repeated
// infinitely in all directions, lit by one light, fading into fog.
#include "../lib/prelude.glsl"

uniform int uMengerIterations = 4;   // @slider(0, 7)
uniform float uPeriod = 3.0;         // @slider(2, 8)
uniform vec3 uSpongeColor = vec3(0.85, 0.62, 0.38); // @color

#define SCENE_BACKGROUND
vec3 sceneBackground(vec3 rd) {
    return vec3(0.06, 0.07, 0.1) + 0.05 * rd.y;
}

Hit sceneObjects(vec3 p) {
    vec3 q = opRepetition(p, vec3(uPeriod));
#ifdef MARCH_BOUNDING
    // Bounding box of the sponge in its cell: skip the iterations far from it.
    float bound = sdBox(q, vec3(1.0));
    if (outsideBound(bound, 0.2)) return Hit(bound, mat(uSpongeColor));
#endif
    float d = sdMenger(q, uMengerIterations);
    vec3 tint = mix(uSpongeColor, vec3(0.9), 0.5 + 0.5 * sin(dot(round(p / uPeriod), vec3(1.7, 2.3, 3.1))));
    return Hit(d, mat(tint));
}

int sceneLightCount() { return 1; }

Light sceneLight(int i) {
    return pointLight(uCamPos + uCamRot * vec3(0.6, 0.8, 0.0), vec3(1.0, 0.95, 0.85), 1.3);
}

#include "../lib/main.glsl"
