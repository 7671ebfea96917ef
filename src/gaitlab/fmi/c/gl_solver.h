/* Shared hybrid solver: Dormand-Prince 5(4) with dense output, state events
 * located by root finding on the dense output, resets, terminal events.
 * Used by the FMI 2.0 and 3.0 Co-Simulation interfaces and by gl_simulate. */
#ifndef GL_SOLVER_H
#define GL_SOLVER_H

#include <stddef.h>
#include "gl_model.h"

/* width of the bracket an event time is located in, s */
#define GL_EVENT_TOL 1e-12

enum { GL_OK = 0, GL_MAX_EVENTS = 1, GL_TERMINAL = 2, GL_NO_EVENT = 3, GL_ERROR = -1 };

/* The complete simulation state: copying it copies the FMU state. */
typedef struct gl_state {
    double t;
    double x[GL_NX1];
    double d[GL_ND1];
    double p[GL_NP1];
    int mode;                 /* mode index into gl_mode_values */
    double z[GL_NEV1];        /* indicators at the last accepted point */
    unsigned char armed[GL_NEV1]; /* z > 0 there: a downward crossing is possible */
    int terminated;           /* a terminal event fired: frozen */
    long event_count;
    double last_event_time;
    double x_after_event[GL_NX1]; /* states just after the last event */
    int last_event;           /* index of the last event, -1: none */
    long unarmed_resets;      /* resets that left an active indicator <= 0 (a model error) */
    double rtol, atol;        /* integration tolerances */
    double h;                 /* next step size (0: choose) */
    double hmax;              /* largest step (0: unlimited) */
    double event_tol;         /* width of the bracket an event time is located in, s */
    double k0[GL_NX1];        /* dx/dt at (t, x), kept between calls of gl_advance (FSAL) */
    double k0_t;
    int k0_valid;             /* cleared whenever t, x, d, p or the mode change outside gl_advance */
    long n_steps, n_rejected, n_rhs;
} gl_state;

/* A tangent (variational) integration carried along x through the same steps
 * (gl_batch.c): the solver combines its stages exactly as it does x's, and the
 * step-size control stays on x alone, so x follows the same steps as without it. */
typedef struct gl_tangent {
    int n;               /* length of Z */
    double *Z;           /* the tangent at the current point */
    double *Zn;          /* the tangent at the end of the last step tried (n) */
    double *kz;          /* the stage derivatives (6 n) */
    double *zs;          /* a stage value (n) */
    /* dZ/dt at the stage (t, y) of s's mode, discretes and parameters, fy = dy/dt there */
    int (*rhs)(struct gl_tangent *tg, const struct gl_state *s, double t, const double *y, const double *fy,
               const double *Z, double *dZ, char *msg, size_t msglen);
    void *ctx;
} gl_tangent;

/* called after every event with the pre-event values and the new state */
typedef void (*gl_event_fn)(void *user, int ev, int mode_before, const double *x_minus,
                            const double *d_minus, const gl_state *after);

void gl_init(gl_state *s);  /* defaults: start values, tolerances */
/* dx/dt at (t, x) in s's mode with s's d, p; 0 on success, else -1 and msg */
int gl_derivatives(const gl_state *s, double t, const double *x, double *dx, char *msg, size_t msglen);
void gl_update_indicators(gl_state *s);  /* z and armed at the current point */
/* ME: the event that fires at the current point (armed, active, z <= 0, guard > 0), or -1 */
int gl_pending_event(const gl_state *s);
/* apply event ev's reset at s->t; returns GL_TERMINAL for a terminal event, else GL_OK */
int gl_fire(gl_state *s, int ev, gl_event_fn cb, void *user);
/* integrate to t_end, handling events; stops early after max_events (< 0: no limit) */
int gl_advance(gl_state *s, double t_end, long max_events, gl_event_fn cb, void *user, char *msg, size_t msglen);
/* gl_advance with a tangent integrated alongside x (NULL: gl_advance) */
int gl_advance_tangent(gl_state *s, gl_tangent *tg, double t_end, long max_events, gl_event_fn cb, void *user,
                       char *msg, size_t msglen);
/* advance to the k-th firing of an event in `section` (a mask over the events; NULL: any event),
 * each event within max_interval of the previous one (<= 0: no limit) and before t_end: returns
 * GL_MAX_EVENTS just after that k-th event, GL_NO_EVENT if an interval (or t_end) passed without
 * an event, GL_TERMINAL or GL_ERROR */
int gl_advance_crossings(gl_state *s, gl_tangent *tg, const unsigned char *section, long k, double max_interval,
                         double t_end, gl_event_fn cb, void *user, char *msg, size_t msglen);
/* the start of a run: parameters (range-checked: -2 and a message naming the value and its range),
 * states, discretes (NULL: start values, a timer at t0), mode value (< 0: the start mode), time and
 * tolerances; 0 on success, -1 on a bad argument */
int gl_start(gl_state *s, const double *p, const double *x0, const double *d0, int mode0, double t0, double rtol,
             double atol, char *msg, size_t msglen);
/* solve the dense n x n system A y = b in place (partial pivoting); 0 ok, -1 singular */
int gl_solve_dense(int n, double *a, double *b);
/* the same for ncols right-hand sides at once: b is n x ncols, row-major */
int gl_solve_dense_multi(int n, double *a, double *b, int ncols);
/* 1 if v is inside parameter i's range, else 0 */
int gl_param_in_range(int i, double v);

#endif
