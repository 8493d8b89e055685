#include "checkpoint.h"

#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define GROUP "/checkpoint"

static int write_1d(hid_t g, const char *name, hid_t ftype, hid_t mtype, size_t n, const void *buf)
{
    hsize_t d = (hsize_t)n;
    hid_t s = H5Screate_simple(1, &d, NULL);
    hid_t ds = H5Dcreate2(g, name, ftype, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    herr_t e = ds < 0 ? -1 : H5Dwrite(ds, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
    if (ds >= 0) e |= H5Dclose(ds);
    H5Sclose(s);
    return e < 0 ? -1 : 0;
}

static int read_1d(hid_t g, const char *name, hid_t mtype, size_t n, void *buf)
{
    if (H5Lexists(g, name, H5P_DEFAULT) <= 0) return -1;
    hid_t ds = H5Dopen2(g, name, H5P_DEFAULT);
    if (ds < 0) return -1;
    hid_t s = H5Dget_space(ds);
    hsize_t d = 0;
    int ok = H5Sget_simple_extent_ndims(s) == 1 && H5Sget_simple_extent_dims(s, &d, NULL) == 1 &&
             d == (hsize_t)n;
    H5Sclose(s);
    herr_t e = ok ? H5Dread(ds, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) : -1;
    H5Dclose(ds);
    return e < 0 ? -1 : 0;
}

static int put_attr(hid_t g, const char *name, hid_t ftype, hid_t mtype, const void *v)
{
    hid_t s = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(g, name, ftype, s, H5P_DEFAULT, H5P_DEFAULT);
    herr_t e = a < 0 ? -1 : H5Awrite(a, mtype, v);
    if (a >= 0) e |= H5Aclose(a);
    H5Sclose(s);
    return e < 0 ? -1 : 0;
}

static int get_attr(hid_t g, const char *name, hid_t mtype, void *v)
{
    if (H5Aexists(g, name) <= 0) return -1;
    hid_t a = H5Aopen(g, name, H5P_DEFAULT);
    if (a < 0) return -1;
    hid_t s = H5Aget_space(a);
    int single = H5Sget_simple_extent_npoints(s) == 1;
    H5Sclose(s);
    herr_t e = single ? H5Aread(a, mtype, v) : -1;
    H5Aclose(a);
    return e < 0 ? -1 : 0;
}

int ckpt_write(const char *path, const sim_t *s, const ckpt_info_t *info, char *err, int errlen)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    const mesh_t *m = s->m;
    size_t N = (size_t)m->N, V = (size_t)m->V;
    double *q = malloc(sizeof(double) * 2 * N);
    if (!q) {
        snprintf(err, (size_t)errlen, "out of memory");
        return -1;
    }
    memcpy(q, s->Qxx, sizeof(double) * N);
    memcpy(q + N, s->Qxy, sizeof(double) * N);
    double box[4] = {m->box.Lx, m->box.Ly, m->box.gamma, m->box.shift};
    long long k = info->k, step = s->step, t1 = sim_t1_count(s), t2 = s->t2_count;
    long long nf = info->nframes, nr = info->nrows, t1s = info->t1_start;
    double t0 = s->t0, t = sim_time(s);
    int e = 0;
    hid_t f = H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
    hid_t g = f < 0 ? -1 : H5Gcreate2(f, GROUP, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0) e = -1;
    else {
        e |= write_1d(g, "x", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, V, m->x);
        e |= write_1d(g, "y", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, V, m->y);
        e |= write_1d(g, "vn", H5T_STD_I32LE, H5T_NATIVE_INT, 3 * V, m->vn);
        e |= write_1d(g, "vc", H5T_STD_I32LE, H5T_NATIVE_INT, 3 * V, m->vc);
        e |= write_1d(g, "cv", H5T_STD_I32LE, H5T_NATIVE_INT, N * MESH_KMAX, m->cv);
        e |= write_1d(g, "nv", H5T_STD_I32LE, H5T_NATIVE_INT, N, m->nv);
        e |= write_1d(g, "Q", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 2 * N, q);
        e |= write_1d(g, "box", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 4, box);
        e |= put_attr(g, "k", H5T_STD_I64LE, H5T_NATIVE_LLONG, &k);
        e |= put_attr(g, "step", H5T_STD_I64LE, H5T_NATIVE_LLONG, &step);
        e |= put_attr(g, "t1_count", H5T_STD_I64LE, H5T_NATIVE_LLONG, &t1);
        e |= put_attr(g, "t1_start", H5T_STD_I64LE, H5T_NATIVE_LLONG, &t1s);
        e |= put_attr(g, "t2_count", H5T_STD_I64LE, H5T_NATIVE_LLONG, &t2);
        e |= put_attr(g, "nframes", H5T_STD_I64LE, H5T_NATIVE_LLONG, &nf);
        e |= put_attr(g, "nrows", H5T_STD_I64LE, H5T_NATIVE_LLONG, &nr);
        e |= put_attr(g, "t0", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &t0);
        e |= put_attr(g, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &t);
        e |= H5Gclose(g) < 0;
    }
    if (f >= 0 && H5Fclose(f) < 0) e = -1;
    free(q);
    if (e) {
        snprintf(err, (size_t)errlen, "cannot write the state into %s (disk full?)", path);
        return -1;
    }
    return 0;
}

sim_t *ckpt_read(const char *path, const params_t *p, ckpt_info_t *info, char *err, int errlen)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) {
        snprintf(err, (size_t)errlen, "cannot open %s", path);
        return NULL;
    }
    hid_t g = H5Lexists(f, GROUP, H5P_DEFAULT) > 0 ? H5Gopen2(f, GROUP, H5P_DEFAULT) : -1;
    if (g < 0) {
        H5Fclose(f);
        snprintf(err, (size_t)errlen, "%s has no %s group", path, GROUP);
        return NULL;
    }
    /* sizes from the stored vertex and cell lists */
    hsize_t dv = 0, dn = 0;
    int sized = 0;
    if (H5Lexists(g, "x", H5P_DEFAULT) > 0 && H5Lexists(g, "nv", H5P_DEFAULT) > 0) {
        hid_t a = H5Dopen2(g, "x", H5P_DEFAULT), b = H5Dopen2(g, "nv", H5P_DEFAULT);
        if (a >= 0 && b >= 0) {
            hid_t sa = H5Dget_space(a), sb = H5Dget_space(b);
            sized = H5Sget_simple_extent_ndims(sa) == 1 && H5Sget_simple_extent_ndims(sb) == 1 &&
                    H5Sget_simple_extent_dims(sa, &dv, NULL) == 1 &&
                    H5Sget_simple_extent_dims(sb, &dn, NULL) == 1 && dn == (hsize_t)p->N &&
                    dv >= 3 && dv <= 20000000;
            H5Sclose(sa);
            H5Sclose(sb);
        }
        if (a >= 0) H5Dclose(a);
        if (b >= 0) H5Dclose(b);
    }
    mesh_t *m = sized ? mesh_alloc((int)dn, (int)dv) : NULL;
    double *q = sized ? malloc(sizeof(double) * 2 * dn) : NULL;
    double box[4];
    long long k = -1, step = -1, t1 = -1, t1s = -1, t2 = -1, nf = -1, nr = -1;
    double t0 = NAN;
    int bad = !m || !q;
    if (!bad) {
        size_t N = (size_t)dn, V = (size_t)dv;
        bad = read_1d(g, "x", H5T_NATIVE_DOUBLE, V, m->x) || read_1d(g, "y", H5T_NATIVE_DOUBLE, V, m->y) ||
              read_1d(g, "vn", H5T_NATIVE_INT, 3 * V, m->vn) ||
              read_1d(g, "vc", H5T_NATIVE_INT, 3 * V, m->vc) ||
              read_1d(g, "cv", H5T_NATIVE_INT, N * MESH_KMAX, m->cv) ||
              read_1d(g, "nv", H5T_NATIVE_INT, N, m->nv) ||
              read_1d(g, "Q", H5T_NATIVE_DOUBLE, 2 * N, q) ||
              read_1d(g, "box", H5T_NATIVE_DOUBLE, 4, box) ||
              get_attr(g, "k", H5T_NATIVE_LLONG, &k) || get_attr(g, "step", H5T_NATIVE_LLONG, &step) ||
              get_attr(g, "t1_count", H5T_NATIVE_LLONG, &t1) ||
              get_attr(g, "t1_start", H5T_NATIVE_LLONG, &t1s) ||
              get_attr(g, "t2_count", H5T_NATIVE_LLONG, &t2) ||
              get_attr(g, "nframes", H5T_NATIVE_LLONG, &nf) ||
              get_attr(g, "nrows", H5T_NATIVE_LLONG, &nr) ||
              get_attr(g, "t0", H5T_NATIVE_DOUBLE, &t0);
    }
    H5Gclose(g);
    H5Fclose(f);
    char e2[200] = "";
    if (!bad) {
        bad = k < 0 || step < 0 || t1 < 0 || t1s < 0 || t2 < 0 || nf < 0 || nr < 0 ||
              !isfinite(t0) || !(box[0] > 0) || !(box[1] > 0) || !isfinite(box[0] + box[1]) ||
              !isfinite(box[2] + box[3]);
        for (size_t c = 0; !bad && c < 2 * dn; c++) bad = !isfinite(q[c]);
    }
    if (!bad) {
        m->box = box_make(box[0], box[1], box[2]);
        m->box.shift = box[3];  /* as it was, not recomputed */
        bad = mesh_check(m, 1e-6, e2, sizeof e2) != 0;
    }
    if (bad) {
        snprintf(err, (size_t)errlen, "%s: %s is missing, malformed or not a tissue%s%s", path,
                 GROUP, e2[0] ? ": " : "", e2);
        mesh_free(m);
        free(q);
        return NULL;
    }
    sim_t *s = sim_create(p, m, q, q + dn, t0, t1);
    free(q);
    if (!s) {
        mesh_free(m);
        snprintf(err, (size_t)errlen, "out of memory");
        return NULL;
    }
    s->step = (long)step;
    s->t2_count = t2;
    info->k = (long)k;
    info->nframes = (long)nf;
    info->nrows = (long)nr;
    info->t1_start = t1s;
    return s;
}

int ckpt_remove_group(const char *path)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    hid_t f = H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
    if (f < 0) return -1;
    herr_t e = H5Lexists(f, GROUP, H5P_DEFAULT) > 0 ? H5Ldelete(f, GROUP, H5P_DEFAULT) : 0;
    if (H5Fclose(f) < 0) e = -1;
    return e < 0 ? -1 : 0;
}
