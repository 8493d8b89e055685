#include "observables.h"

#include "anerr.h"
#include "obsdef.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

obs_ws_t *obs_ws_alloc(int N, int V)
{
    obs_ws_t *w = calloc(1, sizeof *w);
    if (!w) return NULL;
    w->N = N;
    w->V = V;
    w->mw = mech_ws_alloc(N, V);
    w->sxx = malloc(sizeof(double) * (size_t)N);
    w->sxy = malloc(sizeof(double) * (size_t)N);
    w->syy = malloc(sizeof(double) * (size_t)N);
    if (!w->mw || !w->sxx || !w->sxy || !w->syy) {
        obs_ws_free(w);
        return NULL;
    }
    return w;
}

void obs_ws_free(obs_ws_t *w)
{
    if (!w) return;
    mech_ws_free(w->mw);
    free(w->sxx);
    free(w->sxy);
    free(w->syy);
    free(w);
}

double obs_angle(double xx, double xy)
{
    double a = 0.5 * atan2(xy, xx);
    /* atan2 gives (-pi, pi]: a is already in (-pi/2, pi/2] */
    return a;
}

int obs_compute(obs_ws_t *w, const mesh_t *m, const double *Qxx, const double *Qxy,
                const mech_params_t *p, double alpha, obs_t *o, char *err, int errlen)
{
    mech_update_topology(m, w->mw);
    int bad = mech_geometry(m, w->mw);
    if (bad >= 0) {
        snprintf(err, (size_t)errlen, "cell %d has area %g (not a valid tissue)", bad,
                 w->mw->area[bad]);
        return AN_EINPUT;
    }
    for (int c = 0; c < m->N; c++)
        for (int j = 0; j < m->nv[c]; j++)
            if (w->mw->nb[(size_t)c * MESH_KMAX + j] < 0) {
                snprintf(err, (size_t)errlen, "cell %d: edge %d has no cell across it", c, j);
                return AN_EINPUT;
            }
    if (mesh_count_alive(m) == 0) {
        snprintf(err, (size_t)errlen, "every cell is extruded");
        return AN_EINPUT;
    }
    mech_elastic_stress(m, w->mw, p, w->sxx, w->sxy, w->syy);
    double v[OBSDEF_COUNT];
    obsdef_tissue(m, w->mw, p, alpha, w->sxx, w->sxy, w->syy, Qxx, Qxy, v);
    o->gamma = m->box.gamma;
    o->q = v[OBSDEF_Q];
    o->s = v[OBSDEF_S];
    o->shape_index = v[OBSDEF_SHAPE_INDEX];
    o->tension = v[OBSDEF_TENSION];
    o->dev_sigma_el = v[OBSDEF_DEV_SIGMA_EL];
    o->sigma_xy = v[OBSDEF_SIGMA_XY];
    o->energy = v[OBSDEF_ENERGY];
    o->cells = (int)v[OBSDEF_CELLS];
    return AN_OK;
}

enum {
    C_Q, C_THETA, C_QXX, C_QXY, C_AREA, C_PERIM, C_SHAPE, C_SIDES, C_S, C_STHETA, C_SXX,
    C_SXY, C_SYY, C_DEVSXX, C_DEVSXY, C_DEV, C_PRESSURE, C_SIGXY, C_COUNT
};

const char *const obs_cell_names[] = {
    "q",   "theta", "Qxx", "Qxy", "area", "perimeter", "shape_index", "sides", "s",
    "s_theta", "sxx", "sxy", "syy", "dev_sxx", "dev_sxy", "dev_sigma", "pressure", "sigma_xy",
    NULL,
};

int obs_cell_index(const char *name)
{
    for (int i = 0; obs_cell_names[i]; i++)
        if (strcmp(obs_cell_names[i], name) == 0) return i;
    return -1;
}

double obs_cell_value(const obs_ws_t *w, const mesh_t *m, const double *Qxx, const double *Qxy,
                      double alpha, int quantity, int c)
{
    double Sxx, Sxy, a = w->mw->area[c], P = w->mw->perim[c];
    if (m->nv[c] == 0) return NAN;  /* extruded */
    switch (quantity) {
    case C_Q: return sqrt(2.0 * (Qxx[c] * Qxx[c] + Qxy[c] * Qxy[c]));
    case C_THETA: return obs_angle(Qxx[c], Qxy[c]);
    case C_QXX: return Qxx[c];
    case C_QXY: return Qxy[c];
    case C_AREA: return a;
    case C_PERIM: return P;
    case C_SHAPE: return P / sqrt(a);
    case C_SIDES: return m->nv[c];
    case C_S:
        mech_shape_tensor(w->mw, c, m->nv[c], &Sxx, &Sxy);
        return 2.0 * sqrt(Sxx * Sxx + Sxy * Sxy);
    case C_STHETA:
        mech_shape_tensor(w->mw, c, m->nv[c], &Sxx, &Sxy);
        return obs_angle(Sxx, Sxy);
    case C_SXX: return w->sxx[c];
    case C_SXY: return w->sxy[c];
    case C_SYY: return w->syy[c];
    case C_DEVSXX: return 0.5 * (w->sxx[c] - w->syy[c]);
    case C_DEVSXY: return w->sxy[c];
    case C_DEV: {
        double d = 0.5 * (w->sxx[c] - w->syy[c]);
        return sqrt(2.0 * (d * d + w->sxy[c] * w->sxy[c]));
    }
    case C_PRESSURE: return -0.5 * (w->sxx[c] + w->syy[c]);
    case C_SIGXY: return w->sxy[c] + alpha * Qxy[c];
    default: return NAN;
    }
}
