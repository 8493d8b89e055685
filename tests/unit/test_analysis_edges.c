/* Edge lengths: a hexagonal tissue has one length, sqrt(2 / (3 sqrt 3))
 * for unit hexagons; on random tissues (sheared, with T2 extrusions) the
 * lengths add up to half the summed cell perimeters (each edge is in two
 * cells, mesh_cell_area_perimeter's independent route) and there are 3
 * per live cell; the histogram's bins and short-edge counts. */
#define _POSIX_C_SOURCE 200809L
#include "testlib.h"

#include "edges.h"
#include "frames.h"
#include "synth.h"

#include <stdlib.h>
#include <unistd.h>

static char err[512];
static char dir[256];

static void hexagons_have_one_length(void)
{
    char path[512];
    snprintf(path, sizeof path, "%s/hex.h5", dir);
    synth_t s;
    synth_defaults(&s);
    s.hex_cols = 8;
    s.hex_rows = 6;
    s.frames = 2;
    s.vx = 0.7; /* moved across the box: the minimum image matters */
    s.vy = -1.3;
    CHECK(synth_write(path, &s, err, sizeof err) == AN_OK, "%s", err);
    frames_t *f;
    CHECK(frames_open(path, 0, &f, err, sizeof err) == AN_OK, "%s", err);
    double *len = malloc(sizeof(double) * 3 * (size_t)f->V / 2);
    double a = sqrt(2.0 / (3.0 * sqrt(3.0)));
    edges_hist_t h;
    CHECK(edges_hist_init(&h, 0.01) == 0, "init");
    for (int k = 0; k < f->F; k++) {
        CHECK(frames_load(f, k, err, sizeof err) == AN_OK, "%s", err);
        int n = edges_lengths(f->m, len);
        CHECK(n == 3 * f->N, "frame %d: %d edges for %d cells", k, n, f->N);
        double worst = 0;
        for (int e = 0; e < n; e++) worst = fmax(worst, fabs(len[e] - a));
        CHECK(worst < 1e-12, "frame %d: lengths up to %g from %g", k, worst, a);
        CHECK(edges_hist_add(&h, len, n) == 0, "add");
    }
    int kb = (int)floor(a / 0.01);
    CHECK(h.nbins == kb + 1 && h.count[kb] == 2 * 3 * f->N && h.total == 2 * 3 * f->N,
          "one bin: %d bins, %lld in bin %d, total %lld", h.nbins, h.count[kb], kb, h.total);
    CHECK(h.below[0] == 0 && h.below[1] == 0, "no short edges");
    edges_hist_free(&h);
    free(len);
    frames_close(f);
    remove(path);
}

static void lengths_add_up_to_half_the_perimeters(void)
{
    char path[512];
    snprintf(path, sizeof path, "%s/rnd.h5", dir);
    struct {
        double gamma;
        int t2, t1;
    } cases[] = {{0.0, 0, 0}, {0.35, 0, 10}, {-0.2, 5, 0}};
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        synth_t s;
        synth_defaults(&s);
        s.N = 150;
        s.seed = 3 + c;
        s.frames = 3;
        s.gamma = cases[c].gamma;
        s.t2 = cases[c].t2;
        s.t1_per_frame = cases[c].t1;
        CHECK(synth_write(path, &s, err, sizeof err) == AN_OK, "%s", err);
        frames_t *f;
        CHECK(frames_open(path, 0, &f, err, sizeof err) == AN_OK, "%s", err);
        double *len = malloc(sizeof(double) * 3 * (size_t)f->V / 2);
        for (int k = 0; k < f->F; k++) {
            CHECK(frames_load(f, k, err, sizeof err) == AN_OK, "%s", err);
            int n = edges_lengths(f->m, len);
            double sl = 0, sp = 0;
            for (int e = 0; e < n; e++) sl += len[e];
            for (int i = 0; i < f->N; i++) {
                if (!FRAMES_ALIVE(f, i)) continue;
                double ar, pe;
                mesh_cell_area_perimeter(f->m, i, &ar, &pe);
                sp += pe;
            }
            CHECK(n == 3 * f->alive, "case %zu frame %d: %d edges, %d live cells", c, k, n,
                  f->alive);
            CHECK_CLOSE(sl, 0.5 * sp, 1e-12);
        }
        if (cases[c].t2) CHECK(f->alive == s.N - cases[c].t2, "extruded: %d live", f->alive);
        free(len);
        frames_close(f);
    }
    remove(path);
}

static void histogram_bins(void)
{
    edges_hist_t h;
    CHECK(edges_hist_init(&h, 0.01) == 0, "init");
    double l[7] = {0.0, 0.005, 0.0099, 0.0101, 0.029, 0.031, 2.5};
    CHECK(edges_hist_add(&h, l, 7) == 0, "add");
    CHECK(h.total == 7 && h.below[0] == 3 && h.below[1] == 5, "total %lld, below %lld %lld",
          h.total, h.below[0], h.below[1]);
    CHECK(h.nbins == 251 && h.count[0] == 3 && h.count[1] == 1 && h.count[2] == 1 &&
              h.count[3] == 1 && h.count[250] == 1,
          "bins: %d, %lld %lld %lld %lld %lld", h.nbins, h.count[0], h.count[1], h.count[2],
          h.count[3], h.count[250]);
    double bad = NAN;
    CHECK(edges_hist_add(&h, &bad, 1) == -2, "NaN refused");
    edges_hist_free(&h);
}

int main(void)
{
    const char *base = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    snprintf(dir, sizeof dir, "%s/test_analysis_edges.XXXXXX", base);
    if (!mkdtemp(dir)) {
        printf("FAIL: test_analysis_edges: cannot make a temporary directory\n");
        return 1;
    }
    RUN(hexagons_have_one_length);
    RUN(lengths_add_up_to_half_the_perimeters);
    RUN(histogram_bins);
    rmdir(dir);
    TESTS_DONE();
}
