varying vec2 warped;

void main() {
    isf_vertShaderInit();
    warped = (isf_FragNormCoord * 2.0 - 1.0) * vec2(1.0 + swirl, 1.0 - swirl) + vec2(swirl * 0.3, 0.0);
}
