// A colour that is NaN or infinite in some channels, mixed on: the browser draws into an
// 8-bit canvas and marchlab reads a float target back; both must write NaN as 0 and
// +Inf as 1 in each channel alone, leaving the others as they are.
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec2 p = fragCoord / iResolution.xy;
    float z = p.x - p.x;
    float nan = z / z;
    vec3 c = mix(vec3(0.2, 0.5, 0.8), vec3(1.0, 0.9, 0.1), p.x);
    c.g = p.y < 0.5 ? mix(c.g, nan, 0.5) : c.g;
    c.b = p.x < 0.5 ? c.b / z : c.b;
    fragColor = vec4(c, 1.0);
}
