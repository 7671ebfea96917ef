/* A small C API to the generated model and the shared solver, for fast
 * parameter sweeps without an FMI importer (e.g. through Python's ctypes). */
#ifndef GL_SIMULATE_H
#define GL_SIMULATE_H
#include <stddef.h>

#if defined(_WIN32)
#define GL_EXPORT __declspec(dllexport)
#else
#define GL_EXPORT __attribute__((visibility("default")))
#endif

GL_EXPORT const char *gl_model_name(void);
/* sizes: 0 states, 1 discretes, 2 parameters, 3 outputs, 4 events, 5 modes */
GL_EXPORT int gl_size(int which);

/* Simulate from (t0, x0, d0, mode0) with parameters p until t_end or
 * max_events events.  d0 NULL: start values (a timer that starts at the start
 * time, gl_d_at_start_time, starts at t0); mode0 < 0: the start mode.
 * Per event k (< max_events) records its time ev_t[k], index ev_index[k],
 * the states before (ev_x_minus[k*nx..]) and after (ev_x_plus[k*nx..]) and
 * the discretes after (ev_d_plus[k*nd..]); any buffer may be NULL.
 * Writes the final state to x_final, d_final, mode_final (mode value),
 * t_final (NULL: not written) and counters stats[0..2] = accepted steps,
 * rejected steps, right-hand-side evaluations (NULL: not written).
 * Returns the number of events >= 0, or -1 on error (message in msg), -2 if
 * a parameter is outside its range.  *status: 0 reached t_end,
 * 1 max_events, 2 terminal event (fall). */
GL_EXPORT long gl_simulate(const double *p, const double *x0, const double *d0, int mode0, double t0, double t_end,
                           long max_events, double rtol, double atol, double *ev_t, int *ev_index,
                           double *ev_x_minus, double *ev_x_plus, double *ev_d_plus, double *x_final,
                           double *d_final, int *mode_final, double *t_final, long *stats, int *status,
                           char *msg, size_t msglen);
#endif
