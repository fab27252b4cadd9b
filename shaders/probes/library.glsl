// library.glsl — probe: one function of the library table (src/library) at host-chosen
// points. The selftest passes the row's probe body as LIBRARY_CALL (the body of
// libraryFunction), so every row is probed by the same file and a new function needs no
// probe code of its own.
#include "../lib/prelude.glsl"
#include "harness.glsl"

#ifndef LIBRARY_CALL
#error LIBRARY_CALL is not defined: run this probe through marchlab selftest (a row of the library table)
#endif

float libraryFunction(vec3 p) { LIBRARY_CALL }

void main() {
    vec3 p = probeIn0().xyz;
    float d = libraryFunction(p);
    probeWrite(vec4(d, flag(isnan(d) || isinf(d)), 0.0, 0.0), vec4(0.0), vec4(0.0), vec4(0.0));
}
