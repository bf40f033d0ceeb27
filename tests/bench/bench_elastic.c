/*
 * bench_elastic [MAX_N]: wall time of host_sim/solver/film/rs_elastic on growing grids,
 * to show the DC-FFT deformation grows like N log N (and the direct sum like
 * N^2).  Not a test: prints a table, exits 0.
 *
 * Build and run (from the repository root):
 *   gcc -std=c99 -O2 -D_POSIX_C_SOURCE=200809L -Imodel -Ihost_sim \
 *       tests/bench/bench_elastic.c host_sim/solver/film/rs_elastic.c -o build/host/bench_elastic -lm
 *   build/host/bench_elastic          # square grids up to 1024 x 1024
 *
 * Columns: grid (nx x ny cells), padded FFT size (mx x my), plan time, time
 * per rs_elastic_deform call (best of several batches), the ratio of that time
 * to the previous row's (each row doubles both nx and ny: 4x the cells), the
 * ratio an exact N log N law predicts for the padded sizes, and the direct
 * O(N^2) sum where it is affordable.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "rs_elastic.h"

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static volatile double sink;

/* best time per call over batches of deform calls filling >= ~0.3 s in total */
static double time_deform(const rs_elastic_plan_t *pl, rs_elastic_work_t *w, const double *p,
                          double *v)
{
    double best = 1e30;
    int reps = 1;
    int batch;
    double t0 = now_s();
    (void)rs_elastic_deform(pl, w, p, v); /* warm up */
    {
        const double t1 = now_s() - t0;
        reps = (t1 > 0.05) ? 1 : (int)(0.05 / (t1 + 1e-9)) + 1;
    }
    for (batch = 0; batch < 6; ++batch) {
        int r;
        double t;
        t0 = now_s();
        for (r = 0; r < reps; ++r) {
            (void)rs_elastic_deform(pl, w, p, v);
        }
        t = (now_s() - t0) / reps;
        if (t < best) {
            best = t;
        }
    }
    sink = v[0];
    return best;
}

static void run(size_t nx0, size_t ny0, size_t max_n, const char *title)
{
    double prev_t = 0.0;
    double prev_m = 0.0;
    double prev_d = 0.0;
    size_t k;
    printf("\n%s\n", title);
    printf("%11s %11s %9s %11s %8s %8s %11s %8s\n", "grid", "padded", "plan_s", "deform_s",
           "ratio", "NlogN", "direct_s", "ratio");
    for (k = 1; nx0 * k <= max_n && ny0 * k <= max_n; k *= 2) {
        const size_t nx = nx0 * k;
        const size_t ny = ny0 * k;
        rs_elastic_plan_t pl;
        rs_elastic_work_t w;
        double *p = malloc(nx * ny * sizeof *p);
        double *v = malloc(nx * ny * sizeof *v);
        double t0;
        double tp;
        double td;
        double tdir = 0.0;
        double m;
        size_t i;
        char grid[32];
        char pad[32];
        if (p == NULL || v == NULL) {
            printf("out of memory at %zu x %zu\n", nx, ny);
            free(p);
            free(v);
            return;
        }
        for (i = 0; i < nx * ny; ++i) {
            p[i] = 1e7 * (0.5 + 0.5 * sin(0.37 * (double)i));
        }
        t0 = now_s();
        if (rs_elastic_plan_init(&pl, nx, ny, 4.4e-3 / (double)nx, 0.88 / (double)ny, 1.06e11) != RS_OK ||
            rs_elastic_work_init(&w, &pl) != RS_OK) {
            printf("plan failed at %zu x %zu\n", nx, ny);
            free(p);
            free(v);
            return;
        }
        tp = now_s() - t0;
        td = time_deform(&pl, &w, p, v);
        if (nx * ny <= 128u * 128u) {
            t0 = now_s();
            (void)rs_elastic_deform_direct(&pl, p, v);
            tdir = now_s() - t0;
        }
        m = (double)pl.mx * (double)pl.my;
        snprintf(grid, sizeof grid, "%zux%zu", nx, ny);
        snprintf(pad, sizeof pad, "%zux%zu", pl.mx, pl.my);
        printf("%11s %11s %9.4f %11.3e", grid, pad, tp, td);
        if (prev_t > 0.0) {
            printf(" %8.2f %8.2f", td / prev_t, (m * log(m)) / (prev_m * log(prev_m)));
        } else {
            printf(" %8s %8s", "-", "-");
        }
        if (tdir > 0.0) {
            printf(" %11.3e", tdir);
            if (prev_d > 0.0) {
                printf(" %8.2f", tdir / prev_d);
            }
        }
        printf("\n");
        prev_t = td;
        prev_m = m;
        prev_d = tdir;
        rs_elastic_work_free(&w);
        rs_elastic_plan_free(&pl);
        free(p);
        free(v);
    }
}

int main(int argc, char **argv)
{
    size_t max_n = 1024;
    if (argc > 1) {
        max_n = (size_t)strtoul(argv[1], NULL, 10);
    }
    printf("rs_elastic DC-FFT: time per deformation call (each row doubles nx and ny)\n");
    printf("N log N ratio for 4x the cells: 4 log(4M)/log(M), M = padded cells\n");
    run(16, 16, max_n, "square grids");
    run(15, 100, max_n, "ring-like grids (axial x circumferential), not powers of two");
    return 0;
}
