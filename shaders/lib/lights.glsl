// lights.glsl — light types a scene returns from sceneLight(i); shading is in lighting.glsl.

struct Light {
    int kind;          // 0 point, 1 directional, 2 spot
    vec3 pos;
    vec3 dir;          // direction the light travels (directional, spot)
    vec3 color;
    float intensity;
    float cosInner;    // spot cone
    float cosOuter;
};

Light pointLight(vec3 pos, vec3 color, float intensity) {
    return Light(0, pos, vec3(0.0, -1.0, 0.0), color, intensity, 1.0, 1.0);
}

Light dirLight(vec3 dir, vec3 color, float intensity) {
    return Light(1, vec3(0.0), normalize(dir), color, intensity, 1.0, 1.0);
}

// Spot light: full inside `inner`, none outside `outer` (half angles in radians).
Light spotLight(vec3 pos, vec3 dir, vec3 color, float intensity, float inner, float outer) {
    return Light(2, pos, normalize(dir), color, intensity, cos(inner), cos(outer));
}

// What a pixel shows; scenes may change it per pixel (split-screen figures).
struct ShadeOptions {
    bool ambient;
    bool diffuse;
    bool specular;
    bool ao;
    int shadows;   // 0 none, 1 hard, 2 soft
};

ShadeOptions defaultOptions() {
    ShadeOptions o = ShadeOptions(true, true, true, false, 0);
#ifdef FX_AO
    o.ao = true;
#endif
#if defined(FX_SOFT_SHADOWS)
    o.shadows = 2;
#elif defined(FX_SHADOWS)
    o.shadows = 1;
#endif
    return o;
}
