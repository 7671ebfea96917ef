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

/* ---- batches: n runs in one call, no caller code between steps or events (gl_batch.c: the C API
 * library; not compiled into the FMUs).  Run i starts from p + i p_stride, x0 + i x_stride and
 * d0 + i d_stride (a stride 0 gives every run the same vector; d0 NULL: start values, a timer at t0),
 * with the same mode0, t0 and tolerances.  Every parameter vector is range-checked before any run:
 * -2 and msg naming run, value and range.  Otherwise the return value is the number of runs that
 * failed (status -1, the first failure's message in msg), or -1 for bad arguments. */

/* gl_simulate for each run; run i's events go to slots [i max_events, (i + 1) max_events) of the
 * event buffers (times, indices, x before and after, d after; any may be NULL), its event count to
 * n_events[i], its end to x_final[i nx..], d_final[i nd..], mode_final[i], t_final[i], its status
 * (0 t_end, 1 max_events, 2 terminal, -1 error) to status[i] and counters to stats[3 i..] */
GL_EXPORT long gl_simulate_batch(long n, const double *p, long p_stride, const double *x0, long x_stride,
                                 const double *d0, long d_stride, int mode0, double t0, double t_end, long max_events,
                                 double rtol, double atol, double *ev_t, int *ev_index, double *ev_x_minus,
                                 double *ev_x_plus, double *ev_d_plus, long *n_events, double *x_final,
                                 double *d_final, int *mode_final, double *t_final, int *status, long *stats,
                                 char *msg, size_t msglen);

/* Poincare map: from each start, run to the k-th firing of an event of the section (the n_section
 * event indices in `section`), each event within max_interval of the previous one (<= 0: none)
 * and before t_end (one of the two finite).  Writes per run the time of that crossing t_out[i], the
 * states and discretes just after it (x_out, d_out; x_minus_out: the states just before it), the
 * mode value after it, status[i] (1 reached, 2 terminal, 3 no event within max_interval or
 * before t_end, -1 error) and stats[3 i..].
 * jac (NULL: none) requests the variational equations: with nz = nx + nd, jac[i nz nz..] is
 * d(x+, d+)/d(x0, d0) at the crossing (row-major, its time varying with the start), jac_minus
 * (NULL: not written) the same of (x-, d-) and dt_dz[i nz..] the crossing time's gradient.  The
 * tangent follows the state's own steps (the step-size control stays on the state); at every
 * event the saltation matrix maps it across (gl_batch.c); a flow that is not smooth (codegen's
 * smooth_flow) makes the run fail with a message. */
GL_EXPORT long gl_poincare_batch(long n, const double *p, long p_stride, const double *x0, long x_stride,
                                 const double *d0, long d_stride, int mode0, double t0, const int *section,
                                 int n_section, long k, double max_interval, double t_end, double rtol, double atol,
                                 double *t_out, double *x_out, double *x_minus_out, double *d_out, int *mode_out,
                                 int *status, double *jac, double *jac_minus, double *dt_dz, long *stats,
                                 char *msg, size_t msglen);
#endif
