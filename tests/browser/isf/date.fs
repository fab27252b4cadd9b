/*{
    "DESCRIPTION": "ISF's DATE as its reference renderer writes it: the month counted from 1 and whole seconds since midnight (Shadertoy's iDate counts months from 0 and keeps the seconds' fraction). Both hosts hold the date at 2026-12-24 13:14:15.750 UTC in the tests.",
    "ISFVSN": "2",
    "INPUTS": []
}*/

void main() {
    vec2 uv = isf_FragNormCoord;
    // Bands: the month (12 of 12 here, 11 if counted from 0), the day, the seconds within
    // the minute, and the fraction of the second (0 here, 0.75 with it kept).
    float v;
    if (uv.y < 0.25) v = DATE.y / 12.0;
    else if (uv.y < 0.5) v = DATE.z / 31.0;
    else if (uv.y < 0.75) v = mod(DATE.w, 60.0) / 60.0;
    else v = fract(DATE.w);
    gl_FragColor = vec4(v, uv.x, DATE.x - 2026.0, 1.0);
}
