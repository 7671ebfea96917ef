/* Interface between a generated model (gl_model.c, from codegen.py) and the
 * shared C layer (solver, FMI 2.0 and 3.0 wrappers, the gl_simulate C API of
 * gl_simulate.h).  The generated gl_model.h defines the sizes, prefixes every
 * external name of the layer with the model identifier and includes this file. */
#ifndef GL_MODEL_API_H
#define GL_MODEL_API_H

typedef enum {
    GL_TIME, GL_PARAM, GL_STATE, GL_DER, GL_DISCRETE, GL_MODE, GL_OUTPUT,
    GL_EVENT_COUNT, GL_LAST_EVENT_TIME, GL_INDICATOR, GL_X_AFTER_EVENT
} gl_kind;

typedef enum { GL_REAL = 0, GL_INTEGER = 1 } gl_type;

typedef struct {
    const char *name;
    gl_type type;
    gl_kind kind;
    int index;
} gl_var_info;

/* the accepted range is exactly [min, max] (the bounds the modelDescription
 * exports; an open bound of the model is exported as the nearest accepted
 * double); range is the model's own text of it, for messages */
typedef struct {
    const char *name, *range;
    double start, min, max;
    int has_min, has_max;
} gl_param_info;

extern const gl_var_info gl_vars[GL_NVARS];
extern const gl_param_info gl_params[GL_NP1];
extern const double gl_x_start[GL_NX1];
extern const double gl_d_start[GL_ND1];
extern const unsigned char gl_d_at_start_time[GL_ND1];    /* 1: starts at the start time (a timer) */
extern const int gl_mode_values[GL_NMODES];
extern const int gl_start_mode;                            /* mode index */
extern const unsigned char gl_event_active[GL_NMODES][GL_NEV1];
extern const int gl_event_next_mode[GL_NEV1];              /* mode index, -1: stay */
extern const unsigned char gl_event_terminal[GL_NEV1];
extern const char *const gl_event_names[GL_NEV1];

/* Flow of mode index `mode`: writes rhs f; if the flow has a mass matrix,
 * writes it row-major into `mass` and returns 1, else returns 0. */
int gl_flow(int mode, double t, const double *x, const double *d, const double *p, double *f, double *mass);
void gl_indicators(double t, const double *x, const double *d, const double *p, double *z);
/* guard of every event (> 0: the crossing is an event); 1 where there is no guard */
void gl_guards(double t, const double *x, const double *d, const double *p, double *g);
/* reset of event `ev`: writes the post-event states xn and discretes dn */
void gl_reset(int ev, double t, const double *x, const double *d, const double *p, double *xn, double *dn);
void gl_outputs(double t, const double *x, const double *d, const double *p, double *y);

#endif
