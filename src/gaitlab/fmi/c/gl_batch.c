/* Batches of runs and Poincare maps with the variational equations (see gl_simulate.h).
 *
 * The tangent Z = d(x, d)/d(x0, d0) (nz x nz, nz = nx + nd) obeys dZ/dt = [df/d(x, d); 0] Z
 * along the flow (the discretes are constant there), integrated by the solver's own steps.
 * At an event of indicator g at time tau with reset (x+, d+) = R(x-, d-, tau), the time's
 * gradient is dtau/dz0 = -(dg/dz Z-) / (dg/dx f- + dg/dt), so that
 *   the map to the event's post state:  P = dR/dz Z- + (dR/dz F- + dR/dt) dtau/dz0,
 *   the tangent just after it:           Z+ = P - F+ dtau/dz0 = S Z-,
 *   S = dR/dz + (F+ - dR/dz F- - dR/dt) dg/dz / (dg/dz F- + dg/dt),
 * with F = (f, 0) the flow of (x, d) before and after.  Without a time dependence this is the
 * usual saltation matrix; a time-based event (dg/dx = 0) has dtau/dz0 from its timers alone.
 * tests/test_capi_batch.py checks both against finite differences of the Python reference. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "gl_simulate.h"
#include "gl_solver.h"
#include "gl_jacobian.h"

#define GL_NZ (GL_NX + GL_ND)

static int check_params(long n, const double *p, long p_stride, char *msg, size_t msglen)
{
    for (long i = 0; i < n; i++)
        for (int j = 0; j < GL_NP; j++) {
            double v = p[i * p_stride + j];
            if (!gl_param_in_range(j, v)) {
                snprintf(msg, msglen, "run %ld: parameter %s = %.17g is outside its valid range %s", i,
                         gl_params[j].name, v, gl_params[j].range);
                return -2;
            }
        }
    return 0;
}

static int check_batch(long n, const double *p, long p_stride, const double *x0, long x_stride, long d_stride,
                       char *msg, size_t msglen)
{
    if (n < 0 || !p || !x0 || p_stride < 0 || x_stride < 0 || d_stride < 0) {
        snprintf(msg, msglen, "n = %ld must be >= 0, p and x0 non-null and the strides >= 0", n);
        return -1;
    }
    return check_params(n, p, p_stride, msg, msglen);
}

/* the first failure of a batch keeps its message, prefixed with its run */
static void note_failure(long *failed, long i, const char *why, char *msg, size_t msglen)
{
    if ((*failed)++ == 0) snprintf(msg, msglen, "run %ld: %s", i, why);
}

long gl_simulate_batch(long n, const double *p, long p_stride, const double *x0, long x_stride,
                       const double *d0, long d_stride, int mode0, double t0, double t_end, long max_events,
                       double rtol, double atol, double *ev_t, int *ev_index, double *ev_x_minus,
                       double *ev_x_plus, double *ev_d_plus, long *n_events, double *x_final,
                       double *d_final, int *mode_final, double *t_final, int *status, long *stats,
                       char *msg, size_t msglen)
{
    char local[256], one[256];
    if (!msg) { msg = local; msglen = sizeof local; }
    msg[0] = 0;
    int rc = check_batch(n, p, p_stride, x0, x_stride, d_stride, msg, msglen);
    if (rc) return rc;
    if (max_events < 1 || !n_events || !status) {
        snprintf(msg, msglen, "gl_simulate_batch: max_events = %ld must be >= 1; n_events and status non-null",
                 max_events);
        return -1;
    }
    long failed = 0;
    const long m = max_events;
#define AT(buf, width) ((buf) ? (buf) + i * m * (width) : NULL)
#define ROW(buf, width) ((buf) ? (buf) + i * (width) : NULL)
    for (long i = 0; i < n; i++) {
        long k = gl_simulate(p + i * p_stride, x0 + i * x_stride, d0 ? d0 + i * d_stride : NULL, mode0, t0, t_end,
                             m, rtol, atol, AT(ev_t, 1), AT(ev_index, 1), AT(ev_x_minus, GL_NX),
                             AT(ev_x_plus, GL_NX), AT(ev_d_plus, GL_ND), ROW(x_final, GL_NX), ROW(d_final, GL_ND),
                             ROW(mode_final, 1), ROW(t_final, 1), ROW(stats, 3), status + i, one, sizeof one);
        if (k < 0) { status[i] = -1; n_events[i] = 0; note_failure(&failed, i, one, msg, msglen); continue; }
        n_events[i] = k < m ? k : m;
    }
#undef AT
#undef ROW
    return failed;
}

/* one Poincare run's bookkeeping: the crossing count and, with a tangent, the variational state */
typedef struct {
    gl_tangent tg;
    double Z[GL_NZ * GL_NZ], Zn[GL_NZ * GL_NZ], kz[6 * GL_NZ * GL_NZ], zs[GL_NZ * GL_NZ];
    const unsigned char *section;
    long k, found;
    int with_tangent, failed;
    double t_cross, x_minus[GL_NX1];
    double *jac, *jac_minus, *dt_dz;  /* written at the k-th crossing */
    char why[256];
} crossing;

static int tangent_rhs(gl_tangent *tg, const gl_state *s, double t, const double *y, const double *fy,
                       const double *Z, double *dZ, char *msg, size_t msglen)
{
    double J[GL_NX1 * GL_NZ], mass[GL_NX1 * GL_NX1];
    (void)tg;
    memset(dZ, 0, GL_NZ * GL_NZ * sizeof(double));
    if (s->terminated) return 0;  /* frozen after a fall */
    int has_mass = gl_flow_jac(s->mode, t, y, s->d, s->p, fy, J, mass);
    if (has_mass == -2) {
        snprintf(msg, msglen, "the flow of mode %d of %s is not smooth (it switches without an event): "
                 "no variational equations", gl_mode_values[s->mode], GL_MODEL_NAME);
        return -1;
    }
    if (has_mass < 0 || (has_mass && gl_solve_dense_multi(GL_NX, mass, J, GL_NZ))) {
        snprintf(msg, msglen, "flow Jacobian failed at t=%.17g in mode %d", t, gl_mode_values[s->mode]);
        return -1;
    }
    for (int r = 0; r < GL_NX; r++)
        for (int q = 0; q < GL_NZ; q++) {
            double a = J[r * GL_NZ + q];
            if (a == 0.0) continue;
            for (int c = 0; c < GL_NZ; c++) dZ[r * GL_NZ + c] += a * Z[q * GL_NZ + c];
        }
    return 0;
}

/* dx/dt in a given mode with given discretes (the flow before or after an event) */
static int flow_in(const gl_state *like, int mode, double t, const double *x, const double *d, double *f,
                   char *msg, size_t msglen)
{
    gl_state tmp = *like;
    tmp.mode = mode;
    tmp.terminated = 0;
    memcpy(tmp.d, d, sizeof tmp.d);
    return gl_derivatives(&tmp, t, x, f, msg, msglen);
}

/* the saltation step of the comment at the top, with the k-th crossing's outputs */
static void saltation(crossing *c, int ev, int mode_before, const double *xm, const double *dm, const gl_state *a)
{
    enum { NZ = GL_NZ, W = GL_NZ + 1 };
    double fm[GL_NX1], fp[GL_NX1] = {0}, g[W], R[NZ * W], tau[NZ], rf[NZ], P[NZ * NZ];
    const double t = a->t;
    if (flow_in(a, mode_before, t, xm, dm, fm, c->why, sizeof c->why)
        || (!a->terminated && flow_in(a, a->mode, t, a->x, a->d, fp, c->why, sizeof c->why))) { c->failed = 1; return; }
    gl_indicator_grad(ev, t, xm, dm, a->p, g);
    gl_reset_jac(ev, t, xm, dm, a->p, R);
    double den = g[NZ];
    for (int i = 0; i < GL_NX; i++) den += g[i] * fm[i];
    if (!(fabs(den) > 0.0) || !isfinite(den)) {
        snprintf(c->why, sizeof c->why, "event %s at t=%.17g is grazing (dg/dt = %g): no saltation matrix",
                 gl_event_names[ev], t, den);
        c->failed = 1;
        return;
    }
    for (int col = 0; col < NZ; col++) {
        double w = 0.0;
        for (int q = 0; q < NZ; q++) w += g[q] * c->Z[q * NZ + col];
        tau[col] = -w / den;
    }
    for (int r = 0; r < NZ; r++) {
        rf[r] = R[r * W + NZ];
        for (int q = 0; q < GL_NX; q++) rf[r] += R[r * W + q] * fm[q];
        for (int col = 0; col < NZ; col++) {
            double v = rf[r] * tau[col];
            for (int q = 0; q < NZ; q++) v += R[r * W + q] * c->Z[q * NZ + col];
            P[r * NZ + col] = v;
        }
    }
    if (c->found == c->k) {
        memcpy(c->jac, P, sizeof P);
        if (c->dt_dz) memcpy(c->dt_dz, tau, sizeof tau);
        if (c->jac_minus)
            for (int r = 0; r < NZ; r++)
                for (int col = 0; col < NZ; col++)
                    c->jac_minus[r * NZ + col] = c->Z[r * NZ + col] + (r < GL_NX ? fm[r] * tau[col] : 0.0);
    }
    for (int r = 0; r < NZ; r++)
        for (int col = 0; col < NZ; col++) c->Z[r * NZ + col] = P[r * NZ + col] - (r < GL_NX ? fp[r] : 0.0) * tau[col];
}

static void on_event(void *user, int ev, int mode_before, const double *xm, const double *dm, const gl_state *after)
{
    crossing *c = user;
    if (c->section[ev] && ++c->found == c->k) {
        c->t_cross = after->t;
        memcpy(c->x_minus, xm, GL_NX * sizeof(double));
    }
    if (c->with_tangent && !c->failed) saltation(c, ev, mode_before, xm, dm, after);
}

long gl_poincare_batch(long n, const double *p, long p_stride, const double *x0, long x_stride,
                       const double *d0, long d_stride, int mode0, double t0, const int *section,
                       int n_section, long k, double max_interval, double t_end, double rtol, double atol,
                       double *t_out, double *x_out, double *x_minus_out, double *d_out, int *mode_out,
                       int *status, double *jac, double *jac_minus, double *dt_dz, long *stats,
                       char *msg, size_t msglen)
{
    char local[256];
    unsigned char mask[GL_NEV1] = {0};
    if (!msg) { msg = local; msglen = sizeof local; }
    msg[0] = 0;
    int rc = check_batch(n, p, p_stride, x0, x_stride, d_stride, msg, msglen);
    if (rc) return rc;
    if (k < 1 || !section || n_section < 1 || !status || !t_out || !x_out
        || !(max_interval > 0.0 || isfinite(t_end)) || !(t_end > t0)) {
        snprintf(msg, msglen, "gl_poincare_batch: k = %ld must be >= 1, the section non-empty, status, t_out and "
                 "x_out non-null, max_interval > 0 or t_end finite, t_end = %.17g > t0", k, t_end);
        return -1;
    }
    for (int j = 0; j < n_section; j++) {
        if (section[j] < 0 || section[j] >= GL_NEV) {
            snprintf(msg, msglen, "section event %d is not an event index of %s: valid 0..%d", section[j],
                     GL_MODEL_NAME, GL_NEV - 1);
            return -1;
        }
        mask[section[j]] = 1;
    }
    long failed = 0;
    for (long i = 0; i < n; i++) {
        gl_state s;
        crossing c;
        memset(&c, 0, sizeof c);
        c.section = mask;
        c.k = k;
        c.with_tangent = jac != NULL;
        c.jac = jac ? jac + i * GL_NZ * GL_NZ : NULL;
        c.jac_minus = jac && jac_minus ? jac_minus + i * GL_NZ * GL_NZ : NULL;
        c.dt_dz = jac && dt_dz ? dt_dz + i * GL_NZ : NULL;
        c.tg = (gl_tangent){GL_NZ * GL_NZ, c.Z, c.Zn, c.kz, c.zs, tangent_rhs, &c};
        for (int q = 0; q < GL_NZ; q++) c.Z[q * GL_NZ + q] = 1.0;
        int st = gl_start(&s, p + i * p_stride, x0 + i * x_stride, d0 ? d0 + i * d_stride : NULL, mode0, t0, rtol,
                          atol, c.why, sizeof c.why);
        if (st == 0)
            st = gl_advance_crossings(&s, c.with_tangent ? &c.tg : NULL, mask, k, max_interval, t_end, on_event, &c,
                                      c.why, sizeof c.why);
        if (st < 0 || c.failed) {
            status[i] = -1;
            note_failure(&failed, i, c.why, msg, msglen);
            continue;
        }
        status[i] = st;
        t_out[i] = st == GL_MAX_EVENTS ? c.t_cross : s.t;
        memcpy(x_out + i * GL_NX, s.x, GL_NX * sizeof(double));
        if (x_minus_out) memcpy(x_minus_out + i * GL_NX, st == GL_MAX_EVENTS ? c.x_minus : s.x, GL_NX * sizeof(double));
        if (d_out && GL_ND > 0) memcpy(d_out + i * GL_ND, s.d, GL_ND * sizeof(double));
        if (mode_out) mode_out[i] = gl_mode_values[s.mode];
        if (stats) { stats[3 * i] = s.n_steps; stats[3 * i + 1] = s.n_rejected; stats[3 * i + 2] = s.n_rhs; }
    }
    return failed;
}
