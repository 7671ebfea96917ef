/* See gl_simulate.h. */
#include <stdio.h>
#include <string.h>
#include "gl_simulate.h"
#include "gl_solver.h"

const char *gl_model_name(void) { return GL_MODEL_NAME; }

int gl_size(int which)
{
    const int sizes[6] = {GL_NX, GL_ND, GL_NP, GL_NOUT, GL_NEV, GL_NMODES};
    return which >= 0 && which < 6 ? sizes[which] : -1;
}

typedef struct {
    long n, cap;
    double *ev_t, *ev_x_minus, *ev_x_plus, *ev_d_plus;
    int *ev_index;
} recorder;

static void record(void *user, int ev, int mode_before, const double *x_minus, const double *d_minus,
                   const gl_state *after)
{
    recorder *r = user;
    (void)mode_before; (void)d_minus;
    if (r->n < r->cap) {
        if (r->ev_t) r->ev_t[r->n] = after->t;
        if (r->ev_index) r->ev_index[r->n] = ev;
        if (r->ev_x_minus) memcpy(r->ev_x_minus + r->n * GL_NX, x_minus, GL_NX * sizeof(double));
        if (r->ev_x_plus) memcpy(r->ev_x_plus + r->n * GL_NX, after->x, GL_NX * sizeof(double));
        if (r->ev_d_plus && GL_ND > 0) memcpy(r->ev_d_plus + r->n * GL_ND, after->d, GL_ND * sizeof(double));
    }
    r->n++;
}

long gl_simulate(const double *p, const double *x0, const double *d0, int mode0, double t0, double t_end,
                 long max_events, double rtol, double atol, double *ev_t, int *ev_index,
                 double *ev_x_minus, double *ev_x_plus, double *ev_d_plus, double *x_final,
                 double *d_final, int *mode_final, double *t_final, long *stats, int *status,
                 char *msg, size_t msglen)
{
    gl_state s;
    recorder r = {0, max_events < 0 ? 0 : max_events, ev_t, ev_x_minus, ev_x_plus, ev_d_plus, ev_index};
    char local[256];
    if (!msg) { msg = local; msglen = sizeof local; }
    msg[0] = 0;
    if (!(t_end >= t0)) {
        snprintf(msg, msglen, "gl_simulate: t_end = %.17g < t0 = %.17g", t_end, t0);
        return -1;
    }
    int rc = gl_start(&s, p, x0, d0, mode0, t0, rtol, atol, msg, msglen);
    if (rc) return rc;
    int st = gl_advance(&s, t_end, max_events, record, &r, msg, msglen);
    if (st == GL_ERROR) return -1;
    if (x_final) memcpy(x_final, s.x, GL_NX * sizeof(double));
    if (d_final && GL_ND > 0) memcpy(d_final, s.d, GL_ND * sizeof(double));
    if (mode_final) *mode_final = gl_mode_values[s.mode];
    if (t_final) *t_final = s.t;
    if (stats) { stats[0] = s.n_steps; stats[1] = s.n_rejected; stats[2] = s.n_rhs; }
    if (status) *status = st;
    return r.n;
}
