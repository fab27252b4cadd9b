// The temporal resolve's passes (temporal/mod.rs compiles one program per MODE_*).
// MODE_ANALYSIS, at the scene's low resolution: per scene sample its 3x3 YCoCg box
// (variance clipped: Salvi 2016), its motion (the sample's world point from its depth,
// projected into the previous camera; Karis 2014) and whether the surface there was seen
// last frame (disocclusion: the previous frame's depth nearest that point, seen from here,
// leaves this neighbourhood's disparity range). MODE_RESOLVE, per history pixel: the
// history fetched along its block's motion, clipped to the box (Playdead's INSIDE TAA 2016)
// and trusted less the further outside it was; the one low-resolution sample whose
// jittered position falls in this pixel is blended in with weight 1 / (n + 1), n the
// history's samples; pixels without a history show the upsampled frame. All per-pixel
// geometry is in the low-resolution pass: on llvmpipe the full-resolution pass's ALU is
// what costs (the one-pass design with per-pixel reprojection took 26 ms at 1024x700).

uniform sampler2D uCurColor;   // low resolution, gamma-encoded colour
uniform sampler2D uCurDepth;   // low resolution stats: z = distance to the hit, -1 a miss
uniform sampler2D uPrevDepth;  // MODE_ANALYSIS: last frame's low-resolution depth
uniform sampler2D uHistColor;  // history: rgb colour, a = its samples
uniform sampler2D uAccum;      // MODE_BLEND: refinement's mean
uniform float uRefined;        // MODE_BLEND: samples in it
uniform sampler2D uNbLo;       // MODE_RESOLVE: the analysis: box minimum, motion x
uniform sampler2D uNbHi;       // and box maximum, motion y (1e9: no history)
uniform vec2 uOut;             // the history's size (MODE_BLEND, MODE_WEIGHT: the output's)
uniform vec2 uLow;             // low-resolution size
uniform vec2 uPrevLow;         // last frame's low-resolution size
uniform vec2 uJitter;          // this frame's sample offset, low-resolution pixels
uniform vec2 uPrevJitter;      // and last frame's
uniform vec3 uCamPos;
uniform mat3 uCamRot;
uniform float uCamTan;
uniform vec3 uPrevPos;
uniform mat3 uPrevRot;
uniform float uPrevTan;
uniform float uMaxSamples;     // the history's weight stops growing here
uniform int uReset;            // 1: no usable history
uniform int uFill;             // MODE_RESOLVE: 1: mark pixels for the fill (fill.rs)
uniform sampler2D uPrevMarks;  // MODE_RESOLVE: last frame's marks (0.5: filled, topping up)
uniform float uFillTarget;     // MODE_RESOLVE: a filled pixel is topped up below these samples
uniform sampler2D uMarks;      // MODE_MERGE: the resolve's marks (1: new, 0.5: topping up)
uniform float uFillSamples;    // MODE_MERGE: how many the fill drew (1..FILL_SAMPLES)
uniform sampler2D uFill0;      // MODE_MERGE: the fill's scene samples
uniform sampler2D uFill1;
uniform sampler2D uFill2;
uniform sampler2D uFill3;

layout(location = 0) out vec4 out0;
layout(location = 1) out vec4 out1;
layout(location = 2) out vec4 out2;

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

bool inside(vec2 p, vec2 size) {
    return all(greaterThanEqual(p, vec2(0.0))) && all(lessThan(p, size));
}

vec3 toYCoCg(vec3 c) {
    return vec3(0.25 * c.r + 0.5 * c.g + 0.25 * c.b, 0.5 * c.r - 0.5 * c.b, -0.25 * c.r + 0.5 * c.g - 0.25 * c.b);
}

vec3 fromYCoCg(vec3 c) {
    return vec3(c.x + c.y - c.z, c.x + c.z, c.x - c.y - c.z);
}

// Clip c towards the box centre until it is inside [lo, hi] widened (Playdead's clip, not a
// clamp: the colour keeps its hue); `outside` is how many half-widths out it was (<= 1:
// inside). Nine samples 1/scale apart miss detail the pixel's history holds (its own
// samples): the box is widened to twice its half-width plus 0.02, which keeps that detail
// (still: 28 -> 32 dB in tests/temporal.rs) while a moved object's colour stays far outside.
vec3 clipToBox(vec3 c, vec3 lo, vec3 hi, out float outside) {
    vec3 centre = 0.5 * (hi + lo);
    vec3 half_ = (hi - lo) + 0.02;
    vec3 v = c - centre;
    vec3 a = abs(v / half_);
    outside = max(a.x, max(a.y, a.z));
    return outside > 1.0 ? centre + v / outside : c;
}


// Catmull-Rom from five bilinear taps (the four corner taps dropped, weights renormalised).
vec4 catmullRom(sampler2D tex, vec2 at, vec2 size) {
    vec2 p1 = floor(at - 0.5) + 0.5;
    vec2 f = at - p1;
    vec2 w0 = f * (-0.5 + f * (1.0 - 0.5 * f));
    vec2 w1 = 1.0 + f * f * (-2.5 + 1.5 * f);
    vec2 w2 = f * (0.5 + f * (2.0 - 1.5 * f));
    vec2 w3 = f * f * (-0.5 + 0.5 * f);
    vec2 w12 = w1 + w2;
    vec2 p0 = (p1 - 1.0) / size;
    vec2 p3 = (p1 + 2.0) / size;
    vec2 p12 = (p1 + w2 / w12) / size;
    vec4 r = texture(tex, vec2(p12.x, p0.y)) * (w12.x * w0.y)
           + texture(tex, vec2(p0.x, p12.y)) * (w0.x * w12.y)
           + texture(tex, p12) * (w12.x * w12.y)
           + texture(tex, vec2(p3.x, p12.y)) * (w3.x * w12.y)
           + texture(tex, vec2(p12.x, p3.y)) * (w12.x * w3.y);
    float w = w12.x * w0.y + w0.x * w12.y + w12.x * w12.y + w3.x * w12.y + w12.x * w3.y;
    return max(r / w, vec4(0.0));
}

float disparity(float depth) {
    return depth > 0.0 ? 1.0 / depth : 0.0;
}

#if defined(MODE_BLEND)
// Refinement's mean and the history (bilinear: it may be smaller), each weighted by its
// samples; uOut is the output's size here.
void main() {
    vec4 h = texture(uHistColor, gl_FragCoord.xy / uOut);
    vec3 a = texelFetch(uAccum, ivec2(gl_FragCoord.xy), 0).rgb;
    out0 = vec4((h.a * h.rgb + uRefined * a) / (h.a + uRefined), 1.0);
}
#elif defined(MODE_WEIGHT)
// The history's weight (its samples over the cap), dark blue (none) to yellow; uOut is the
// output's size here.
void main() {
    float w = texture(uHistColor, gl_FragCoord.xy / uOut).a / uMaxSamples;
    out0 = vec4(w, w * w, 0.25 + 0.5 * (1.0 - w), 1.0);
}
#elif defined(MODE_MERGE)
// The mean of the fill's samples where the resolve marked (fill.rs): a pixel new to the
// history (mark 1) takes it as its history, one topping up (0.5) adds it to its history by
// sample count. The history read is the texel this fragment writes (llvmpipe writes its
// tiles back after the draw's fragments have run). out1: the pixel was filled (it is topped
// up until it holds uFillTarget samples); out2 what is shown.
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    float mark = texelFetch(uMarks, p, 0).r;
    if (mark < 0.25) discard;
#if FILL_SAMPLES != 4
#error "fill.rs FILL_SAMPLES must match the samplers here"
#endif
    // Fewer samples than targets: the spare samplers repeat the last one drawn.
    vec3 c = vec3(0.0);
    c += texelFetch(uFill0, p, 0).rgb;
    c += uFillSamples > 1.0 ? texelFetch(uFill1, p, 0).rgb : vec3(0.0);
    c += uFillSamples > 2.0 ? texelFetch(uFill2, p, 0).rgb : vec3(0.0);
    c += uFillSamples > 3.0 ? texelFetch(uFill3, p, 0).rgb : vec3(0.0);
    c /= uFillSamples;
    vec4 h = texelFetch(uHistColor, p, 0);
    float n = mark > 0.75 ? 0.0 : h.a;
    vec3 merged = (n * h.rgb + uFillSamples * c) / (n + uFillSamples);
    out0 = vec4(merged, min(n + uFillSamples, uMaxSamples));
    out1 = vec4(0.5);
    out2 = vec4(merged, 1.0);
}
#elif defined(MODE_ANALYSIS)
// The disparity (1 / depth; a miss is 0: far surfaces and the sky count alike, as the
// horizon flickers between them) of the surface last frame saw nearest `prev` (output
// pixels), as seen from this frame's camera.
float previousDisparity(vec2 prev) {
    vec2 at = prev * uPrevLow / uOut - uPrevJitter;
    ivec2 j = clamp(ivec2(floor(at)), ivec2(0), ivec2(uPrevLow) - 1);
    float th = texelFetch(uPrevDepth, j, 0).x;
    if (th <= 0.0) return 0.0;
    vec2 sj = (vec2(j) + 0.5 + uPrevJitter) * uOut / uPrevLow;
    vec3 ph = uPrevPos + rayDir(sj, uOut, uPrevRot, uPrevTan) * th;
    return 1.0 / length(ph - uCamPos);
}

void main() {
    ivec2 k = ivec2(gl_FragCoord.xy);
    ivec2 lowSize = ivec2(uLow);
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
            float d = disparity(texelFetch(uCurDepth, q, 0).z);
            dLo = min(dLo, d);
            dHi = max(dHi, d);
        }
    }
    // Variance clipping: the box is also no wider than the mean +- 2 sigma, so a colour
    // only a corner of the neighbourhood shows (an object that moved on) is clipped sooner.
    vec3 mean = m1 / 9.0;
    vec3 sigma = sqrt(max(m2 / 9.0 - mean * mean, 0.0));
    float t = texelFetch(uCurDepth, k, 0).z;
    // The sample's position in output pixels, its world point (a miss: a direction, the
    // sky moves with the view only) and where last frame's camera saw it.
    vec2 s = (vec2(k) + 0.5 + uJitter) * uOut / uLow;
    vec3 rd = rayDir(s, uOut, uCamRot, uCamTan);
    vec3 p = uCamPos + rd * (t > 0.0 ? t : 1e6);
    vec2 prev = project(p, uPrevPos, uPrevRot, uPrevTan, uOut);
    bool valid = uReset == 0 && inside(prev, uOut);
    if (valid) {
        float dh = previousDisparity(prev);
        valid = dh >= dLo * 0.95 - 0.01 && dh <= dHi * 1.05 + 0.01;
    }
    vec2 motion = valid ? prev - s : vec2(1e9);
    out0 = vec4(max(lo, mean - 2.0 * sigma), motion.x);
    out1 = vec4(min(hi, mean + 2.0 * sigma), motion.y);
    out2 = vec4(t, 0.0, 0.0, 1.0);
}
#else
// MODE_RESOLVE, per history pixel: out0 the new history, out1 whether the disocclusion
// fill should draw it, out2 what is shown (when the history has the output's size; else it
// is upscaled).
void main() {
    vec2 fc = gl_FragCoord.xy;
    // The low-resolution sample whose block holds this pixel: texel k holds the scene at
    // low-resolution position k + 0.5 + jitter.
    vec2 lowPos = fc * uLow / uOut;
    ivec2 k = clamp(ivec2(floor(lowPos)), ivec2(0), ivec2(uLow) - 1);
    vec4 a = texelFetch(uNbLo, k, 0);
    vec4 b = texelFetch(uNbHi, k, 0);
    vec2 prev = fc + vec2(a.w, b.w);
    bool valid = a.w < 1e8 && inside(prev, uOut);
    // Catmull-Rom: a bilinear history blurs a little more each frame it is carried (0.8 dB
    // less while moving in tests/temporal.rs).
    vec4 hist = catmullRom(uHistColor, prev, uOut);
    float outside;
    vec3 h = fromYCoCg(clipToBox(toYCoCg(hist.rgb), a.xyz, b.xyz, outside));
    // The further outside the box the history was, the less it is trusted: at twice the
    // box's half-width (an object that moved on) it is gone, so it cannot ghost in pixels
    // whose own sample comes only every (1 / scale)^2 frames.
    float n = valid ? min(hist.a, uMaxSamples) * clamp(2.0 - outside, 0.0, 1.0) : 0.0;
    vec2 samplePos = (vec2(k) + 0.5 + uJitter) * uOut / uLow;
    bool own = all(equal(floor(samplePos), floor(fc)));
    // The own sample exactly (its texel's centre), else the upsampled frame.
    vec2 uv = own ? (vec2(k) + 0.5) / uLow : (lowPos - uJitter) / uLow;
    vec3 current = texture(uCurColor, uv).rgb;
    vec3 color = own ? mix(h, current, 1.0 / (n + 1.0)) : (n > 0.0 ? h : current);
    float samples = own ? min(n + 1.0, uMaxSamples) : n;
    out0 = vec4(color, samples);
    // New to the history: disoccluded, entering at the edge, or its history rejected (an
    // object moved on). Pixels without one since a reset wait for their own samples: a
    // fill of the whole history would cost (1 / scale)^2 / 4 frames at once. A pixel the
    // fill drew is topped up while it holds fewer than uFillTarget samples: the background
    // around it has had many more.
    bool fresh = !own && uReset == 0 && (!valid || (hist.a >= 0.5 && n < 0.5));
    bool filled = valid && texelFetch(uPrevMarks, ivec2(prev), 0).r > 0.25;
    bool topUp = !fresh && uReset == 0 && filled && samples >= 0.5 && samples < uFillTarget;
    out1 = vec4(uFill == 1 ? (fresh ? 1.0 : (topUp ? 0.5 : 0.0)) : 0.0);
    out2 = vec4(color, 1.0);
}
#endif
