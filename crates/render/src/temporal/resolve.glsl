#version 330 core
// The temporal resolve (temporal/mod.rs): one full-resolution history kept across frames,
// fed by each low-resolution jittered frame. Per output pixel: reproject the history through
// the previous and current camera using this frame's depth, reject it where the surface
// there is another (disocclusion), clip it to the current neighbourhood's YCoCg box (Karis
// 2014; Playdead's INSIDE TAA 2016; variance clipping, Salvi 2016), then blend in the one low-resolution sample whose
// jittered position falls in this pixel with weight 1 / (n + 1), n the history's samples.
// Pixels no sample reached keep the clipped history, or the upsampled frame without one.

uniform sampler2D uCurColor;   // low resolution, gamma-encoded colour
uniform sampler2D uCurDepth;   // low resolution stats: z = distance to the hit, -1 a miss
uniform sampler2D uHistColor;  // previous history's colour
uniform sampler2D uHistDepth;  // previous history: x = depth (-1 a miss), y = its samples
uniform sampler2D uAccum;      // uMode 1: refinement's mean
uniform float uRefined;        // uMode 1: samples in it
uniform vec2 uHist;            // uMode 1: the history's size
uniform int uMode;             // 0 resolve, 1 blend refinement, 2 weight view, 3 neighbourhood
uniform sampler2D uNbLo;       // low resolution, per pixel: its 3x3 YCoCg minimum, disparity min
uniform sampler2D uNbHi;       // and maximum (uMode 3 writes them)
uniform vec2 uOut;             // the history's size (uMode 1: the output's)
uniform vec2 uLow;             // low-resolution size
uniform vec2 uJitter;          // this frame's sample offset, low-resolution pixels
uniform vec3 uCamPos;
uniform mat3 uCamRot;
uniform float uCamTan;
uniform vec3 uPrevPos;
uniform mat3 uPrevRot;
uniform float uPrevTan;
uniform float uMaxSamples;     // the history's weight stops growing here
uniform int uReset;            // 1: no usable history


layout(location = 0) out vec4 oColor;
layout(location = 1) out vec4 oDepth;

vec3 rayDir(vec2 fc, vec2 res, mat3 rot, float tanHalf) {
    vec2 uv = (2.0 * fc - res) / res.y;
    return normalize(rot * vec3(uv * tanHalf, -1.0));
}

// Pixel coordinates of world point p in a camera, or (-1, -1) behind it.
vec2 project(vec3 p, vec3 pos, mat3 rot, float tanHalf, vec2 res) {
    vec3 v = transpose(rot) * (p - pos);
    if (v.z > -1e-6) return vec2(-1.0);
    vec2 uv = v.xy / (-v.z) / tanHalf;
    return (uv * res.y + res) * 0.5;
}

vec3 toYCoCg(vec3 c) {
    return vec3(0.25 * c.r + 0.5 * c.g + 0.25 * c.b, 0.5 * c.r - 0.5 * c.b, -0.25 * c.r + 0.5 * c.g - 0.25 * c.b);
}

vec3 fromYCoCg(vec3 c) {
    return vec3(c.x + c.y - c.z, c.x + c.z, c.x - c.y - c.z);
}

// Clip c towards the box centre until it is inside [lo, hi] (Playdead's clip, not a clamp:
// the colour keeps its hue).
vec3 clipToBox(vec3 c, vec3 lo, vec3 hi) {
    vec3 centre = 0.5 * (hi + lo);
    vec3 half_ = 0.5 * (hi - lo) + 1e-4;
    vec3 v = c - centre;
    vec3 a = abs(v / half_);
    float m = max(a.x, max(a.y, a.z));
    return m > 1.0 ? centre + v / m : c;
}

// uMode 1, at the output's resolution: refinement's mean and the history (uHist pixels,
// sampled bilinearly), each weighted by its samples.
void blendRefinement() {
    vec2 f = gl_FragCoord.xy / uOut;
    vec3 h = texture(uHistColor, f).rgb;
    float n = texelFetch(uHistDepth, ivec2(f * uHist), 0).y;
    vec3 a = texelFetch(uAccum, ivec2(gl_FragCoord.xy), 0).rgb;
    oColor = vec4((n * h + uRefined * a) / (n + uRefined), 1.0);
    oDepth = vec4(0.0);
}

// uMode 2: the history's weight (its samples over the cap), dark blue (none) to yellow.
void showWeight() {
    float w = texelFetch(uHistDepth, ivec2(gl_FragCoord.xy), 0).y / uMaxSamples;
    oColor = vec4(w, w * w, 0.25 + 0.5 * (1.0 - w), 1.0);
    oDepth = vec4(0.0);
}

// uMode 3, at low resolution: each pixel's 3x3 neighbourhood, once for the 64 (at 1/8)
// output pixels that read it: the YCoCg box and the range of disparity (1 / depth; a miss
// is 0, so far surfaces and the sky count alike: the horizon flickers between them).
void neighbourhood() {
    ivec2 k = ivec2(gl_FragCoord.xy);
    ivec2 lowSize = textureSize(uCurColor, 0);
    vec3 lo = vec3(1e9), hi = vec3(-1e9);
    vec3 m1 = vec3(0.0), m2 = vec3(0.0);
    float dLo = 1e30, dHi = -1.0;
    for (int dy = -1; dy <= 1; dy++) {
        for (int dx = -1; dx <= 1; dx++) {
            ivec2 q = clamp(k + ivec2(dx, dy), ivec2(0), lowSize - 1);
            vec3 c = toYCoCg(texelFetch(uCurColor, q, 0).rgb);
            lo = min(lo, c);
            hi = max(hi, c);
            m1 += c;
            m2 += c * c;
            float d = texelFetch(uCurDepth, q, 0).z;
            float disparity = d > 0.0 ? 1.0 / d : 0.0;
            dLo = min(dLo, disparity);
            dHi = max(dHi, disparity);
        }
    }
    // Variance clipping (Salvi 2016): the box is also no wider than the mean +- 2 sigma,
    // so a colour only a corner of the neighbourhood shows (an object that moved on) is
    // clipped away sooner.
    vec3 mean = m1 / 9.0;
    vec3 sigma = sqrt(max(m2 / 9.0 - mean * mean, 0.0));
    oColor = vec4(max(lo, mean - 2.0 * sigma), dLo);
    oDepth = vec4(min(hi, mean + 2.0 * sigma), dHi);
}

void main() {
    if (uMode == 3) {
        neighbourhood();
        return;
    }
    if (uMode == 1) {
        blendRefinement();
        return;
    }
    if (uMode == 2) {
        showWeight();
        return;
    }
    vec2 fc = gl_FragCoord.xy;
    ivec2 lowSize = ivec2(uLow);
    // The low-resolution pixel whose block holds this one, and where its texels' samples
    // were taken: texel k holds the scene at low-resolution position k + 0.5 + jitter.
    vec2 lowPos = fc * uLow / uOut;
    ivec2 k = clamp(ivec2(floor(lowPos)), ivec2(0), lowSize - 1);
    // Does sample k land in this pixel?
    vec2 samplePos = (vec2(k) + 0.5 + uJitter) * uOut / uLow;
    bool own = all(equal(ivec2(floor(samplePos)), ivec2(floor(fc))));
    vec4 nbLo = texelFetch(uNbLo, k, 0);
    vec4 nbHi = texelFetch(uNbHi, k, 0);
    vec3 lo = nbLo.xyz, hi = nbHi.xyz;
    float dLo = nbLo.w, dHi = nbHi.w;
    vec3 current = texelFetch(uCurColor, k, 0).rgb;
    vec3 upsampled = texture(uCurColor, (lowPos - uJitter) / uLow).rgb;
    // The depth of this pixel's block, for reprojection and for the history to compare
    // with next frame (the same kind of depth on both sides of the test).
    float t = texelFetch(uCurDepth, k, 0).z;
    bool miss = t <= 0.0;
    vec3 rd = rayDir(fc, uOut, uCamRot, uCamTan);
    // A miss reprojects as a direction (the sky moves with the view only).
    vec3 p = miss ? uCamPos + rd * 1e6 : uCamPos + rd * t;
    vec2 prev = project(p, uPrevPos, uPrevRot, uPrevTan, uOut);
    bool valid = uReset == 0 && all(greaterThanEqual(prev, vec2(0.0))) && all(lessThan(prev, uOut));
    vec4 hist = vec4(0.0);
    float histSamples = 0.0;
    if (valid) {
        // Catmull-Rom (9 taps folded into 5 bilinear ones would do; 16 direct taps here):
        // a bilinear history blurs a little more every frame it is carried.
        hist = texture(uHistColor, prev / uOut);
        vec2 hd = texelFetch(uHistDepth, ivec2(prev), 0).xy;
        float th = hd.x;
        histSamples = hd.y;
        float dh = 0.0;
        if (th > 0.0) {
            vec3 ph = uPrevPos + rayDir(floor(prev) + 0.5, uOut, uPrevRot, uPrevTan) * th;
            dh = 1.0 / length(ph - uCamPos);
        }
        valid = dh >= dLo * 0.95 - 0.01 && dh <= dHi * 1.05 + 0.01;
    }
    float n = valid ? min(histSamples, uMaxSamples) : 0.0;
    vec3 h = fromYCoCg(clipToBox(toYCoCg(hist.rgb), lo, hi));
    vec3 color;
    if (own) {
        color = n > 0.0 ? mix(h, current, 1.0 / (n + 1.0)) : current;
        n = min(n + 1.0, uMaxSamples);
    } else if (n > 0.0) {
        color = h;
    } else {
        color = upsampled;
    }
    float depthOut = miss ? -1.0 : t;
    oColor = vec4(color, 1.0);
    oDepth = vec4(depthOut, n, 0.0, 1.0);
}
