#define _POSIX_C_SOURCE 200809L /* mkdir */
#include "vtk.h"

#include "observables.h"
#include "snapshot.h"
#include "velocity.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

void vtk_base64(const unsigned char *src, size_t n, char *dst)
{
    static const char tab[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    size_t o = 0;
    for (size_t i = 0; i < n; i += 3) {
        uint32_t b = (uint32_t)src[i] << 16;
        if (i + 1 < n) b |= (uint32_t)src[i + 1] << 8;
        if (i + 2 < n) b |= src[i + 2];
        dst[o++] = tab[(b >> 18) & 63];
        dst[o++] = tab[(b >> 12) & 63];
        dst[o++] = i + 1 < n ? tab[(b >> 6) & 63] : '=';
        dst[o++] = i + 2 < n ? tab[b & 63] : '=';
    }
    dst[o] = '\0';
}

static const char *byte_order(void)
{
    unsigned one = 1;
    unsigned char first;
    memcpy(&first, &one, 1);
    return first ? "LittleEndian" : "BigEndian";
}

/* Scratch for one encoded array: the UInt64 byte count, then the data. */
typedef struct {
    unsigned char *raw;
    char *b64;
    size_t cap;
} enc_t;

static int enc_reserve(enc_t *e, size_t nbytes)
{
    if (nbytes + 8 <= e->cap) return 0;
    size_t cap = 2 * (nbytes + 8);
    unsigned char *r = realloc(e->raw, cap);
    if (!r) return -1;
    e->raw = r;
    char *b = realloc(e->b64, 4 * (cap / 3 + 1) + 1);
    if (!b) return -1;
    e->b64 = b;
    e->cap = cap;
    return 0;
}

/* One <DataArray> of n values of elsize bytes (ncomp per tuple), inline
 * binary: base64 of the byte count (UInt64) followed by the data. */
static int put_array(FILE *o, enc_t *e, const char *type, const char *name, int ncomp,
                     const void *data, size_t n, size_t elsize, const char *extra)
{
    size_t nbytes = n * elsize;
    if (enc_reserve(e, nbytes) != 0) return -1;
    uint64_t h = (uint64_t)nbytes;
    memcpy(e->raw, &h, 8);
    if (nbytes) memcpy(e->raw + 8, data, nbytes);
    vtk_base64(e->raw, nbytes + 8, e->b64);
    fprintf(o, "        <DataArray type=\"%s\"", type);
    if (name) fprintf(o, " Name=\"%s\"", name);
    fprintf(o, " NumberOfComponents=\"%d\"%s format=\"binary\">\n          %s\n        </DataArray>\n",
            ncomp, extra ? extra : "", e->b64);
    return 0;
}

/* Per-cell quantities written as scalar Float64 arrays, by obs name. */
static const char *const scalar_names[] = {"q", "Qxx", "Qxy", "area", "perimeter",
                                           "shape_index", "sides"};
#define NSCALAR (int)(sizeof scalar_names / sizeof scalar_names[0])
static const char *const stress_names[] = {"sxx", "sxy", "syy"};

typedef struct {
    int ncell, npt;
    int32_t *id;
    double *pts;           /* [3 npt] */
    int64_t *conn, *offs;  /* [npt], [ncell] */
    double *val;           /* [(NSCALAR + 3) ncell] */
    double *dir, *vel;     /* [3 ncell] */
    enc_t enc;
} buf_t;

static void buf_free(buf_t *b)
{
    free(b->id);
    free(b->pts);
    free(b->conn);
    free(b->offs);
    free(b->val);
    free(b->dir);
    free(b->vel);
    free(b->enc.raw);
    free(b->enc.b64);
}

static int buf_alloc(buf_t *b, int N)
{
    size_t n = (size_t)N, np = n * MESH_KMAX;
    b->id = malloc(sizeof(int32_t) * n);
    b->pts = malloc(sizeof(double) * 3 * np);
    b->conn = malloc(sizeof(int64_t) * np);
    b->offs = malloc(sizeof(int64_t) * n);
    b->val = malloc(sizeof(double) * (NSCALAR + 3) * n);
    b->dir = malloc(sizeof(double) * 3 * n);
    b->vel = malloc(sizeof(double) * 3 * n);
    return b->id && b->pts && b->conn && b->offs && b->val && b->dir && b->vel ? 0 : -1;
}

/* The loaded frame of f as polygons and cell values in b. */
static void fill(buf_t *b, const frames_t *f, const obs_ws_t *ow, double alpha, int stress,
                 const vel_ws_t *vw)
{
    const mesh_t *m = f->m;
    double px[MESH_KMAX], py[MESH_KMAX];
    int idx[NSCALAR + 3], nq = NSCALAR + (stress ? 3 : 0);
    for (int i = 0; i < NSCALAR; i++) idx[i] = obs_cell_index(scalar_names[i]);
    for (int i = 0; i < 3; i++) idx[NSCALAR + i] = obs_cell_index(stress_names[i]);
    int ith = obs_cell_index("theta");
    b->ncell = b->npt = 0;
    for (int c = 0; c < f->N; c++) {
        if (!FRAMES_ALIVE(f, c)) continue;
        int j = b->ncell, n = snap_polygon(m, c, f->cx[c], f->cy[c], px, py);
        for (int v = 0; v < n; v++) {
            b->pts[3 * b->npt] = px[v];
            b->pts[3 * b->npt + 1] = py[v];
            b->pts[3 * b->npt + 2] = 0.0;
            b->conn[b->npt] = b->npt;
            b->npt++;
        }
        b->offs[j] = b->npt;
        b->id[j] = c;
        for (int i = 0; i < nq; i++)
            b->val[(size_t)i * (size_t)f->N + (size_t)j] =
                obs_cell_value(ow, m, f->Qxx, f->Qxy, alpha, idx[i], c);
        double th = obs_cell_value(ow, m, f->Qxx, f->Qxy, alpha, ith, c);
        b->dir[3 * j] = cos(th);
        b->dir[3 * j + 1] = sin(th);
        b->dir[3 * j + 2] = 0.0;
        if (vw) {
            b->vel[3 * j] = vw->vx[c];
            b->vel[3 * j + 1] = vw->vy[c];
            b->vel[3 * j + 2] = 0.0;
        }
        b->ncell++;
    }
}

static int write_vtp(const char *path, buf_t *b, int N, int stress, int vel, double t, int k)
{
    FILE *o = fopen(path, "w");
    if (!o) return -1;
    int e = 0;
    int32_t k32 = k;
    fprintf(o, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" "
               "byte_order=\"%s\" header_type=\"UInt64\">\n  <PolyData>\n    <FieldData>\n",
            byte_order());
    e |= put_array(o, &b->enc, "Float64", "TimeValue", 1, &t, 1, 8, " NumberOfTuples=\"1\"");
    e |= put_array(o, &b->enc, "Int32", "frame", 1, &k32, 1, 4, " NumberOfTuples=\"1\"");
    fprintf(o, "    </FieldData>\n    <Piece NumberOfPoints=\"%d\" NumberOfVerts=\"0\" "
               "NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"%d\">\n"
               "      <CellData Scalars=\"q\" Vectors=\"director\">\n",
            b->npt, b->ncell);
    size_t nc = (size_t)b->ncell;
    e |= put_array(o, &b->enc, "Int32", "cell", 1, b->id, nc, 4, NULL);
    e |= put_array(o, &b->enc, "Float64", "q", 1, b->val, nc, 8, NULL);
    e |= put_array(o, &b->enc, "Float64", "director", 3, b->dir, 3 * nc, 8, NULL);
    for (int i = 1; i < NSCALAR; i++)
        e |= put_array(o, &b->enc, "Float64", scalar_names[i], 1, b->val + (size_t)i * (size_t)N,
                       nc, 8, NULL);
    if (stress)
        for (int i = 0; i < 3; i++)
            e |= put_array(o, &b->enc, "Float64", stress_names[i], 1,
                           b->val + (size_t)(NSCALAR + i) * (size_t)N, nc, 8, NULL);
    if (vel) e |= put_array(o, &b->enc, "Float64", "velocity", 3, b->vel, 3 * nc, 8, NULL);
    fprintf(o, "      </CellData>\n      <Points>\n");
    e |= put_array(o, &b->enc, "Float64", "Points", 3, b->pts, 3 * (size_t)b->npt, 8, NULL);
    fprintf(o, "      </Points>\n      <Polys>\n");
    e |= put_array(o, &b->enc, "Int64", "connectivity", 1, b->conn, (size_t)b->npt, 8, NULL);
    e |= put_array(o, &b->enc, "Int64", "offsets", 1, b->offs, nc, 8, NULL);
    fprintf(o, "      </Polys>\n    </Piece>\n  </PolyData>\n</VTKFile>\n");
    if (ferror(o)) e = -1;
    if (fclose(o) != 0) e = -1;
    return e ? -1 : 0;
}

static int finish_file(const char *tmp, const char *final)
{
    return rename(tmp, final) == 0 ? 0 : -1;
}

int vtk_export(frames_t *f, const char *path, const char *dir, int k0, int k1, int every,
               FILE *out, void (*progress)(int done, int total), char *err, int errlen)
{
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        snprintf(err, (size_t)errlen, "out: cannot create directory %s: %s", dir, strerror(errno));
        return AN_EINPUT;
    }
    struct stat st;
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
        snprintf(err, (size_t)errlen, "out: %s is not a directory", dir);
        return AN_EINPUT;
    }
    /* BASE: the file name without directories and .h5 */
    const char *slash = strrchr(path, '/');
    char base[256];
    snprintf(base, sizeof base, "%s", slash ? slash + 1 : path);
    size_t bl = strlen(base);
    if (bl > 3 && strcmp(base + bl - 3, ".h5") == 0) base[bl - 3] = '\0';

    mech_params_t mp = {1.0, 1.0, 0.1, 0.0};
    double alpha = 0.0;
    char e2[256];
    int stress = frames_params(f, &mp, &alpha, e2, sizeof e2) == AN_OK;
    if (!stress) {
        mp = (mech_params_t){1.0, 1.0, 0.1, 0.0};
        alpha = 0.0;
    }
    int vel = f->vel_saved || f->F >= 2;
    int total = (k1 - k0) / every + 1, done = 0, rc = AN_OK;
    buf_t b;
    memset(&b, 0, sizeof b);
    obs_ws_t *ow = obs_ws_alloc(f->N, f->V);
    vel_ws_t *vw = vel ? vel_ws_alloc(f->N) : NULL;
    double *times = malloc(sizeof(double) * (size_t)total);
    size_t plen = strlen(dir) + strlen(base) + 32;
    char *fpath = malloc(plen), *tpath = malloc(plen + 4);
    if (!ow || (vel && !vw) || !times || !fpath || !tpath || buf_alloc(&b, f->N) != 0) {
        snprintf(err, (size_t)errlen, "out of memory");
        rc = AN_EFAIL;
        goto done;
    }
    fprintf(out, "# VTK XML PolyData, one file per frame, and %s/%s.pvd (ParaView time series)\n",
            dir, base);
    fprintf(out, "# cell data: cell q director Qxx Qxy area perimeter shape_index sides%s%s\n",
            stress ? " sxx sxy syy" : " (no stress: model parameters missing)",
            vel ? " velocity" : " (no velocity: one frame)");
    fprintf(out, "frame\ttime\tfile\tcells\n");
    for (int k = k0; k <= k1; k += every) {
        if (vel && (rc = vel_frame(vw, f, k, err, errlen))) goto done;
        if ((rc = frames_load(f, k, err, errlen))) goto done;
        obs_t o;
        if ((rc = obs_compute(ow, f->m, f->Qxx, f->Qxy, &mp, alpha, &o, e2, sizeof e2))) {
            snprintf(err, (size_t)errlen, "frame %d: %s", k, e2);
            goto done;
        }
        fill(&b, f, ow, alpha, stress, vw);
        snprintf(fpath, plen, "%s/%s_%06d.vtp", dir, base, k);
        snprintf(tpath, plen + 4, "%s.tmp", fpath);
        if (write_vtp(tpath, &b, f->N, stress, vel, f->t, k) != 0 ||
            finish_file(tpath, fpath) != 0) {
            remove(tpath);
            snprintf(err, (size_t)errlen, "cannot write %s", fpath);
            rc = AN_EFAIL;
            goto done;
        }
        fprintf(out, "%d\t%.10g\t%s_%06d.vtp\t%d\n", k, f->t, base, k, b.ncell);
        times[done++] = f->t;
        if (progress) progress(done, total);
    }
    snprintf(fpath, plen, "%s/%s.pvd", dir, base);
    snprintf(tpath, plen + 4, "%s.tmp", fpath);
    FILE *p = fopen(tpath, "w");
    int pe = p == NULL;
    if (p) {
        fprintf(p, "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
                   "byte_order=\"%s\">\n  <Collection>\n",
                byte_order());
        for (int i = 0, k = k0; i < done; i++, k += every)
            fprintf(p, "    <DataSet timestep=\"%.17g\" group=\"\" part=\"0\" file=\"%s_%06d.vtp\"/>\n",
                    times[i], base, k);
        fprintf(p, "  </Collection>\n</VTKFile>\n");
        pe |= ferror(p) != 0;
        pe |= fclose(p) != 0;
    }
    if (pe || finish_file(tpath, fpath) != 0) {
        remove(tpath);
        snprintf(err, (size_t)errlen, "cannot write %s", fpath);
        rc = AN_EFAIL;
        goto done;
    }
    rc = AN_OK;
done:
    buf_free(&b);
    obs_ws_free(ow);
    vel_ws_free(vw);
    free(times);
    free(fpath);
    free(tpath);
    return rc;
}
