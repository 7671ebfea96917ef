/* FMI-version-independent instance logic shared by the FMI 2.0 and 3.0
 * wrappers: value access with range checks, ME event handling, CS steps,
 * FMU state snapshots, logging.  The state machine is not here: each wrapper
 * checks, in one table, which phases each of its entry points may be called
 * in, before it calls these functions.  Status values equal FMI's (OK 0,
 * Warning 1, Discard 2, Error 3, Fatal 4) in both versions. */
#ifndef GL_INSTANCE_H
#define GL_INSTANCE_H

#include <stddef.h>
#include "gl_solver.h"

enum { GL_S_OK = 0, GL_S_WARNING = 1, GL_S_DISCARD = 2, GL_S_ERROR = 3, GL_S_FATAL = 4 };

typedef enum {
    GL_PH_INSTANTIATED = 1 << 0,
    GL_PH_INIT = 1 << 1,
    GL_PH_EVENT = 1 << 2,
    GL_PH_CONTINUOUS = 1 << 3,
    GL_PH_STEP = 1 << 4,
    GL_PH_TERMINATED = 1 << 5,
    GL_PH_ERROR = 1 << 6
} gl_phase;
#define GL_PH_ANY 0x7f

typedef enum { GL_IF_ME, GL_IF_CS } gl_iface;

/* log categories (the LogCategories of the modelDescription, generated into gl_model.h) */
enum { GL_NCATEGORIES = GL_N_LOG_CATEGORIES };

struct gl_instance;
typedef void (*gl_emit_fn)(struct gl_instance *inst, int status, const char *category, const char *text);

/* everything that an FMU state snapshot holds */
typedef struct {
    gl_state s;
    gl_phase phase;
    double start_time, stop_time;
    int stop_time_defined;
} gl_snapshot;

typedef struct gl_instance {
    gl_snapshot v;
    gl_iface iface;
    char *name;
    unsigned char log_on[GL_NCATEGORIES];  /* per category: emit its messages */
    gl_emit_fn emit;
    void *wrapper;  /* the wrapper's callbacks */
} gl_instance;

#define GL_STATE_MAGIC 0x474c5354u /* "GLST" */

void gl_log(gl_instance *inst, int status, const char *category, const char *fmt, ...);
const char *gl_phase_name(gl_phase ph);
/* the error of an entry point called outside its phases: logs it, returns GL_S_ERROR */
int gl_wrong_phase(gl_instance *inst, const char *fn);
/* SetDebugLogging: switch the named categories (all if n == 0) on or off; an unknown name is an error */
int gl_set_logging(gl_instance *inst, const char *fn, int on, size_t n, const char *const categories[]);
int gl_check_vrs(gl_instance *inst, const char *fn, const unsigned int *vr, size_t nvr, const void *values);

gl_instance *gl_new(const char *name, gl_iface iface, gl_emit_fn emit, void *wrapper, int logging_on);
void gl_free(gl_instance *inst);
void gl_reset_instance(gl_instance *inst);

/* a batch of Real values; derivatives, outputs and indicators evaluated once per batch */
int gl_get_reals(gl_instance *inst, const char *fn, const unsigned int *vr, size_t nvr, double *values);
int gl_set_real(gl_instance *inst, const char *fn, unsigned int vr, double value);
int gl_get_int(gl_instance *inst, const char *fn, unsigned int vr, long *value);
int gl_set_int(gl_instance *inst, const char *fn, unsigned int vr, long value);

int gl_enter_init(gl_instance *inst);
/* refuses a start with an active event indicator <= 0 (an impossible state), naming it */
int gl_exit_init(gl_instance *inst, const char *fn);
/* ME */
int gl_completed_step(gl_instance *inst, int *enter_event_mode);
/* *terminate: a terminal event (a fall) has fired, the importer should stop */
int gl_update_discrete(gl_instance *inst, int *values_changed, int *terminate);
int gl_set_time(gl_instance *inst, const char *fn, double t);
int gl_get_derivatives_me(gl_instance *inst, const char *fn, double *dx, size_t nx);
int gl_get_indicators_me(gl_instance *inst, const char *fn, double *z, size_t nz);
/* CS: refuses non-finite or negative steps and steps past a defined stop time;
 * *terminate as for gl_update_discrete */
int gl_do_step(gl_instance *inst, const char *fn, double t, double h, int *terminate);

int gl_setup(gl_instance *inst, const char *fn, int tol_defined, double tol, double start, int stop_defined, double stop);
/* ME continuous states (nx must be the model's) */
int gl_set_states(gl_instance *inst, const char *fn, const double *x, size_t nx);
int gl_get_states(gl_instance *inst, const char *fn, double *x, size_t nx);
int gl_get_nominals(gl_instance *inst, const char *fn, double *x, size_t nx);
/* FMU state snapshots: get (allocates or reuses *state), set, free, serialize */
int gl_fmu_state_get(gl_instance *inst, const char *fn, void **state);
int gl_fmu_state_set(gl_instance *inst, const char *fn, const void *state);
int gl_fmu_state_free(gl_instance *inst, const char *fn, void **state);
int gl_fmu_state_size(gl_instance *inst, const char *fn, const void *state, size_t *size);
int gl_fmu_state_serialize(gl_instance *inst, const char *fn, const void *state, unsigned char *buf, size_t size);
/* checks every field of the state (see gl_snapshot_invalid) before accepting it */
int gl_fmu_state_deserialize(gl_instance *inst, const char *fn, const unsigned char *buf, size_t size, void **state);

#endif
