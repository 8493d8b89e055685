#include "sim.h"
#include "par.h"

#include "obsdef.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The /series columns are the observables of obsdef.h, in its order. */
#define SIM_SERIES_NAME_(id, name, meaning, units, how, where) name,
const char *const sim_series_names[SIM_NSERIES] = {OBSDEF_TABLE(SIM_SERIES_NAME_)};
#undef SIM_SERIES_NAME_
typedef char sim_series_names_match_obsdef[SIM_NSERIES == OBSDEF_COUNT ? 1 : -1];

/* Everything derived from the topology, after the mesh changed (a T1 or
 * a T2): the workspace's edge and slot tables and the neighbourhoods. */
static int refresh_topology(sim_t *s, char *err, int errlen)
{
    mech_update_topology(s->m, s->mw);
    if (s->p.align == ALIGN_NEIGHBOURS && nematic_neighbourhood_edges(s->nw, s->m, s->mw) != 0) {
        snprintf(err, (size_t)errlen, "out of memory");
        return SIM_ENOMEM;
    }
    return SIM_OK;
}

/* The same after this step's T1s and T2s, around the cells they changed
 * (the T1 pass's list and the T2 pass's); bit-identical to
 * refresh_topology (mech.h, canonical order). */
static int refresh_topology_local(sim_t *s, char *err, int errlen)
{
    const t1_ws_t *tw = s->tw;
    if (s->nt2_cells < 0) return refresh_topology(s, err, errlen);
    /* the T1 pass's list as it is when the T2 pass changed nothing (the
     * common step): joined with the T2 pass's only when there is one */
    const int *ch = tw->changed;
    int n = tw->nchanged + s->nt2_cells;
    if (s->nt2_cells > 0) {
        memcpy(s->topo_cells, tw->changed, sizeof(int) * (size_t)tw->nchanged);
        memcpy(s->topo_cells + tw->nchanged, s->t2_cells, sizeof(int) * (size_t)s->nt2_cells);
        ch = s->topo_cells;
    }
    if (mech_update_topology_local(s->m, s->mw, ch, n) != 0) {
        /* not T1s and T2s of those cells after all: everything was rebuilt */
        if (s->p.align == ALIGN_NEIGHBOURS && nematic_neighbourhood_edges(s->nw, s->m, s->mw) != 0) {
            snprintf(err, (size_t)errlen, "out of memory");
            return SIM_ENOMEM;
        }
        return SIM_OK;
    }
    if (s->p.align == ALIGN_NEIGHBOURS) nematic_neighbourhood_edges_cells(s->nw, s->m, s->mw, ch, n);
    return SIM_OK;
}

/* Cells the T2 pass changed, for refresh_topology_local. */
static void note_t2_cells(sim_t *s, const int *cells, int n)
{
    if (s->nt2_cells < 0) return;
    if (s->nt2_cells + n > SIM_T2_CELLS) {
        s->nt2_cells = -1;
        return;
    }
    memcpy(s->t2_cells + s->nt2_cells, cells, sizeof(int) * (size_t)n);
    s->nt2_cells += n;
}

sim_t *sim_create(const params_t *p, mesh_t *m, const double *Qxx, const double *Qxy, double t0,
                  long long t1_base)
{
    sim_t *s = calloc(1, sizeof *s);
    if (!s) return NULL;
    int N = m->N, V = m->V;
    s->p = *p;
    s->mp.Ka = p->Ka;
    s->mp.A0 = p->A0;
    s->mp.Kp = p->Kp;
    s->mp.P0 = p->P0;
    s->m = m;
    s->t0 = t0;
    s->t1_base = t1_base;
    s->mw = mech_ws_alloc(N, V);
    s->nw = nematic_ws_alloc(N);
    s->tw = t1_ws_alloc(V);
    s->Qxx = calloc((size_t)N, sizeof(double));
    s->Qxy = calloc((size_t)N, sizeof(double));
    s->dQxx = calloc((size_t)N, sizeof(double));
    s->dQxy = calloc((size_t)N, sizeof(double));
    s->sxx = calloc((size_t)N, sizeof(double));
    s->sxy = calloc((size_t)N, sizeof(double));
    s->syy = calloc((size_t)N, sizeof(double));
    s->fx = calloc((size_t)V, sizeof(double));
    s->fy = calloc((size_t)V, sizeof(double));
    s->topo_cells = malloc(sizeof(int) * (T1_CHANGED_ROOM(V) + SIM_T2_CELLS));
    s->t2cand = malloc(sizeof(int) * (size_t)N);
    if (!s->mw || !s->nw || !s->tw || !s->Qxx || !s->Qxy || !s->dQxx || !s->dQxy || !s->sxx ||
        !s->sxy || !s->syy || !s->fx || !s->fy || !s->topo_cells || !s->t2cand) {
        s->m = NULL; /* the caller keeps its mesh on failure */
        sim_free(s);
        return NULL;
    }
    if (Qxx) memcpy(s->Qxx, Qxx, sizeof(double) * (size_t)N);
    if (Qxy) memcpy(s->Qxy, Qxy, sizeof(double) * (size_t)N);
    s->mw->threads = s->nw->threads = s->tw->threads = p->threads;
    s->mw->simd = simd_effective((simd_level_t)p->simd);
    char err[64];
    if (refresh_topology(s, err, sizeof err) != SIM_OK) {
        s->m = NULL;
        sim_free(s);
        return NULL;
    }
    return s;
}

void sim_free(sim_t *s)
{
    if (!s) return;
    mesh_free(s->m);
    mech_ws_free(s->mw);
    nematic_ws_free(s->nw);
    t1_ws_free(s->tw);
    free(s->Qxx);
    free(s->Qxy);
    free(s->dQxx);
    free(s->dQxy);
    free(s->sxx);
    free(s->sxy);
    free(s->syy);
    free(s->fx);
    free(s->fy);
    free(s->topo_cells);
    free(s->t2cand);
    free(s);
}

double sim_time(const sim_t *s) { return s->t0 + (double)s->step * s->p.dt; }

long long sim_t1_count(const sim_t *s) { return s->t1_base + s->tw->flips; }

static int numeric_failure(const sim_t *s, int cell, const char *what, char *err, int errlen)
{
    snprintf(err, (size_t)errlen, "numerical failure at step %ld (t = %.6g): cell %d %s",
             s->step, sim_time(s), cell, what);
    return SIM_ENUMERIC;
}

/* The largest vertex force of the forces in s->fx, s->fy. */
static double max_force(const sim_t *s)
{
    double f2max = 0.0;
    for (int v = 0; v < s->m->V; v++) {
        double f2 = s->fx[v] * s->fx[v] + s->fy[v] * s->fy[v];
        if (f2 > f2max) f2max = f2;
    }
    return sqrt(f2max);
}

static void compute_stress(sim_t *s)
{
    mech_elastic_stress(s->m, s->mw, &s->mp, s->sxx, s->sxy, s->syy);
    s->stress_fresh = 1;
}

/* sim_compute's loops in one parallel region (par.h): the geometry, then,
 * if no cell is inverted, the forces and stresses, then Q's rate.  The
 * decision to go on reads flags every thread sees after the sync, so all
 * take it alike. */
static void compute_team(sim_t *s, int want_stress, int *gflag)
{
    int nth = s->p.threads;
    mech_geometry_team(s->m, s->mw, gflag);
    PAR_SYNC(nth);
    if (par_any_flag(gflag, nth)) return;
    mech_force_stress_team(s->m, s->mw, &s->mp, s->p.alpha, s->Qxx, s->Qxy, s->fx, s->fy,
                           want_stress ? s->sxx : NULL, s->sxy, s->syy);
    PAR_SYNC(nth);
    nematic_rhs_team(s->nw, s->p.align_area_weights ? s->mw->area : NULL, s->p.m, s->p.beta,
                     s->p.tau_q, s->Qxx, s->Qxy, s->sxx, s->sxy, s->syy, s->dQxx, s->dQxy);
}

int sim_compute(sim_t *s, char *err, int errlen)
{
    mech_ws_t *mw = s->mw;
    if (!mw->topology_ready) mech_update_topology(s->m, mw);
    /* forces and (when Q aligns to it) the elastic stress in one pass */
    int want_stress = s->p.beta != 0.0, nth = s->p.threads, *gflag = s->gflag;
    for (int t = 0; t < nth; t++) gflag[t] = 0;  /* a smaller team leaves some unset */
    mech_force_stress_clear(mw);
    if (want_stress && s->p.align == ALIGN_RADIUS) {
        /* the neighbourhoods are found again between the stress and Q's
         * rate, serially: three regions */
        PAR_REGION(nth, mech_geometry_team(s->m, mw, gflag));
        if (!par_any_flag(gflag, nth)) {
            PAR_REGION(nth, mech_force_stress_team(s->m, mw, &s->mp, s->p.alpha, s->Qxx, s->Qxy,
                                                   s->fx, s->fy, s->sxx, s->sxy, s->syy));
            if (nematic_neighbourhood_radius(s->nw, s->m, s->p.align_n * R0_HEX) != 0) {
                snprintf(err, (size_t)errlen, "out of memory");
                return SIM_ENOMEM;
            }
            nematic_rhs(s->nw, s->p.align_area_weights ? mw->area : NULL, s->p.m, s->p.beta,
                        s->p.tau_q, s->Qxx, s->Qxy, s->sxx, s->sxy, s->syy, s->dQxx, s->dQxy);
        }
    } else {
        PAR_REGION(nth, compute_team(s, want_stress, gflag));
    }
    int bad = mech_geometry_inverted(s->m, mw, gflag);
    if (bad >= 0) {
        char what[96];
        snprintf(what, sizeof what, "has area %g", mw->area[bad]);
        return numeric_failure(s, bad, what, err, errlen);
    }
    mw->f2max = mech_force_stress_f2max(mw);
    s->stress_fresh = want_stress;
    s->computed = 1;
    return SIM_OK;
}

/* The cells of lo..hi-1 that may have fallen below t2_area, listed from
 * out[lo]; returns how many.  The filter is a looser form of t2_pass's
 * (at most MESH_KMAX sides, since a T2 before in the pass may change a
 * cell's; extruded cells have zero perimeter).  Nearly every step has no
 * candidate at all, so it is first counted branch-free and without the
 * int sides, which gcc vectorises, and listed only if there is one.  A
 * live cell of perimeter exactly 0 (all its vertices at one point, never
 * seen) is no candidate; the full scan before the lists took it only on
 * steps when another cell had opened the pass. */
PAR_KERNEL static int t2_candidates(int lo, int hi, const double *restrict area,
                         const double *restrict perim, double d, double d2, double t2_area,
                         int *restrict out)
{
    double n = 0.0, slack = MESH_KMAX * d2;
    for (int c = lo; c < hi; c++)
        n += (perim[c] > 0.0) & (area[c] - perim[c] * d - slack < t2_area) ? 1.0 : 0.0;
    if (!(n > 0.0)) return 0;
    int k = lo;
    for (int c = lo; c < hi; c++)
        if ((perim[c] > 0.0) & (area[c] - perim[c] * d - slack < t2_area)) out[k++] = c;
    return k - lo;
}

/* A small polygon about to be extruded is first reduced to a triangle:
 * T1s on its shortest edges, whatever the energy (it is being extruded),
 * for as long as one is allowed. */
static void reduce_to_triangle(sim_t *s, int c)
{
    mesh_t *m = s->m;
    while (m->nv[c] > 3) {
        const int *l = m->cv + (size_t)c * MESH_KMAX;
        int n = m->nv[c], best = -1;
        double bl = INFINITY;
        mesh_t1_cells_t t, tbest = {-1, -1, -1, -1, -1, -1};
        for (int j = 0; j < n; j++) {
            int u = l[j], v = l[(j + 1) % n];
            if (mesh_t1_cells(m, u, v, &t) != 0) continue;
            double dx = m->x[v] - m->x[u], dy = m->y[v] - m->y[u];
            box_min_image(&m->box, &dx, &dy);
            if (dx * dx + dy * dy < bl) {
                bl = dx * dx + dy * dy;
                best = j;
                tbest = t;
            }
        }
        if (best < 0) break;
        if (mesh_t1_flip(m, l[best], l[(best + 1) % n], s->p.t1_new_len, NULL) != 0) break;
        int four[4];
        mesh_t1_cells_list(&tbest, four);
        note_t2_cells(s, four, 4);
    }
}

/* How far a vertex moved at most this step (so a cell's area changed by
 * at most P d + n d^2): the state-k area is a safe filter for the T2 pass
 * (small cells can swing with period two, so no looser rule will do). */
static double t2_reach(const sim_t *s)
{
    return s->p.dt / s->p.nu * s->fmax * (1.0 + 1e-9) + 1e-15;
}

/* The T2 pass of sim_advance: extrude every cell whose area fell below
 * t2_area in this step (sim.h).  Returns the number extruded, or
 * -SIM_ENUMERIC with err. */
static int t2_pass(sim_t *s, char *err, int errlen)
{
    mesh_t *m = s->m;
    int t2 = 0;
    double d = t2_reach(s), d2 = d * d;
    const double *area = s->mw->area, *perim = s->mw->perim, t2_area = s->p.t2_area;
    /* each thread listed its own share's candidates in sim_advance's
     * region; the shares ascend with the thread, so this visits them in
     * index order, as a scan of every cell would */
    for (int t = 0; t < s->p.threads; t++)
        for (int k = 0; k < s->t2n[t]; k++) {
            int c = s->t2cand[s->t2lo[t] + k];
            if (m->nv[c] == 0 || !(area[c] - perim[c] * d - m->nv[c] * d2 < t2_area)) continue;
            double a, per;
            mesh_cell_area_perimeter(m, c, &a, &per);
            if (!(a < s->p.t2_area)) continue;
            reduce_to_triangle(s, c);
            int changed[4] = {c};  /* the cell and its three neighbours */
            int rc = mesh_t2_collapse(m, c, changed + 1, err, errlen);
            if (rc < 0) return -numeric_failure(s, c, "could not be extruded", err, errlen);
            if (rc == 0) {
                note_t2_cells(s, changed, 4);
                s->Qxx[c] = s->Qxy[c] = 0.0;
                t2++;
            }
        }
    return t2;
}

/* Vertices moved by h f; returns nonzero if any left the box (or is not
 * finite).  No branch in the loop, so that it vectorises: a vertex
 * crosses the boundary in only a few steps of a hundred, and then
 * vertices_wrap puts it back (box_wrap leaves the others alone). */
PAR_KERNEL static int vertices_move(int lo, int hi, double h, const double *restrict fx,
                         const double *restrict fy, double Lx, double Ly, double *restrict x,
                         double *restrict y)
{
    /* a count in a double (exact in any order) is what gcc vectorises */
    double out = 0.0;
    for (int v = lo; v < hi; v++) {
        double nx = x[v] + h * fx[v], ny = y[v] + h * fy[v];
        x[v] = nx;
        y[v] = ny;
        out += (nx >= 0.0) & (nx < Lx) & (ny >= 0.0) & (ny < Ly) ? 0.0 : 1.0;
    }
    return out > 0.0;
}

PAR_KERNEL static void vertices_wrap(int lo, int hi, box_t b, double *restrict x, double *restrict y)
{
    for (int v = lo; v < hi; v++) box_wrap(&b, &x[v], &y[v]);
}

/* Q of cells lo..hi-1 advanced by dt dQ/dt; returns nonzero if a new Q
 * is not finite (branch-free, as above). */
PAR_KERNEL static int cells_advance_q(int lo, int hi, double dt, const double *restrict dQxx,
                           const double *restrict dQxy, double *restrict Qxx,
                           double *restrict Qxy)
{
    double bad = 0.0;
    for (int c = lo; c < hi; c++) {
        double a = Qxx[c] + dt * dQxx[c], b = Qxy[c] + dt * dQxy[c];
        Qxx[c] = a;
        Qxy[c] = b;
        bad += (fabs(a) <= DBL_MAX) & (fabs(b) <= DBL_MAX) ? 0.0 : 1.0;
    }
    return bad > 0.0;
}

/* sim_advance's loops in one parallel region: the vertices and Q move
 * (independently: no sync between), each thread filters its share for
 * the T2 pass (state-k areas, which the move does not touch), then, after
 * a sync, the vertices that left the box are wrapped and the T1 pass's
 * scan finds the edges short now. */
static void advance_team(sim_t *s, double slack)
{
    mesh_t *m = s->m;
    double h = s->p.dt / s->p.nu, dt = s->p.dt;
    int nth = s->p.threads, V = m->V, N = m->N;
    const double *fx = s->fx, *fy = s->fy;
    double *Qxx = s->Qxx, *Qxy = s->Qxy;
    const double *dQxx = s->dQxx, *dQxy = s->dQxy;
    PAR_STAGE(nth, V, lo, hi,
              s->flag[par_thread()] = vertices_move(lo, hi, h, fx, fy, m->box.Lx, m->box.Ly, m->x, m->y));
    PAR_STAGE(nth, N, lo, hi, s->qflag[par_thread()] = cells_advance_q(lo, hi, dt, dQxx, dQxy, Qxx, Qxy));
    if (s->p.t2_area > 0.0) {
        double d = t2_reach(s), d2 = d * d;
        PAR_STAGE(nth, N, lo, hi, s->t2lo[par_thread()] = lo;
                  s->t2n[par_thread()] = t2_candidates(lo, hi, s->mw->area, s->mw->perim, d, d2,
                                                       s->p.t2_area, s->t2cand));
    }
    PAR_SYNC(nth);
    if (par_any_flag(s->flag, nth)) {
        PAR_STAGE(nth, V, lo, hi, vertices_wrap(lo, hi, m->box, m->x, m->y));
        PAR_SYNC(nth);
    }
    if (s->p.t1_threshold > 0.0) t1_scan_team(s->tw, m, s->mw, s->p.t1_threshold, slack);
}

int sim_advance(sim_t *s, char *err, int errlen)
{
    mesh_t *m = s->m;
    double h = s->p.dt / s->p.nu;
    int nth = s->p.threads, N = m->N;
    /* of state k, found by the force loop: the T1 and T2 filters need it */
    s->fmax = sqrt(s->mw->f2max);
    /* only edges that were within reach of the threshold before the move:
     * no edge changed by more than twice the largest displacement */
    double slack = 2.0 * h * s->fmax * (1.0 + 1e-9) + 1e-12;
    for (int t = 0; t < nth; t++) s->flag[t] = s->qflag[t] = s->t2n[t] = 0;  /* a smaller team leaves some unset */
    t1_scan_clear(s->tw);
    PAR_REGION(nth, advance_team(s, slack));
    if (par_any_flag(s->qflag, nth)) {
        for (int c = 0; c < N; c++)
            if (!isfinite(s->Qxx[c]) || !isfinite(s->Qxy[c]))
                return numeric_failure(s, c, "has a non-finite Q", err, errlen);
    }
    s->step++;
    if (s->p.inject_nan_step >= 0 && s->step == s->p.inject_nan_step) m->x[0] = NAN;
    int flips = 0, t2 = 0;
    s->tw->nchanged = s->nt2_cells = 0;
    if (s->p.t1_threshold > 0.0)
        flips = t1_pass_scanned(s->tw, m, &s->mp, s->p.t1_threshold, s->p.t1_new_len);
    /* the T2 filter read the state-k geometry, which the T1s above did
     * not touch (the workspace is refreshed only below) */
    if (s->p.t2_area > 0.0) {
        t2 = t2_pass(s, err, errlen);
        if (t2 < 0) return -t2;
        s->t2_count += t2;
    }
    /* T1s and T2s update the tables only around their cells */
    if (flips > 0 || s->nt2_cells != 0) {
        int rc = refresh_topology_local(s, err, errlen);
        if (rc) return rc;
    }
    s->computed = 0;
    return SIM_OK;
}

int sim_step(sim_t *s, char *err, int errlen)
{
    int rc = sim_compute(s, err, errlen);
    return rc ? rc : sim_advance(s, err, errlen);
}

void sim_shear(sim_t *s, double dgamma)
{
    box_shear_affine(&s->m->box, dgamma, s->m->x, s->m->y, s->m->V);
    s->computed = 0;
}

/* FIRE (Bitzek et al., PRL 97, 170201, 2006; the semi-implicit form of
 * Guenole et al., Comput. Mater. Sci. 175, 109584, 2020) on the vertex
 * positions, unit masses: v += dt' F, then v is mixed towards F, and the
 * vertices move by dt' v through sim_advance (which wraps them and does the
 * T1 and T2 passes, its slack bounds taken from the displacement itself).
 * dt' grows while the power F.v stays positive and is halved, with v = 0,
 * when it turns negative; a T1 or T2 also sets v = 0 (the flipped vertices
 * jump).  Ends when the largest vertex force is below ftol; v is the
 * caller's scratch [2V].  *steps counts the steps, the time is sum dt'. */
static int relax_fire(sim_t *s, double *v, double ftol, double tmax, long *steps, char *err,
                      int errlen)
{
    const int n_delay = 5;
    const double f_inc = 1.1, f_dec = 0.5, a_start = 0.1, f_a = 0.99;
    const double h = s->p.dt / s->p.nu, dt_max = 5.0 * s->p.dt, dt_min = 0.02 * s->p.dt;
    int V = s->m->V, npos = 0;
    double *vx = v, *vy = v + V, dtf = s->p.dt, a = a_start, t = 0.0;
    memset(v, 0, sizeof(double) * 2 * (size_t)V);
    for (long k = 0;; k++) {
        int rc = sim_compute(s, err, errlen);
        if (rc) return rc;
        double *fx = s->fx, *fy = s->fy, pw = 0.0, f2 = 0.0, v2 = 0.0, f2max = 0.0;
        for (int i = 0; i < V; i++) {
            double g = fx[i] * fx[i] + fy[i] * fy[i];
            pw += fx[i] * vx[i] + fy[i] * vy[i];
            f2 += g;
            if (g > f2max) f2max = g;
        }
        s->fmax = sqrt(f2max);
        *steps = k;
        if (s->fmax < ftol) return SIM_OK;
        if (t >= tmax) {
            snprintf(err, (size_t)errlen,
                     "FIRE relaxation did not reach max force %g within time %g (max force %g)",
                     ftol, tmax, s->fmax);
            return -1;
        }
        if (pw > 0.0) {
            if (++npos > n_delay) {
                dtf = fmin(dtf * f_inc, dt_max);
                a *= f_a;
            }
        } else {
            npos = 0;
            dtf = fmax(dtf * f_dec, dt_min);
            a = a_start;
            memset(v, 0, sizeof(double) * 2 * (size_t)V);
        }
        for (int i = 0; i < V; i++) {
            vx[i] += dtf * fx[i];
            vy[i] += dtf * fy[i];
            v2 += vx[i] * vx[i] + vy[i] * vy[i];
        }
        double mix = f2 > 0.0 ? a * sqrt(v2 / f2) : 0.0, d2max = 0.0;
        /* sim_advance moves each vertex by h * f: hand it dt' v / h, and
         * the largest of those as the force bound of its T1 and T2 filters */
        for (int i = 0; i < V; i++) {
            vx[i] = (1.0 - a) * vx[i] + mix * fx[i];
            vy[i] = (1.0 - a) * vy[i] + mix * fy[i];
            fx[i] = dtf / h * vx[i];
            fy[i] = dtf / h * vy[i];
            double d2 = fx[i] * fx[i] + fy[i] * fy[i];
            if (d2 > d2max) d2max = d2;
        }
        s->mw->f2max = d2max;
        long long flips = s->tw->flips, t2 = s->t2_count;
        rc = sim_advance(s, err, errlen);
        if (rc) return rc;
        if (s->tw->flips != flips || s->t2_count != t2) {
            npos = 0;
            memset(v, 0, sizeof(double) * 2 * (size_t)V);
        }
        t += dtf;
    }
}

int sim_relax(sim_t *s, double ftol, double tmax, long *steps, char *err, int errlen)
{
    /* Relax the passive tissue: no activity, no nematic dynamics.
     * With dt = 0.02 and the strong tensions of P0 < 0, forward Euler does
     * not resolve the rotation of edges a little longer than the T1
     * threshold: they swing back and forth with period two, at constant
     * force, around a fixed configuration.  The criterion is therefore the
     * force averaged over two consecutive steps, (f_k + f_{k+1})/2, i.e.
     * the mean vertex velocity over two steps times nu; it is the plain
     * force wherever nothing oscillates. */
    double alpha = s->p.alpha, beta = s->p.beta, t2_area = s->p.t2_area;
    int V = s->m->V;
    /* A random Voronoi tissue has tiny cells, more of them the larger N;
     * at P0 < 0 the tension of their neighbours crushes them to zero area
     * (no dt resolves a collapse).  They are extruded, as in the run. */
    if (s->p.relax_t2_area > 0.0) s->p.t2_area = s->p.relax_t2_area;
    double *pfx = malloc(sizeof(double) * 2 * (size_t)V);
    if (!pfx) {
        snprintf(err, (size_t)errlen, "out of memory");
        return SIM_ENOMEM;
    }
    double *pfy = pfx + V;
    s->p.alpha = 0.0;
    s->p.beta = 0.0;
    memset(s->Qxx, 0, sizeof(double) * (size_t)s->m->N);
    memset(s->Qxy, 0, sizeof(double) * (size_t)s->m->N);
    long nmax = (long)(tmax / s->p.dt), k = 0;
    int rc = SIM_OK;
    int fire = s->p.relax_method == RELAX_FIRE ||
               (s->p.relax_method == RELAX_AUTO && s->m->N > RELAX_AUTO_MAX_N);
    if (fire) {
        rc = relax_fire(s, pfx, ftol, tmax, &k, err, errlen);
        goto done;
    }
    for (;;) {
        rc = sim_compute(s, err, errlen);
        if (rc) break;
        if (k > 0) {
            double f2max = 0.0;
            for (int v = 0; v < V; v++) {
                double ax = 0.5 * (s->fx[v] + pfx[v]), ay = 0.5 * (s->fy[v] + pfy[v]);
                double f2 = ax * ax + ay * ay;
                if (f2 > f2max) f2max = f2;
            }
            s->fmax = sqrt(f2max);
            if (s->fmax < ftol) break;
        }
        if (k >= nmax) {
            snprintf(err, (size_t)errlen,
                     "relaxation did not reach max force %g within time %g (max force %g)", ftol,
                     tmax, s->fmax);
            rc = -1;
            break;
        }
        memcpy(pfx, s->fx, sizeof(double) * (size_t)V);
        memcpy(pfy, s->fy, sizeof(double) * (size_t)V);
        rc = sim_advance(s, err, errlen);
        if (rc) break;
        k++;
    }
done:
    free(pfx);
    s->p.alpha = alpha;
    s->p.beta = beta;
    s->p.t2_area = t2_area;
    if (steps) *steps = k;
    /* the relaxed tissue is t = 0 */
    s->step = 0;
    s->tw->flips = 0;
    s->computed = 0;
    return rc;
}

int sim_observe(sim_t *s, double *row, char *err, int errlen)
{
    if (!s->computed) {
        int rc = sim_compute(s, err, errlen);
        if (rc) return rc;
    }
    if (!s->stress_fresh) compute_stress(s);
    /* q .. shape_index and cells: the one definition (obsdef.h) */
    obsdef_tissue(s->m, s->mw, &s->mp, s->p.alpha, s->sxx, s->sxy, s->syy, s->Qxx, s->Qxy, row);
    row[OBSDEF_TIME] = sim_time(s);
    row[OBSDEF_GAMMA] = s->m->box.gamma;
    row[OBSDEF_T1_COUNT] = (double)sim_t1_count(s);
    row[OBSDEF_FMAX] = max_force(s);
    row[OBSDEF_T2_COUNT] = (double)s->t2_count;
    return SIM_OK;
}
