/* Dormand-Prince 5(4) with the 4th-order continuous extension (Hairer, Norsett,
 * Wanner, Solving ODEs I, II.6) and event location by the Illinois variant of
 * regula falsi on the dense output.  See gl_solver.h. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <float.h>
#include "gl_solver.h"

/* Butcher tableau of DOPRI5 */
static const double C2 = 1.0 / 5, C3 = 3.0 / 10, C4 = 4.0 / 5, C5 = 8.0 / 9;
static const double A21 = 1.0 / 5;
static const double A31 = 3.0 / 40, A32 = 9.0 / 40;
static const double A41 = 44.0 / 45, A42 = -56.0 / 15, A43 = 32.0 / 9;
static const double A51 = 19372.0 / 6561, A52 = -25360.0 / 2187, A53 = 64448.0 / 6561, A54 = -212.0 / 729;
static const double A61 = 9017.0 / 3168, A62 = -355.0 / 33, A63 = 46732.0 / 5247, A64 = 49.0 / 176,
                    A65 = -5103.0 / 18656;
static const double A71 = 35.0 / 384, A73 = 500.0 / 1113, A74 = 125.0 / 192, A75 = -2187.0 / 6784,
                    A76 = 11.0 / 84;
/* error estimate: 5th- minus 4th-order weights */
static const double E1 = 71.0 / 57600, E3 = -71.0 / 16695, E4 = 71.0 / 1920, E5 = -17253.0 / 339200,
                    E6 = 22.0 / 525, E7 = -1.0 / 40;
/* dense output */
static const double D1 = -12715105075.0 / 11282082432, D3 = 87487479700.0 / 32700410799,
                    D4 = -10690763975.0 / 1880347072, D5 = 701980252875.0 / 199316789632,
                    D6 = -1453857185.0 / 822651844, D7 = 69997945.0 / 29380423;

int gl_param_in_range(int i, double v)
{
    const gl_param_info *q = &gl_params[i];
    if (isnan(v)) return 0;
    return !(q->has_min && v < q->min) && !(q->has_max && v > q->max);
}

void gl_init(gl_state *s)
{
    memset(s, 0, sizeof *s);
    memcpy(s->x, gl_x_start, sizeof s->x);
    memcpy(s->x_after_event, gl_x_start, sizeof s->x);
    memcpy(s->d, gl_d_start, sizeof s->d);
    for (int i = 0; i < GL_NP; i++) s->p[i] = gl_params[i].start;
    s->mode = gl_start_mode;
    s->last_event = -1;
    s->rtol = GL_DEFAULT_TOLERANCE;
    s->atol = GL_DEFAULT_TOLERANCE;
    s->event_tol = GL_EVENT_TOL;
    s->hmax = GL_MAX_STEP;  /* the model's max_step: no pair of zero crossings is stepped over */
}

int gl_solve_dense(int n, double *a, double *b) { return gl_solve_dense_multi(n, a, b, 1); }

int gl_solve_dense_multi(int n, double *a, double *b, int nc)
{
    for (int k = 0; k < n; k++) {
        int piv = k;
        for (int r = k + 1; r < n; r++)
            if (fabs(a[r * n + k]) > fabs(a[piv * n + k])) piv = r;
        if (a[piv * n + k] == 0.0 || !isfinite(a[piv * n + k])) return -1;
        if (piv != k) {
            for (int c = 0; c < n; c++) {
                double tmp = a[k * n + c]; a[k * n + c] = a[piv * n + c]; a[piv * n + c] = tmp;
            }
            for (int j = 0; j < nc; j++) {
                double tmp = b[k * nc + j]; b[k * nc + j] = b[piv * nc + j]; b[piv * nc + j] = tmp;
            }
        }
        for (int r = k + 1; r < n; r++) {
            double f = a[r * n + k] / a[k * n + k];
            if (f == 0.0) continue;
            for (int c = k; c < n; c++) a[r * n + c] -= f * a[k * n + c];
            for (int j = 0; j < nc; j++) b[r * nc + j] -= f * b[k * nc + j];
        }
    }
    for (int k = n - 1; k >= 0; k--)
        for (int j = 0; j < nc; j++) {
            double sum = b[k * nc + j];
            for (int c = k + 1; c < n; c++) sum -= a[k * n + c] * b[c * nc + j];
            b[k * nc + j] = sum / a[k * n + k];
        }
    return 0;
}

int gl_derivatives(const gl_state *s, double t, const double *x, double *dx, char *msg, size_t msglen)
{
    double mass[GL_NX1 * GL_NX1];
    if (s->terminated) {
        for (int i = 0; i < GL_NX; i++) dx[i] = 0.0;
        return 0;
    }
    int has_mass = gl_flow(s->mode, t, x, s->d, s->p, dx, mass);
    if (has_mass < 0) {
        if (msg) snprintf(msg, msglen, "invalid mode index %d", s->mode);
        return -1;
    }
    if (has_mass && gl_solve_dense(GL_NX, mass, dx) != 0) {
        if (msg) snprintf(msg, msglen, "singular mass matrix at t=%.17g in mode %d", t, gl_mode_values[s->mode]);
        return -1;
    }
    for (int i = 0; i < GL_NX; i++)
        if (!isfinite(dx[i])) {
            if (msg) snprintf(msg, msglen, "non-finite derivative of state %d at t=%.17g", i, t);
            return -1;
        }
    return 0;
}

void gl_update_indicators(gl_state *s)
{
    gl_indicators(s->t, s->x, s->d, s->p, s->z);
    for (int i = 0; i < GL_NEV; i++) s->armed[i] = s->z[i] > 0.0;
}

int gl_pending_event(const gl_state *s)
{
    double z[GL_NEV1], g[GL_NEV1];
    if (s->terminated || GL_NEV == 0) return -1;
    gl_indicators(s->t, s->x, s->d, s->p, z);
    gl_guards(s->t, s->x, s->d, s->p, g);
    int best = -1;
    for (int i = 0; i < GL_NEV; i++) {
        if (!gl_event_active[s->mode][i] || !s->armed[i] || z[i] > 0.0 || !(g[i] > 0.0)) continue;
        if (best < 0 || z[i] < z[best]) best = i;  /* deepest crossing first */
    }
    return best;
}

int gl_fire(gl_state *s, int ev, gl_event_fn cb, void *user)
{
    double xm[GL_NX1], dm[GL_ND1];
    int mode_before = s->mode;
    memcpy(xm, s->x, sizeof xm);
    memcpy(dm, s->d, sizeof dm);
    gl_reset(ev, s->t, xm, dm, s->p, s->x, s->d);
    if (gl_event_next_mode[ev] >= 0) s->mode = gl_event_next_mode[ev];
    s->event_count++;
    s->last_event_time = s->t;
    s->last_event = ev;
    memcpy(s->x_after_event, s->x, sizeof s->x);
    s->h = 0.0;
    s->k0_valid = 0;
    if (gl_event_terminal[ev]) s->terminated = 1;
    gl_update_indicators(s);
    for (int i = 0; i < GL_NEV && !s->terminated; i++)
        if (gl_event_active[s->mode][i] && !s->armed[i]) { s->unarmed_resets++; break; }
    if (cb) cb(user, ev, mode_before, xm, dm, s);
    return s->terminated ? GL_TERMINAL : GL_OK;
}

/* the tableau's rows as arrays, for the tangent's stages (x's are written out above) */
static const double A_ROW[6][5] = {{0}, {A21}, {A31, A32}, {A41, A42, A43}, {A51, A52, A53, A54},
                                   {A61, A62, A63, A64, A65}};
static const double B_ROW[6] = {A71, 0.0, A73, A74, A75, A76};

/* stage i of the tangent at the stage point (t, y) with dy/dt = fy: kz_i = rhs(t, y, Z + h sum a_ij kz_j) */
static int tangent_stage(gl_tangent *tg, const gl_state *s, int i, double t, const double *y, const double *fy,
                         double h, char *msg, size_t msglen)
{
    if (!tg) return 0;
    const int n = tg->n;
    for (int q = 0; q < n; q++) {
        double acc = 0.0;
        for (int j = 0; j < i; j++) acc += A_ROW[i][j] * tg->kz[j * n + q];
        tg->zs[q] = tg->Z[q] + h * acc;
    }
    return tg->rhs(tg, s, t, y, fy, tg->zs, tg->kz + i * n, msg, msglen);
}

static void tangent_end(gl_tangent *tg, double h)
{
    if (!tg) return;
    for (int q = 0; q < tg->n; q++) {
        double acc = 0.0;
        for (int j = 0; j < 6; j++) acc += B_ROW[j] * tg->kz[j * tg->n + q];
        tg->Zn[q] = tg->Z[q] + h * acc;
    }
}

/* one DOPRI5 step of size h from (t, x) with k[0] = f(t, x); writes the
 * solution xn, k[1..6] (k[6] = f(t + h, xn)) and returns the scaled error;
 * with a tangent, also its value at t + h in tg->Zn */
static int rk_step(const gl_state *s, gl_tangent *tg, double t, const double *x, double h, double k[7][GL_NX1],
                   double *xn, double *err, char *msg, size_t msglen)
{
    double y[GL_NX1];
    const int n = GL_NX;
    if (tangent_stage(tg, s, 0, t, x, k[0], h, msg, msglen)) return -1;
    for (int i = 0; i < n; i++) y[i] = x[i] + h * A21 * k[0][i];
    if (gl_derivatives(s, t + C2 * h, y, k[1], msg, msglen)) return -1;
    if (tangent_stage(tg, s, 1, t + C2 * h, y, k[1], h, msg, msglen)) return -1;
    for (int i = 0; i < n; i++) y[i] = x[i] + h * (A31 * k[0][i] + A32 * k[1][i]);
    if (gl_derivatives(s, t + C3 * h, y, k[2], msg, msglen)) return -1;
    if (tangent_stage(tg, s, 2, t + C3 * h, y, k[2], h, msg, msglen)) return -1;
    for (int i = 0; i < n; i++) y[i] = x[i] + h * (A41 * k[0][i] + A42 * k[1][i] + A43 * k[2][i]);
    if (gl_derivatives(s, t + C4 * h, y, k[3], msg, msglen)) return -1;
    if (tangent_stage(tg, s, 3, t + C4 * h, y, k[3], h, msg, msglen)) return -1;
    for (int i = 0; i < n; i++) y[i] = x[i] + h * (A51 * k[0][i] + A52 * k[1][i] + A53 * k[2][i] + A54 * k[3][i]);
    if (gl_derivatives(s, t + C5 * h, y, k[4], msg, msglen)) return -1;
    if (tangent_stage(tg, s, 4, t + C5 * h, y, k[4], h, msg, msglen)) return -1;
    for (int i = 0; i < n; i++)
        y[i] = x[i] + h * (A61 * k[0][i] + A62 * k[1][i] + A63 * k[2][i] + A64 * k[3][i] + A65 * k[4][i]);
    if (gl_derivatives(s, t + h, y, k[5], msg, msglen)) return -1;
    if (tangent_stage(tg, s, 5, t + h, y, k[5], h, msg, msglen)) return -1;
    tangent_end(tg, h);
    for (int i = 0; i < n; i++)
        xn[i] = x[i] + h * (A71 * k[0][i] + A73 * k[2][i] + A74 * k[3][i] + A75 * k[4][i] + A76 * k[5][i]);
    if (gl_derivatives(s, t + h, xn, k[6], msg, msglen)) return -1;
    double sum = 0.0;
    for (int i = 0; i < n; i++) {
        double e = h * (E1 * k[0][i] + E3 * k[2][i] + E4 * k[3][i] + E5 * k[4][i] + E6 * k[5][i] + E7 * k[6][i]);
        double sc = s->atol + s->rtol * fmax(fabs(x[i]), fabs(xn[i]));
        sum += (e / sc) * (e / sc);
    }
    *err = n > 0 ? sqrt(sum / n) : 0.0;
    return isfinite(*err) ? 0 : -1;
}

typedef struct { double r[5][GL_NX1]; } dense_t;

static void dense_setup(dense_t *dn, const double *x, const double *xn, double h, double k[7][GL_NX1])
{
    for (int i = 0; i < GL_NX; i++) {
        double ydiff = xn[i] - x[i], bspl = h * k[0][i] - ydiff;
        dn->r[0][i] = x[i];
        dn->r[1][i] = ydiff;
        dn->r[2][i] = bspl;
        dn->r[3][i] = ydiff - h * k[6][i] - bspl;
        dn->r[4][i] = h * (D1 * k[0][i] + D3 * k[2][i] + D4 * k[3][i] + D5 * k[4][i] + D6 * k[5][i] + D7 * k[6][i]);
    }
}

static void dense_eval(const dense_t *dn, double theta, double *y)
{
    double th1 = 1.0 - theta;
    for (int i = 0; i < GL_NX; i++)
        y[i] = dn->r[0][i] + theta * (dn->r[1][i] + th1 * (dn->r[2][i] + theta * (dn->r[3][i] + th1 * dn->r[4][i])));
}

static double indicator_at(const gl_state *s, const dense_t *dn, double t, double h, double theta, int ev)
{
    double y[GL_NX1], z[GL_NEV1];
    dense_eval(dn, theta, y);
    gl_indicators(t + theta * h, y, s->d, s->p, z);
    return z[ev];
}

/* first downward crossing of indicator ev in the step; returns theta (the
 * first point of the located bracket with z <= 0) or -1 if none */
static double locate(const gl_state *s, const dense_t *dn, double t, double h, int ev, double z0, double z1)
{
    enum { NSUB = 4 };
    double a = 0.0, za = z0, b = -1.0, zb = 0.0;
    for (int j = 1; j <= NSUB; j++) {  /* sub-sample: catch a dip and return within a step */
        double th = (double)j / NSUB, zt = j == NSUB ? z1 : indicator_at(s, dn, t, h, th, ev);
        if (za > 0.0 && zt <= 0.0) { b = th; zb = zt; break; }
        a = th; za = zt;
    }
    if (b < 0.0) return -1.0;
    double tol = s->event_tol / fabs(h);
    int side = 0;
    for (int it = 0; it < 200 && (b - a) > tol; it++) {
        double m = (a * zb - b * za) / (zb - za);  /* regula falsi, Illinois weighting */
        if (!(m > a && m < b)) m = 0.5 * (a + b);
        double zm = indicator_at(s, dn, t, h, m, ev);
        if (zm > 0.0) {
            a = m; za = zm;
            if (side == 1) zb *= 0.5;
            side = 1;
        } else {
            b = m; zb = zm;
            if (side == -1) za *= 0.5;
            side = -1;
        }
    }
    return b;
}

static double initial_step(const gl_state *s, const double *f, double span)
{
    double d0 = 0.0, d1 = 0.0;
    for (int i = 0; i < GL_NX; i++) {
        double sc = s->atol + s->rtol * fabs(s->x[i]);
        d0 += (s->x[i] / sc) * (s->x[i] / sc);
        d1 += (f[i] / sc) * (f[i] / sc);
    }
    double h = (d0 < 1e-10 || d1 < 1e-10) ? 1e-6 : 0.01 * sqrt(d0 / d1);
    h = fmin(h, 1e-3 * fmax(span, 1e-3));
    return fmax(h, 1e-10);
}

int gl_advance(gl_state *s, double t_end, long max_events, gl_event_fn cb, void *user, char *msg, size_t msglen)
{
    return gl_advance_tangent(s, NULL, t_end, max_events, cb, user, msg, msglen);
}

int gl_advance_tangent(gl_state *s, gl_tangent *tg, double t_end, long max_events, gl_event_fn cb, void *user,
                       char *msg, size_t msglen)
{
    double k[7][GL_NX1], xn[GL_NX1], zn[GL_NEV1];
    int have_k0 = 0;
    long events_here = 0;
    if (s->terminated) { if (t_end > s->t) s->t = t_end; return GL_TERMINAL; }
    while (s->t < t_end) {
        if (!have_k0 && s->k0_valid && s->k0_t == s->t) {
            memcpy(k[0], s->k0, sizeof k[0]);
            have_k0 = 1;
        }
        if (!have_k0) {
            if (gl_derivatives(s, s->t, s->x, k[0], msg, msglen)) return GL_ERROR;
            s->n_rhs++;
            have_k0 = 1;
        }
        if (s->h <= 0.0) s->h = initial_step(s, k[0], t_end - s->t);
        double h = s->h;
        if (s->hmax > 0.0 && h > s->hmax) h = s->hmax;
        int last = 0;
        if (s->t + h >= t_end || t_end - (s->t + h) < 1e-12 * fmax(1.0, fabs(t_end))) { h = t_end - s->t; last = 1; }
        double err;
        if (rk_step(s, tg, s->t, s->x, h, k, xn, &err, msg, msglen)) return GL_ERROR;
        s->n_rhs += 6;
        double fac = err > 0.0 ? 0.9 * pow(err, -0.2) : 5.0;
        if (err > 1.0) {
            s->n_rejected++;
            s->h = h * fmax(0.2, fac);
            if (s->h < 1e-14 * fmax(1.0, fabs(s->t))) {
                if (msg) snprintf(msg, msglen, "step size underflow at t=%.17g", s->t);
                return GL_ERROR;
            }
            continue;
        }
        s->n_steps++;
        double h_next = h * fmin(5.0, fmax(0.2, fac));
        gl_indicators(s->t + h, xn, s->d, s->p, zn);
        /* earliest guarded-in downward crossing in this step */
        dense_t dn;
        int have_dense = 0, ev = -1;
        double th_ev = 2.0;
        for (int i = 0; i < GL_NEV; i++) {
            if (!gl_event_active[s->mode][i] || !s->armed[i]) continue;
            if (!have_dense) { dense_setup(&dn, s->x, xn, h, k); have_dense = 1; }
            double th = locate(s, &dn, s->t, h, i, s->z[i], zn[i]);
            if (th < 0.0 || th >= th_ev) continue;
            double y[GL_NX1], g[GL_NEV1];
            dense_eval(&dn, th, y);
            gl_guards(s->t + th * h, y, s->d, s->p, g);
            if (g[i] > 0.0) { ev = i; th_ev = th; }
        }
        if (ev < 0) {
            s->t = last ? t_end : s->t + h;
            memcpy(s->x, xn, sizeof xn);
            if (tg) memcpy(tg->Z, tg->Zn, tg->n * sizeof(double));
            memcpy(s->z, zn, sizeof zn);
            for (int i = 0; i < GL_NEV; i++) s->armed[i] = zn[i] > 0.0;
            memcpy(k[0], k[6], sizeof k[0]);
            memcpy(s->k0, k[6], sizeof s->k0);
            s->k0_t = s->t;
            s->k0_valid = 1;
            if (!last) s->h = h_next;
            continue;
        }
        /* the event: re-integrate exactly to its time (more accurate than the interpolant) */
        double he = th_ev * h, xe[GL_NX1], err_e;
        if (he > 0.0) {
            if (rk_step(s, tg, s->t, s->x, he, k, xe, &err_e, msg, msglen)) return GL_ERROR;
            s->n_rhs += 6;
            if (tg) memcpy(tg->Z, tg->Zn, tg->n * sizeof(double));
        } else {
            memcpy(xe, s->x, sizeof xe);
        }
        s->t = s->t + he;
        memcpy(s->x, xe, sizeof xe);
        int st = gl_fire(s, ev, cb, user);
        have_k0 = 0;
        s->h = h_next;
        events_here++;
        if (st == GL_TERMINAL) return GL_TERMINAL;
        if (max_events >= 0 && events_here >= max_events) return GL_MAX_EVENTS;
    }
    return GL_OK;
}

int gl_advance_crossings(gl_state *s, gl_tangent *tg, const unsigned char *section, long k, double max_interval,
                         double t_end, gl_event_fn cb, void *user, char *msg, size_t msglen)
{
    long found = 0;
    double t_last = s->t;
    while (found < k) {  /* one event per call: each interval ends its own time after the last event */
        double end = max_interval > 0.0 ? fmin(t_end, t_last + max_interval) : t_end;
        if (!(s->t < end)) return GL_NO_EVENT;
        int st = gl_advance_tangent(s, tg, end, 1, cb, user, msg, msglen);
        if (st == GL_ERROR || st == GL_TERMINAL) return st;
        if (st == GL_OK) return GL_NO_EVENT;
        t_last = s->t;
        if (!section || section[s->last_event]) found++;
    }
    return GL_MAX_EVENTS;
}

int gl_start(gl_state *s, const double *p, const double *x0, const double *d0, int mode0, double t0, double rtol,
             double atol, char *msg, size_t msglen)
{
    if (!p || !x0 || !(rtol > 0.0) || !(atol > 0.0) || !isfinite(t0)) {
        snprintf(msg, msglen, "null p or x0, a non-finite start time or a non-positive tolerance");
        return -1;
    }
    gl_init(s);
    for (int i = 0; i < GL_NP; i++) {
        if (!gl_param_in_range(i, p[i])) {
            snprintf(msg, msglen, "parameter %s = %.17g is outside its valid range %s", gl_params[i].name, p[i],
                     gl_params[i].range);
            return -2;
        }
        s->p[i] = p[i];
    }
    memcpy(s->x, x0, GL_NX * sizeof(double));
    if (d0 && GL_ND > 0) memcpy(s->d, d0, GL_ND * sizeof(double));
    for (int i = 0; i < GL_ND && !d0; i++)  /* the start value of a timer is the start time */
        if (gl_d_at_start_time[i]) s->d[i] = t0;
    if (mode0 >= 0) {
        int found = -1;
        for (int m = 0; m < GL_NMODES; m++) if (gl_mode_values[m] == mode0) found = m;
        if (found < 0) { snprintf(msg, msglen, "mode %d is not a mode of %s", mode0, GL_MODEL_NAME); return -1; }
        s->mode = found;
    }
    s->t = t0;
    s->rtol = rtol;
    s->atol = atol;
    gl_update_indicators(s);
    return 0;
}
