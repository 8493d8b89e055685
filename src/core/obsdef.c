#include "obsdef.h"

#include <math.h>
#include <string.h>

#define OBSDEF_ROW_(id, name, meaning, units, how, where) {name, meaning, units, how, where},
const obsdef_t obsdef_table[OBSDEF_COUNT] = {OBSDEF_TABLE(OBSDEF_ROW_)};
#undef OBSDEF_ROW_

int obsdef_index(const char *name)
{
    for (int i = 0; i < OBSDEF_COUNT; i++)
        if (strcmp(obsdef_table[i].name, name) == 0) return i;
    return -1;
}

int obsdef_tissue(const mesh_t *m, const mech_ws_t *w, const mech_params_t *p, double alpha,
                  const double *sxx, const double *sxy, const double *syy, const double *Qxx,
                  const double *Qxy, double *v)
{
    int N = 0;
    double q = 0, s = 0, per = 0, dev = 0, shear = 0;
    for (int c = 0; c < m->N; c++) {
        if (m->nv[c] == 0) continue;  /* extruded (T2) */
        N++;
        q += sqrt(2.0 * (Qxx[c] * Qxx[c] + Qxy[c] * Qxy[c]));
        double Sxx, Sxy;
        mech_shape_tensor(w, c, m->nv[c], &Sxx, &Sxy);
        /* Tr S^2 = 2 (Sxx^2 + Sxy^2), so sqrt(2 Tr S^2) = 2 |(Sxx, Sxy)| */
        s += 2.0 * sqrt(Sxx * Sxx + Sxy * Sxy);
        per += w->perim[c];
        double dxx = 0.5 * (sxx[c] - syy[c]);
        dev += sqrt(2.0 * (dxx * dxx + sxy[c] * sxy[c]));
        shear += sxy[c] + alpha * Qxy[c];
    }
    double n = N > 0 ? (double)N : NAN;
    v[OBSDEF_Q] = q / n;
    v[OBSDEF_S] = s / n;
    v[OBSDEF_ENERGY] = mech_energy(w, p);
    v[OBSDEF_TENSION] = mech_mean_tension(m, w, p);
    v[OBSDEF_DEV_SIGMA_EL] = dev / n;
    v[OBSDEF_SIGMA_XY] = shear / n;
    v[OBSDEF_SHAPE_INDEX] = per / n / sqrt(p->A0);
    v[OBSDEF_CELLS] = N;
    return N;
}
