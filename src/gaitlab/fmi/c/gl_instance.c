/* See gl_instance.h. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "gl_instance.h"

void gl_log(gl_instance *inst, int status, const char *category, const char *fmt, ...)
{
    char text[512];
    va_list ap;
    if (!inst || !inst->emit) return;
    if (status == GL_S_OK && !inst->logging_on) return;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    inst->emit(inst, status, category, text);
}

const char *gl_phase_name(gl_phase ph)
{
    switch (ph) {
    case GL_PH_INSTANTIATED: return "Instantiated";
    case GL_PH_INIT: return "InitializationMode";
    case GL_PH_EVENT: return "EventMode";
    case GL_PH_CONTINUOUS: return "ContinuousTimeMode";
    case GL_PH_STEP: return "StepMode";
    case GL_PH_TERMINATED: return "Terminated";
    case GL_PH_ERROR: return "Error";
    case GL_PH_CONFIG: return "ConfigurationMode";
    }
    return "unknown";
}

int gl_check_phase(gl_instance *inst, const char *fn, unsigned allowed)
{
    if (!inst) return GL_S_ERROR;
    if (!(inst->v.phase & allowed)) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: not allowed in state %s", fn, gl_phase_name(inst->v.phase));
        return GL_S_ERROR;
    }
    return GL_S_OK;
}

int gl_check_vrs(gl_instance *inst, const char *fn, const unsigned int *vr, size_t nvr, const void *values)
{
    if (nvr > 0 && (!vr || !values)) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: null pointer for %s with %zu values", fn,
               vr ? "the values" : "the value references", nvr);
        return GL_S_ERROR;
    }
    return GL_S_OK;
}

gl_instance *gl_new(const char *name, gl_iface iface, gl_emit_fn emit, void *wrapper, int logging_on)
{
    gl_instance *inst = calloc(1, sizeof *inst);
    if (!inst) return NULL;
    inst->name = malloc(strlen(name ? name : "") + 1);
    if (!inst->name) { free(inst); return NULL; }
    strcpy(inst->name, name ? name : "");
    inst->iface = iface;
    inst->emit = emit;
    inst->wrapper = wrapper;
    inst->logging_on = logging_on;
    gl_reset_instance(inst);
    return inst;
}

void gl_free(gl_instance *inst)
{
    if (!inst) return;
    free(inst->name);
    free(inst);
}

void gl_reset_instance(gl_instance *inst)
{
    gl_init(&inst->v.s);
    inst->v.phase = GL_PH_INSTANTIATED;
    inst->v.start_time = 0.0;
    inst->v.stop_time = 0.0;
    inst->v.stop_time_defined = 0;
}

static const gl_var_info *lookup(gl_instance *inst, const char *fn, unsigned int vr, gl_type type)
{
    if (vr >= GL_NVARS) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: unknown value reference %u (the model has %d variables)",
               fn, vr, GL_NVARS);
        return NULL;
    }
    const gl_var_info *v = &gl_vars[vr];
    if (v->type != type) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: value reference %u (%s) is not of type %s", fn, vr, v->name,
               type == GL_REAL ? "Real/Float64" : "Integer/Int32");
        return NULL;
    }
    return v;
}

/* values computed from the state on demand, at most once per batch of gets */
typedef struct { int have_dx, have_y, have_z, bad_dx; double dx[GL_NX1], y[GL_NOUT1], z[GL_NEV1]; } derived;

static int get_one(gl_instance *inst, const char *fn, unsigned int vr, double *value, derived *c)
{
    const gl_var_info *v = lookup(inst, fn, vr, GL_REAL);
    gl_state *s = &inst->v.s;
    if (!v) return GL_S_ERROR;
    switch (v->kind) {
    case GL_TIME: *value = s->t; break;
    case GL_PARAM: *value = s->p[v->index]; break;
    case GL_STATE: *value = s->x[v->index]; break;
    case GL_DISCRETE: *value = s->d[v->index]; break;
    case GL_LAST_EVENT_TIME: *value = s->last_event_time; break;
    case GL_X_AFTER_EVENT: *value = s->x_after_event[v->index]; break;
    case GL_DER:
        if (!c->have_dx) {
            char msg[256];
            c->have_dx = 1;
            if (gl_derivatives(s, s->t, s->x, c->dx, msg, sizeof msg)) {
                gl_log(inst, GL_S_ERROR, "logStatusError", "%s: %s", fn, msg);
                c->bad_dx = 1;
            }
        }
        if (c->bad_dx) return GL_S_ERROR;
        *value = c->dx[v->index];
        break;
    case GL_OUTPUT:
        if (!c->have_y) { gl_outputs(s->t, s->x, s->d, s->p, c->y); c->have_y = 1; }
        *value = c->y[v->index];
        break;
    case GL_INDICATOR:
        if (!c->have_z) { gl_indicators(s->t, s->x, s->d, s->p, c->z); c->have_z = 1; }
        *value = c->z[v->index];
        break;
    default:
        return GL_S_ERROR;
    }
    return GL_S_OK;
}

int gl_get_reals(gl_instance *inst, const char *fn, const unsigned int *vr, size_t nvr, double *values)
{
    derived c;
    c.have_dx = c.have_y = c.have_z = c.bad_dx = 0;
    for (size_t i = 0; i < nvr; i++)
        if (get_one(inst, fn, vr[i], &values[i], &c)) return GL_S_ERROR;
    return GL_S_OK;
}

int gl_set_real(gl_instance *inst, const char *fn, unsigned int vr, double value)
{
    const gl_var_info *v = lookup(inst, fn, vr, GL_REAL);
    gl_state *s = &inst->v.s;
    if (!v) return GL_S_ERROR;
    if (v->kind != GL_PARAM && v->kind != GL_STATE && v->kind != GL_DISCRETE) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: variable %s (value reference %u) is not settable", fn, v->name, vr);
        return GL_S_ERROR;
    }
    if (!(inst->v.phase & (GL_PH_INSTANTIATED | GL_PH_INIT))) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: %s (value reference %u) can only be set before the end of "
               "initialization, not in state %s", fn, v->name, vr, gl_phase_name(inst->v.phase));
        return GL_S_ERROR;
    }
    if (!isfinite(value)) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: %s = %g is not finite", fn, v->name, value);
        return GL_S_ERROR;
    }
    s->k0_valid = 0;
    switch (v->kind) {
    case GL_PARAM: {
        const gl_param_info *q = &gl_params[v->index];
        if (!gl_param_in_range(v->index, value)) {
            gl_log(inst, GL_S_ERROR, "logStatusError", "%s: parameter %s = %.17g is outside its valid range %c%s%.17g, %.17g%s%c",
                   fn, q->name, value, (q->min_open || !q->has_min) ? '(' : '[', q->has_min ? "" : "-inf ",
                   q->has_min ? q->min : 0.0, q->has_max ? q->max : 0.0, q->has_max ? "" : " (no upper bound)",
                   (q->max_open || !q->has_max) ? ')' : ']');
            return GL_S_ERROR;
        }
        s->p[v->index] = value;
        break;
    }
    case GL_STATE: s->x[v->index] = value; break;
    default: s->d[v->index] = value; break;
    }
    return GL_S_OK;
}

int gl_get_int(gl_instance *inst, const char *fn, unsigned int vr, long *value)
{
    const gl_var_info *v = lookup(inst, fn, vr, GL_INTEGER);
    if (!v) return GL_S_ERROR;
    *value = v->kind == GL_MODE ? gl_mode_values[inst->v.s.mode] : inst->v.s.event_count;
    return GL_S_OK;
}

int gl_set_int(gl_instance *inst, const char *fn, unsigned int vr, long value)
{
    const gl_var_info *v = lookup(inst, fn, vr, GL_INTEGER);
    if (!v) return GL_S_ERROR;
    if (v->kind != GL_MODE) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: variable %s (value reference %u) is not settable", fn, v->name, vr);
        return GL_S_ERROR;
    }
    if (!(inst->v.phase & (GL_PH_INSTANTIATED | GL_PH_INIT))) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: %s can only be set before the end of initialization, not in state %s",
               fn, v->name, gl_phase_name(inst->v.phase));
        return GL_S_ERROR;
    }
    for (int m = 0; m < GL_NMODES; m++)
        if (gl_mode_values[m] == value) { inst->v.s.mode = m; inst->v.s.k0_valid = 0; return GL_S_OK; }
    gl_log(inst, GL_S_ERROR, "logStatusError", "%s: mode = %ld is not a mode of model %s", fn, value, GL_MODEL_NAME);
    return GL_S_ERROR;
}

int gl_enter_init(gl_instance *inst, const char *fn)
{
    if (gl_check_phase(inst, fn, GL_PH_INSTANTIATED)) return GL_S_ERROR;
    inst->v.phase = GL_PH_INIT;
    return GL_S_OK;
}

int gl_exit_init(gl_instance *inst, const char *fn)
{
    if (gl_check_phase(inst, fn, GL_PH_INIT)) return GL_S_ERROR;
    gl_state *s = &inst->v.s;
    s->t = inst->v.start_time;
    for (int i = 0; i < GL_NP; i++)
        if (!gl_param_in_range(i, s->p[i])) {
            gl_log(inst, GL_S_ERROR, "logStatusError", "%s: parameter %s = %g is outside its valid range", fn,
                   gl_params[i].name, s->p[i]);
            return GL_S_ERROR;
        }
    memcpy(s->x_after_event, s->x, sizeof s->x);
    s->k0_valid = 0;
    gl_update_indicators(s);
    inst->v.phase = inst->iface == GL_IF_ME ? GL_PH_EVENT : GL_PH_STEP;
    return GL_S_OK;
}

/* a crossing whose guard is not positive is no event: it disarms the indicator */
static void disarm_guarded(gl_state *s)
{
    double z[GL_NEV1], g[GL_NEV1];
    gl_indicators(s->t, s->x, s->d, s->p, z);
    gl_guards(s->t, s->x, s->d, s->p, g);
    for (int i = 0; i < GL_NEV; i++) {
        if (z[i] > 0.0) s->armed[i] = 1;
        else if (!(g[i] > 0.0)) s->armed[i] = 0;
    }
}

int gl_completed_step(gl_instance *inst, int *enter_event_mode)
{
    if (gl_check_phase(inst, "CompletedIntegratorStep", GL_PH_CONTINUOUS)) return GL_S_ERROR;
    disarm_guarded(&inst->v.s);
    *enter_event_mode = gl_pending_event(&inst->v.s) >= 0;
    return GL_S_OK;
}

/* a reset must leave every active indicator > 0, else the next crossing of that
 * indicator is only seen after it has become positive again: say so */
static void warn_unarmed(gl_instance *inst, long before)
{
    if (inst->v.s.unarmed_resets > before)
        gl_log(inst, GL_S_WARNING, "logStatusWarning", "after event %s at t=%.17g an active event indicator is <= 0: "
               "it is disarmed until it becomes positive (the model's reset should leave it > 0)",
               gl_event_names[inst->v.s.last_event], inst->v.s.last_event_time);
}

int gl_update_discrete(gl_instance *inst, int *values_changed)
{
    if (gl_check_phase(inst, "NewDiscreteStates/UpdateDiscreteStates", GL_PH_EVENT)) return GL_S_ERROR;
    gl_state *s = &inst->v.s;
    disarm_guarded(s);
    int ev = gl_pending_event(s);
    *values_changed = 0;
    if (ev >= 0) {
        long before = s->unarmed_resets;
        gl_fire(s, ev, NULL, NULL);
        warn_unarmed(inst, before);
        *values_changed = 1;
        gl_log(inst, GL_S_OK, "logEvents", "event %s at t=%.17g (event %ld)", gl_event_names[ev], s->t, s->event_count);
    }
    return GL_S_OK;
}

int gl_get_derivatives_me(gl_instance *inst, const char *fn, double *dx, size_t nx)
{
    char msg[256];
    if (gl_check_phase(inst, fn, GL_PH_INIT | GL_PH_EVENT | GL_PH_CONTINUOUS | GL_PH_TERMINATED)) return GL_S_ERROR;
    if (nx != GL_NX || (nx > 0 && !dx)) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: expected %d states and a non-null array, got %zu", fn, GL_NX, nx);
        return GL_S_ERROR;
    }
    if (gl_derivatives(&inst->v.s, inst->v.s.t, inst->v.s.x, dx, msg, sizeof msg)) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: %s", fn, msg);
        return GL_S_ERROR;
    }
    return GL_S_OK;
}

int gl_get_indicators_me(gl_instance *inst, const char *fn, double *z, size_t nz)
{
    gl_state *s = &inst->v.s;
    if (gl_check_phase(inst, fn, GL_PH_INIT | GL_PH_EVENT | GL_PH_CONTINUOUS | GL_PH_TERMINATED)) return GL_S_ERROR;
    if (nz != GL_NEV || (nz > 0 && !z)) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: expected %d event indicators and a non-null array, got %zu",
               fn, GL_NEV, nz);
        return GL_S_ERROR;
    }
    if (GL_NEV == 0) return GL_S_OK;
    gl_indicators(s->t, s->x, s->d, s->p, z);
    for (size_t i = 0; i < nz; i++)  /* inactive or frozen: a constant positive value */
        if (s->terminated || !gl_event_active[s->mode][i]) z[i] = 1.0;
    return GL_S_OK;
}

int gl_do_step(gl_instance *inst, const char *fn, double t, double h)
{
    char msg[256] = "";
    gl_state *s = &inst->v.s;
    if (gl_check_phase(inst, fn, GL_PH_STEP)) return GL_S_ERROR;
    if (!(h >= 0.0) || !isfinite(t)) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: invalid communication step size %g at t=%g", fn, h, t);
        return GL_S_ERROR;
    }
    if (fabs(t - s->t) > 1e-9 * fmax(1.0, fabs(t))) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: communication point %.17g does not match the FMU's time %.17g",
               fn, t, s->t);
        return GL_S_ERROR;
    }
    long before = s->unarmed_resets;
    int st = gl_advance(s, t + h, -1, NULL, NULL, msg, sizeof msg);
    warn_unarmed(inst, before);
    if (st == GL_ERROR) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: %s", fn, msg);
        inst->v.phase = GL_PH_ERROR;
        return GL_S_ERROR;
    }
    if (st == GL_TERMINAL) s->t = t + h;  /* frozen after a terminal event */
    s->t = t + h;
    return GL_S_OK;
}

size_t gl_serialized_size(void)
{
    return 2 * sizeof(unsigned int) + sizeof(GL_GUID) + sizeof(gl_snapshot);
}

void gl_serialize(const gl_snapshot *snap, unsigned char *buf)
{
    unsigned int head[2] = {GL_STATE_MAGIC, (unsigned int)sizeof(gl_snapshot)};
    memcpy(buf, head, sizeof head);
    memcpy(buf + sizeof head, GL_GUID, sizeof(GL_GUID));
    memcpy(buf + sizeof head + sizeof(GL_GUID), snap, sizeof *snap);
}

int gl_deserialize(gl_instance *inst, const unsigned char *buf, size_t size, gl_snapshot *snap)
{
    unsigned int head[2];
    if (!buf || size != gl_serialized_size()) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "DeSerializeFMUstate: expected %zu bytes, got %zu%s",
               gl_serialized_size(), size, buf ? "" : " (null pointer)");
        return GL_S_ERROR;
    }
    memcpy(head, buf, sizeof head);
    if (head[0] != GL_STATE_MAGIC || head[1] != sizeof(gl_snapshot)
        || memcmp(buf + sizeof head, GL_GUID, sizeof(GL_GUID)) != 0) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "DeSerializeFMUstate: the data is not a state of model %s %s",
               GL_MODEL_NAME, GL_GUID);
        return GL_S_ERROR;
    }
    memcpy(snap, buf + sizeof head + sizeof(GL_GUID), sizeof *snap);
    return GL_S_OK;
}

int gl_setup(gl_instance *inst, const char *fn, int tol_defined, double tol, double start, int stop_defined, double stop)
{
    if (gl_check_phase(inst, fn, GL_PH_INSTANTIATED)) return GL_S_ERROR;
    if (tol_defined) {
        if (!(tol > 0.0 && tol < 1.0)) {
            gl_log(inst, GL_S_ERROR, "logStatusError", "%s: tolerance = %g is outside (0, 1)", fn, tol);
            return GL_S_ERROR;
        }
        inst->v.s.rtol = tol;
        inst->v.s.atol = tol;
    }
    if (!isfinite(start) || (stop_defined && !(stop >= start))) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: invalid experiment: start %g, stop %g", fn, start, stop);
        return GL_S_ERROR;
    }
    inst->v.start_time = start;
    inst->v.s.t = start;
    inst->v.stop_time_defined = stop_defined ? 1 : 0;
    inst->v.stop_time = stop;
    return GL_S_OK;
}

static int null_arg(gl_instance *inst, const char *fn, const char *what)
{
    gl_log(inst, GL_S_ERROR, "logStatusError", "%s: null pointer (%s)", fn, what);
    return GL_S_ERROR;
}

int gl_fmu_state_get(gl_instance *inst, const char *fn, void **state)
{
    if (!state) return null_arg(inst, fn, "state");
    gl_snapshot *snap = *state ? (gl_snapshot *)*state : malloc(sizeof *snap);
    if (!snap) return null_arg(inst, fn, "out of memory");
    *snap = inst->v;
    *state = snap;
    return GL_S_OK;
}

int gl_fmu_state_set(gl_instance *inst, const char *fn, const void *state)
{
    if (!state) return null_arg(inst, fn, "state");
    inst->v = *(const gl_snapshot *)state;
    return GL_S_OK;
}

int gl_fmu_state_free(gl_instance *inst, const char *fn, void **state)
{
    if (!state) return null_arg(inst, fn, "state");
    free(*state);
    *state = NULL;
    return GL_S_OK;
}

int gl_fmu_state_size(gl_instance *inst, const char *fn, const void *state, size_t *size)
{
    if (!state || !size) return null_arg(inst, fn, state ? "size" : "state");
    *size = gl_serialized_size();
    return GL_S_OK;
}

int gl_fmu_state_serialize(gl_instance *inst, const char *fn, const void *state, unsigned char *buf, size_t size)
{
    if (!state || !buf) return null_arg(inst, fn, state ? "buffer" : "state");
    if (size < gl_serialized_size()) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: buffer of %zu bytes, need %zu", fn, size, gl_serialized_size());
        return GL_S_ERROR;
    }
    gl_serialize((const gl_snapshot *)state, buf);
    return GL_S_OK;
}

int gl_fmu_state_deserialize(gl_instance *inst, const char *fn, const unsigned char *buf, size_t size, void **state)
{
    gl_snapshot tmp;
    if (!state) return null_arg(inst, fn, "state");
    if (gl_deserialize(inst, buf, size, &tmp)) return GL_S_ERROR;
    gl_snapshot *snap = *state ? (gl_snapshot *)*state : malloc(sizeof *snap);
    if (!snap) return null_arg(inst, fn, "out of memory");
    *snap = tmp;
    *state = snap;
    return GL_S_OK;
}

static int check_nx(gl_instance *inst, const char *fn, const double *x, size_t nx)
{
    if (!x || nx != GL_NX) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: expected %d states, got %zu%s", fn, GL_NX, nx,
               x ? "" : " (null pointer)");
        return GL_S_ERROR;
    }
    return GL_S_OK;
}

int gl_set_states(gl_instance *inst, const char *fn, const double *x, size_t nx)
{
    if (gl_check_phase(inst, fn, GL_PH_CONTINUOUS) || check_nx(inst, fn, x, nx)) return GL_S_ERROR;
    memcpy(inst->v.s.x, x, nx * sizeof(double));
    inst->v.s.k0_valid = 0;
    return GL_S_OK;
}

int gl_get_states(gl_instance *inst, const char *fn, double *x, size_t nx)
{
    if (check_nx(inst, fn, x, nx)) return GL_S_ERROR;
    memcpy(x, inst->v.s.x, nx * sizeof(double));
    return GL_S_OK;
}

int gl_get_nominals(gl_instance *inst, const char *fn, double *x, size_t nx)
{
    if (check_nx(inst, fn, x, nx)) return GL_S_ERROR;
    for (size_t i = 0; i < nx; i++) x[i] = 1.0;
    return GL_S_OK;
}
