varying vec2 turned;

void main() {
    vv_vertShaderInit();
    vec2 p = vv_FragNormCoord - 0.5;
    float a = 6.2831853 * turn;
    turned = mat2(cos(a), sin(a), -sin(a), cos(a)) * p * 1.3 + 0.5;
}
