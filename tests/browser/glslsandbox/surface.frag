// The sandbox's own coordinates: surfacePosition (a varying over the surface, aspect by 1)
// and surfaceSize, rings around the surface's centre.
#ifdef GL_ES
precision mediump float;
#endif

uniform float time;
uniform vec2 surfaceSize;
varying vec2 surfacePosition;

void main(void) {
    float r = length(surfacePosition);
    float rings = 0.5 + 0.5 * cos(40.0 * r - time * 3.0);
    vec2 edge = abs(surfacePosition) / (0.5 * surfaceSize);
    gl_FragColor = vec4(rings, edge.x, edge.y, 1.0);
}
