// inspect.glsl — the ray inspector's recorder (main.glsl INSPECT_PASS). Every fragment of
// the inspector's target runs render() for the one inspected pixel; the marcher, the shadow
// rays, the AO samples and the normal taps report each ray they trace and each step to the
// hooks below, and a fragment keeps the one record its cell asks for: column c of row r is
// ray r's header (c < TRACE_HEADER) or its step c - TRACE_HEADER. So every recorded value is
// the driver's own arithmetic in the scene's own program. Without INSPECT_PASS the hooks
// compile to nothing.
//
// Header, three cells (colour, stats):
//   0: (kind, index, stop, steps)             (origin xyz, start t)
//   1: (direction xyz, end t)                 (result, evaluations at begin, rays in all,
//                                              1 when cell 2 holds a material the shading read)
//   2: (material colour rgb, reflectivity)    (refractivity, ior, specular, shininess)
// Step cell: (1, evaluations so far, extra, 0)  (t, d, omega or penumbra, step length)
// kind: TRACE_PRIMARY, TRACE_BOUNCE (reflected or leaving a refraction), TRACE_FRESNEL,
// TRACE_INSIDE (a refractive object), TRACE_SHADOW (index: light), TRACE_AO, TRACE_NORMAL.
// stop: STOP_HIT, STOP_FAR (far plane or bound), STOP_STEP_LIMIT, STOP_STALL, STOP_PLANE
// (analytic), STOP_OCCLUDED, STOP_REACHED_LIGHT (or the shadow range), STOP_NOT_NEEDED (bound
// or no caster), STOP_LIGHT_BEHIND, STOP_DONE (AO, normal). The host defines these numbers
// and TRACE_HEADER (marchlab_scene::codes), and reads the records back with the same table.

#ifdef INSPECT_PASS
int gTraceRay = -1;      // the ray being traced (its row)
int gTraceStep = 0;      // its steps so far
int gTraceKind = TRACE_PRIMARY;   // what render() traces next
int gWantRay = 0;        // this fragment's row
int gWantCell = 0;       // and column
vec4 gCellColor = vec4(0.0);
vec4 gCellStats = vec4(0.0);

void traceBegin(int kind, int index, vec3 ro, vec3 rd, float t0) {
    gTraceRay++;
    gTraceStep = 0;
    if (gTraceRay != gWantRay) return;
    if (gWantCell == 0) {
        gCellColor = vec4(float(kind), float(index), 0.0, 0.0);
        gCellStats = vec4(ro, t0);
    } else if (gWantCell == 1) {
        gCellColor = vec4(rd, t0);
        gCellStats = vec4(0.0, float(gEvals), 0.0, 0.0);
    } else if (gWantCell == 2) {
        // x: the steps a start from depth_reuse resumes (-1: the march starts afresh); a
        // normal ray's material overwrites the cell later (traceMaterial).
        gCellColor = vec4(0.0);
        gCellStats = vec4(gStartFrom == 1 ? float(gStartStep) : -1.0, 0.0, 0.0, 0.0);
    }
}

void traceStep(float t, float d, float extra, float step) {
    if (gTraceRay == gWantRay && gWantCell == TRACE_HEADER + gTraceStep) {
        gCellColor = vec4(1.0, float(gEvals), extra, 0.0);
        gCellStats = vec4(t, d, extra, step);
    }
    gTraceStep++;
}

void traceEnd(int stop, float endT, float result) {
    if (gTraceRay != gWantRay) return;
    if (gWantCell == 0) {
        gCellColor.zw = vec2(float(stop), float(gTraceStep));
    } else if (gWantCell == 1) {
        gCellColor.w = endT;
        gCellStats.x = result;
    }
}

// The current ray's direction, set after the fact (the normal its taps give).
void traceDirection(vec3 d) {
    if (gTraceRay == gWantRay && gWantCell == 1) gCellColor.xyz = d;
}

// The material of the surface whose normal ray was traced last.
void traceMaterial(Material m) {
    if (gTraceRay == gWantRay && gWantCell == 1) gCellStats.w = 1.0;
    if (gTraceRay == gWantRay && gWantCell == 2) {
        gCellColor = vec4(m.color, m.reflectivity);
        gCellStats = vec4(m.refractivity, m.ior, m.specular, m.shininess);
    }
}

// After render(): every header also says how many rays there were.
void traceFinish() {
    if (gWantCell == 1) gCellStats.z = float(gTraceRay + 1);
}
#endif
