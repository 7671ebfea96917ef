/* See gl_instance.h. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "gl_instance.h"

static const char *const categories[GL_NCATEGORIES] = {GL_LOG_CATEGORIES};

static int category_index(const char *name)
{
    for (int i = 0; i < GL_NCATEGORIES; i++)
        if (name && strcmp(name, categories[i]) == 0) return i;
    return -1;
}

void gl_log(gl_instance *inst, int status, const char *category, const char *fmt, ...)
{
    char text[512];
    va_list ap;
    int k = category_index(category);
    if (!inst || !inst->emit || (k >= 0 && !inst->log_on[k])) return;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    inst->emit(inst, status, category, text);
}

int gl_set_logging(gl_instance *inst, const char *fn, int on, size_t n, const char *const names[])
{
    if (n > 0 && !names) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: null categories with nCategories = %zu", fn, n);
        return GL_S_ERROR;
    }
    for (size_t i = 0; i < n; i++)  /* all names checked before any is applied */
        if (category_index(names[i]) < 0) {
            char known[256] = "";
            for (int k = 0; k < GL_NCATEGORIES; k++)
                snprintf(known + strlen(known), sizeof known - strlen(known), "%s%s", k ? ", " : "", categories[k]);
            gl_log(inst, GL_S_ERROR, "logStatusError", "%s: unknown log category \"%s\"; the categories are %s", fn,
                   names[i] ? names[i] : "(null)", known);
            return GL_S_ERROR;
        }
    if (n == 0)
        for (int k = 0; k < GL_NCATEGORIES; k++) inst->log_on[k] = on ? 1 : 0;
    for (size_t i = 0; i < n; i++) inst->log_on[category_index(names[i])] = on ? 1 : 0;
    return GL_S_OK;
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
    }
    return "unknown";
}

int gl_wrong_phase(gl_instance *inst, const char *fn)
{
    gl_log(inst, GL_S_ERROR, "logStatusError", "%s: not allowed in state %s", fn, gl_phase_name(inst->v.phase));
    return GL_S_ERROR;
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
    /* errors and warnings are always reported; the debug categories only with loggingOn */
    for (int k = 0; k < GL_NCATEGORIES; k++) inst->log_on[k] = strncmp(categories[k], "logStatus", 9) == 0 || logging_on;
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

static int set_checked(gl_instance *inst, const char *fn, const gl_var_info *v, unsigned int vr, double value)
{
    gl_state *s = &inst->v.s;
    if (v->kind != GL_PARAM && v->kind != GL_STATE && v->kind != GL_DISCRETE) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: variable %s (value reference %u) is not settable", fn, v->name, vr);
        return GL_S_ERROR;
    }
    if (!isfinite(value)) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: %s = %g is not finite", fn, v->name, value);
        return GL_S_ERROR;
    }
    if (v->kind == GL_DISCRETE && gl_d_at_start_time[v->index]) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: %s is calculated (it starts at the start time)", fn, v->name);
        return GL_S_ERROR;
    }
    s->k0_valid = 0;
    switch (v->kind) {
    case GL_PARAM: {
        const gl_param_info *q = &gl_params[v->index];
        if (!gl_param_in_range(v->index, value)) {
            gl_log(inst, GL_S_ERROR, "logStatusError", "%s: parameter %s = %.17g is outside its valid range %s", fn,
                   q->name, value, q->range);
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

int gl_set_real(gl_instance *inst, const char *fn, unsigned int vr, double value)
{
    const gl_var_info *v = lookup(inst, fn, vr, GL_REAL);
    return v ? set_checked(inst, fn, v, vr, value) : GL_S_ERROR;
}

int gl_get_int(gl_instance *inst, const char *fn, unsigned int vr, long *value)
{
    const gl_var_info *v = lookup(inst, fn, vr, GL_INTEGER);
    if (!v) return GL_S_ERROR;
    switch (v->kind) {
    case GL_MODE: *value = gl_mode_values[inst->v.s.mode]; break;
    case GL_DISCRETE: *value = (long)inst->v.s.d[v->index]; break;  /* an integer-valued discrete (a counter) */
    default: *value = inst->v.s.event_count; break;
    }
    return GL_S_OK;
}

int gl_set_int(gl_instance *inst, const char *fn, unsigned int vr, long value)
{
    const gl_var_info *v = lookup(inst, fn, vr, GL_INTEGER);
    if (!v) return GL_S_ERROR;
    if (v->kind == GL_DISCRETE) return set_checked(inst, fn, v, vr, (double)value);
    if (v->kind != GL_MODE) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: variable %s (value reference %u) is not settable", fn, v->name, vr);
        return GL_S_ERROR;
    }
    for (int m = 0; m < GL_NMODES; m++)
        if (gl_mode_values[m] == value) { inst->v.s.mode = m; inst->v.s.k0_valid = 0; return GL_S_OK; }
    gl_log(inst, GL_S_ERROR, "logStatusError", "%s: mode = %ld is not a mode of model %s", fn, value, GL_MODEL_NAME);
    return GL_S_ERROR;
}

int gl_enter_init(gl_instance *inst)
{
    inst->v.phase = GL_PH_INIT;
    return GL_S_OK;
}

int gl_exit_init(gl_instance *inst, const char *fn)
{
    gl_state *s = &inst->v.s;
    double z[GL_NEV1];
    s->t = inst->v.start_time;
    for (int i = 0; i < GL_NP; i++)
        if (!gl_param_in_range(i, s->p[i])) {
            gl_log(inst, GL_S_ERROR, "logStatusError", "%s: parameter %s = %.17g is outside its valid range %s", fn,
                   gl_params[i].name, s->p[i], gl_params[i].range);
            return GL_S_ERROR;
        }
    for (int i = 0; i < GL_ND; i++)  /* timers of the model count from the start time, not from t = 0 */
        if (gl_d_at_start_time[i]) s->d[i] = s->t;
    /* an active indicator <= 0 at the start is a state the model cannot be in
     * (a rod or a hopper below the ground, a foot through the slope): its
     * crossing has already happened, so no event would ever fire for it */
    gl_indicators(s->t, s->x, s->d, s->p, z);
    for (int i = 0; i < GL_NEV; i++)
        if (gl_event_active[s->mode][i] && !(z[i] > 0.0)) {
            gl_log(inst, GL_S_ERROR, "logStatusError", "%s: impossible start: the event indicator indicator_%s = %.17g "
                   "is <= 0 at t = %.17g in mode %d (%s must be > 0 at the start)", fn, gl_event_names[i], z[i], s->t,
                   gl_mode_values[s->mode], gl_event_names[i]);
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

static void log_event(gl_instance *inst, int ev)
{
    const gl_state *s = &inst->v.s;
    gl_log(inst, GL_S_OK, "logEvents", "event %s at t=%.17g (event %ld)%s", gl_event_names[ev], s->last_event_time,
           s->event_count, s->terminated ? ": terminal (a fall), the model is frozen; the simulation should stop" : "");
}

int gl_update_discrete(gl_instance *inst, int *values_changed, int *terminate)
{
    gl_state *s = &inst->v.s;
    disarm_guarded(s);
    int ev = gl_pending_event(s);
    *values_changed = 0;
    if (ev >= 0) {
        long before = s->unarmed_resets;
        gl_fire(s, ev, NULL, NULL);
        warn_unarmed(inst, before);
        *values_changed = 1;
        log_event(inst, ev);
    }
    *terminate = s->terminated;
    return GL_S_OK;
}

int gl_set_time(gl_instance *inst, const char *fn, double t)
{
    if (!isfinite(t)) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: time = %g is not finite", fn, t);
        return GL_S_ERROR;
    }
    inst->v.s.t = t;
    return GL_S_OK;
}

int gl_get_derivatives_me(gl_instance *inst, const char *fn, double *dx, size_t nx)
{
    char msg[256];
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

/* the communication points may drift from the FMU's time and the stop time by rounding */
static double time_slack(double t) { return 1e-9 * fmax(1.0, fabs(t)); }

int gl_do_step(gl_instance *inst, const char *fn, double t, double h, int *terminate)
{
    char msg[256] = "";
    gl_state *s = &inst->v.s;
    *terminate = s->terminated;
    if (!isfinite(t) || !isfinite(h) || h < 0.0) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: invalid communication step: size %g at t=%g (the size must be "
               "finite and >= 0, the time finite)", fn, h, t);
        return GL_S_ERROR;
    }
    if (fabs(t - s->t) > time_slack(t)) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: communication point %.17g does not match the FMU's time %.17g",
               fn, t, s->t);
        return GL_S_ERROR;
    }
    if (inst->v.stop_time_defined && t + h > inst->v.stop_time + time_slack(inst->v.stop_time)) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: the step from %.17g to %.17g goes past the stop time %.17g "
               "(set in the experiment)", fn, t, t + h, inst->v.stop_time);
        return GL_S_ERROR;
    }
    long before = s->unarmed_resets, events = s->event_count;
    int st = gl_advance(s, t + h, -1, NULL, NULL, msg, sizeof msg);
    warn_unarmed(inst, before);
    if (st == GL_ERROR) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: %s", fn, msg);
        inst->v.phase = GL_PH_ERROR;
        return GL_S_ERROR;
    }
    if (s->event_count > events) log_event(inst, s->last_event);
    s->t = t + h;  /* after a terminal event the model is frozen up to t + h */
    *terminate = s->terminated;
    return GL_S_OK;
}

static size_t serialized_size(void)
{
    return 2 * sizeof(unsigned int) + sizeof(GL_GUID) + sizeof(gl_snapshot);
}

static int finite_all(const double *v, int n)
{
    for (int i = 0; i < n; i++) if (!isfinite(v[i])) return 0;
    return 1;
}

static int flags01(const unsigned char *v, int n)
{
    for (int i = 0; i < n; i++) if (v[i] > 1) return 0;
    return 1;
}

/* The first field of a snapshot that no run of this model can produce, or
 * NULL if there is none: a deserialized state is used only after this check. */
static const char *snapshot_invalid(const gl_instance *inst, const gl_snapshot *v)
{
    const gl_state *s = &v->s;
    const unsigned me = GL_PH_INSTANTIATED | GL_PH_INIT | GL_PH_EVENT | GL_PH_CONTINUOUS | GL_PH_TERMINATED | GL_PH_ERROR;
    const unsigned cs = GL_PH_INSTANTIATED | GL_PH_INIT | GL_PH_STEP | GL_PH_TERMINATED | GL_PH_ERROR;
    unsigned ph = (unsigned)v->phase;
    if ((ph & (ph - 1)) != 0 || !(ph & (inst->iface == GL_IF_ME ? me : cs))) return "phase (not a state of this interface)";
    if (!isfinite(v->start_time) || !isfinite(v->stop_time)) return "start or stop time (not finite)";
    if (v->stop_time_defined != 0 && v->stop_time_defined != 1) return "stop_time_defined (not 0 or 1)";
    if (v->stop_time_defined && !(v->stop_time >= v->start_time)) return "stop time (before the start time)";
    if (!isfinite(s->t)) return "time (not finite)";
    if (!finite_all(s->x, GL_NX) || !finite_all(s->x_after_event, GL_NX)) return "continuous states (not finite)";
    if (!finite_all(s->d, GL_ND)) return "discrete variables (not finite)";
    for (int i = 0; i < GL_NP; i++) if (!gl_param_in_range(i, s->p[i])) return "parameters (outside their ranges)";
    if (s->mode < 0 || s->mode >= GL_NMODES) return "mode (not a mode of the model)";
    if (!finite_all(s->z, GL_NEV) || !flags01(s->armed, GL_NEV)) return "event indicators";
    if (s->terminated != 0 && s->terminated != 1) return "terminated flag (not 0 or 1)";
    if (s->event_count < 0 || !isfinite(s->last_event_time)) return "event count or last event time";
    if (s->last_event < -1 || s->last_event >= GL_NEV || (s->last_event < 0) != (s->event_count == 0))
        return "last event (not an event of the model, or inconsistent with the event count)";
    if (s->unarmed_resets < 0 || s->n_steps < 0 || s->n_rejected < 0 || s->n_rhs < 0) return "counters (negative)";
    if (!(s->rtol > 0.0 && s->rtol < 1.0) || !(s->atol > 0.0 && s->atol < 1.0)) return "tolerances (outside (0, 1))";
    if (!(s->h >= 0.0) || !isfinite(s->h)) return "step size (negative or not finite)";
    if (s->hmax != GL_MAX_STEP || s->event_tol != GL_EVENT_TOL) return "solver constants";
    if (s->k0_valid != 0 && s->k0_valid != 1) return "derivative cache flag";
    if (s->k0_valid && (!finite_all(s->k0, GL_NX) || !isfinite(s->k0_t))) return "derivative cache (not finite)";
    return NULL;
}

static int deserialize(gl_instance *inst, const char *fn, const unsigned char *buf, size_t size, gl_snapshot *snap)
{
    unsigned int head[2];
    if (!buf || size != serialized_size()) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: expected %zu bytes, got %zu%s", fn, serialized_size(), size,
               buf ? "" : " (null pointer)");
        return GL_S_ERROR;
    }
    memcpy(head, buf, sizeof head);
    if (head[0] != GL_STATE_MAGIC || head[1] != sizeof(gl_snapshot)
        || memcmp(buf + sizeof head, GL_GUID, sizeof(GL_GUID)) != 0) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: the data is not a state of model %s %s", fn, GL_MODEL_NAME,
               GL_GUID);
        return GL_S_ERROR;
    }
    memcpy(snap, buf + sizeof head + sizeof(GL_GUID), sizeof *snap);
    const char *bad = snapshot_invalid(inst, snap);
    if (bad) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: corrupt state of model %s: invalid %s", fn, GL_MODEL_NAME, bad);
        return GL_S_ERROR;
    }
    return GL_S_OK;
}

int gl_setup(gl_instance *inst, const char *fn, int tol_defined, double tol, double start, int stop_defined, double stop)
{
    if (tol_defined) {
        if (!(tol > 0.0 && tol < 1.0)) {
            gl_log(inst, GL_S_ERROR, "logStatusError", "%s: tolerance = %g is outside (0, 1)", fn, tol);
            return GL_S_ERROR;
        }
        inst->v.s.rtol = tol;
        inst->v.s.atol = tol;
    }
    if (!isfinite(start) || (stop_defined && !(isfinite(stop) && stop >= start))) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: invalid experiment: start %g, stop %g (both finite, stop >= "
               "start)", fn, start, stop);
        return GL_S_ERROR;
    }
    inst->v.start_time = start;
    inst->v.s.t = start;
    inst->v.stop_time_defined = stop_defined ? 1 : 0;
    inst->v.stop_time = stop_defined ? stop : start;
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
    const char *bad = snapshot_invalid(inst, state);  /* e.g. a ME state set into a CS instance */
    if (bad) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: the state does not fit this instance: invalid %s", fn, bad);
        return GL_S_ERROR;
    }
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
    *size = serialized_size();
    return GL_S_OK;
}

int gl_fmu_state_serialize(gl_instance *inst, const char *fn, const void *state, unsigned char *buf, size_t size)
{
    unsigned int head[2] = {GL_STATE_MAGIC, (unsigned int)sizeof(gl_snapshot)};
    if (!state || !buf) return null_arg(inst, fn, state ? "buffer" : "state");
    if (size < serialized_size()) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: buffer of %zu bytes, need %zu", fn, size, serialized_size());
        return GL_S_ERROR;
    }
    memset(buf, 0, serialized_size());
    memcpy(buf, head, sizeof head);
    memcpy(buf + sizeof head, GL_GUID, sizeof(GL_GUID));
    memcpy(buf + sizeof head + sizeof(GL_GUID), state, sizeof(gl_snapshot));
    return GL_S_OK;
}

int gl_fmu_state_deserialize(gl_instance *inst, const char *fn, const unsigned char *buf, size_t size, void **state)
{
    gl_snapshot tmp;
    if (!state) return null_arg(inst, fn, "state");
    if (deserialize(inst, fn, buf, size, &tmp)) return GL_S_ERROR;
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
    if (check_nx(inst, fn, x, nx)) return GL_S_ERROR;
    if (!finite_all(x, GL_NX)) {
        gl_log(inst, GL_S_ERROR, "logStatusError", "%s: a continuous state is not finite", fn);
        return GL_S_ERROR;
    }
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
