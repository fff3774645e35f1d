/* Calls the curvdem C ABI on fixed inputs and prints every result as the hexadecimal bit
 * pattern of the double, one "name bits" line each, so that the Rust side can compare them
 * with its own results bit for bit. Error paths print their code and field. */
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "curvdem.h"

static void put(const char *name, double v) {
    uint64_t bits;
    memcpy(&bits, &v, sizeof bits);
    printf("%s %016" PRIx64 "\n", name, bits);
}

static int failures = 0;

static void expect_code(const char *what, curvdem_status s, int32_t code, const char *field) {
    if (s.code != code || (field && strcmp(s.field, field) != 0)) {
        fprintf(stderr, "%s: got code %d field '%s' range '%s', want code %d field '%s'\n", what,
                (int)s.code, s.field, s.range, (int)code, field ? field : "");
        failures++;
    }
    printf("status %s %d %s\n", what, (int)s.code, s.field);
}

int main(void) {
    curvdem_material quartz = {29e9, 0.31}, steel = {79e9, 0.29};
    curvdem_hm_sphere_result hm;
    double radii[3][2] = {{3.5e-4, 3.5e-4}, {3.0e-4, 4.2e-4}, {1e-3, 2.5e-3}};
    double deltas[3] = {1e-8, 3.3e-7, 1e-5};
    for (int r = 0; r < 3; r++) {
        for (int d = 0; d < 3; d++) {
            char name[64];
            curvdem_status s = curvdem_hm_sphere(radii[r][0], radii[r][1], deltas[d], &quartz, &steel, &hm);
            expect_code("hm_sphere", s, CURVDEM_OK, NULL);
            snprintf(name, sizeof name, "hm_sphere_%d_%d_fn", r, d); put(name, hm.fn);
            snprintf(name, sizeof name, "hm_sphere_%d_%d_kn_secant", r, d); put(name, hm.kn_secant);
            snprintf(name, sizeof name, "hm_sphere_%d_%d_kn", r, d); put(name, hm.kn);
            snprintf(name, sizeof name, "hm_sphere_%d_%d_ks", r, d); put(name, hm.ks);
        }
    }
    curvdem_material bad = {29e9, 0.7};
    expect_code("bad_nu", curvdem_hm_sphere(1e-3, 1e-3, 1e-6, &bad, &quartz, &hm), CURVDEM_INVALID_PARAMETER, "nu");
    expect_code("bad_radius", curvdem_hm_sphere(-1e-3, 1e-3, 1e-6, &quartz, &quartz, &hm), CURVDEM_INVALID_PARAMETER, "R_i");
    expect_code("null_out", curvdem_hm_sphere(1e-3, 1e-3, 1e-6, &quartz, &quartz, NULL), CURVDEM_NULL_POINTER, "out");
    expect_code("nan_delta", curvdem_hm_sphere(1e-3, 1e-3, NAN, &quartz, &quartz, &hm), CURVDEM_INVALID_PARAMETER, "delta");
    double f;
    expect_code("ls", curvdem_linear_spring_normal_force(3e5, 3e5, 2e-7, &f), CURVDEM_OK, NULL);
    put("ls_fn", f);
    expect_code("ls_bad_kn", curvdem_linear_spring_normal_force(0.0, 3e5, 2e-7, &f), CURVDEM_INVALID_PARAMETER, "kn");

    /* Curvature of superellipsoids at parametric angles. */
    curvdem_superellipsoid shapes[3] = {{1e-3, 1e-3, 1.5e-3, 0.5, 0.5}, {4e-4, 3e-4, 5e-4, 1.4, 0.8}, {1e-3, 1e-3, 1e-3, 1.0, 1.0}};
    double angles[4][2] = {{0.3, 0.2}, {1.2, -0.7}, {0.0, 0.0}, {2.5, 1.5}};
    for (int k = 0; k < 3; k++) {
        for (int a = 0; a < 4; a++) {
            curvdem_surface_curvature sc;
            char name[64];
            expect_code("curvature", curvdem_superellipsoid_curvature(&shapes[k], angles[a][0], angles[a][1], &sc), CURVDEM_OK, NULL);
            for (int c = 0; c < 3; c++) {
                snprintf(name, sizeof name, "curv_%d_%d_p%d", k, a, c); put(name, sc.point[c]);
                snprintf(name, sizeof name, "curv_%d_%d_n%d", k, a, c); put(name, sc.normal[c]);
                snprintf(name, sizeof name, "curv_%d_%d_d%d", k, a, c); put(name, sc.dir1[c]);
            }
            snprintf(name, sizeof name, "curv_%d_%d_rho1", k, a); put(name, sc.rho1);
            snprintf(name, sizeof name, "curv_%d_%d_rho2", k, a); put(name, sc.rho2);
        }
    }
    curvdem_superellipsoid bad_shape = {1e-3, 1e-3, 1e-3, 2.5, 1.0};
    curvdem_surface_curvature sc_bad;
    expect_code("bad_eps1", curvdem_superellipsoid_curvature(&bad_shape, 0.1, 0.1, &sc_bad), CURVDEM_INVALID_PARAMETER, "eps1");

    /* Elliptical Hertz-Mindlin, both methods. */
    curvdem_curvature_pair curv[3] = {{2000.0, 1000.0, 1500.0, 500.0, 0.4}, {3000.0, 3000.0, 3000.0, 3000.0, 0.0}, {1e5, 10.0, 2e4, 5.0, 1.1}};
    for (int k = 0; k < 3; k++) {
        for (int m = 0; m < 2; m++) {
            for (int d = 0; d < 3; d++) {
                curvdem_hm_elliptic_result he;
                char name[64];
                expect_code("hm_elliptic", curvdem_hm_elliptic(&curv[k], deltas[d], &quartz, &steel, m, &he), CURVDEM_OK, NULL);
                double v[9] = {he.alpha, he.a, he.b, he.fn, he.kn_secant, he.kn, he.kx, he.ky, he.ks};
                for (int q = 0; q < 9; q++) { snprintf(name, sizeof name, "hme_%d_%d_%d_%d", k, m, d, q); put(name, v[q]); }
            }
        }
    }
    curvdem_hm_elliptic_result he_bad;
    expect_code("bad_method", curvdem_hm_elliptic(&curv[0], 1e-7, &quartz, &quartz, 7, &he_bad), CURVDEM_INVALID_PARAMETER, "method");

    /* Contact detection and contact curvatures, cold then warm. */
    double qa[4] = {0.9238795325112867, 0.0, 0.3826834323650898, 0.0};
    double qb[4] = {0.8775825618903728, 0.479425538604203, 0.0, 0.0};
    curvdem_body bodies[4] = {
        {CURVDEM_SHAPE_SUPERELLIPSOID, {1e-3, 1e-3, 1.5e-3, 0.5, 0.5}, {0.0, 0.0, 0.0}, {qa[0], qa[1], qa[2], qa[3]}},
        {CURVDEM_SHAPE_SUPERELLIPSOID, {8e-4, 1e-3, 1.2e-3, 1.4, 1.2}, {2.1e-3, 3e-4, -1e-4}, {qb[0], qb[1], qb[2], qb[3]}},
        {CURVDEM_SHAPE_SPHERE, {9e-4, 0.0, 0.0, 1.0, 1.0}, {-1.6e-3, 6e-4, 2e-4}, {1.0, 0.0, 0.0, 0.0}},
        {CURVDEM_SHAPE_SPHERE, {7e-4, 0.0, 0.0, 1.0, 1.0}, {-1.5e-3, 2.0e-3, 2e-4}, {1.0, 0.0, 0.0, 0.0}},
    };
    int pairs[3][2] = {{0, 1}, {2, 0}, {2, 3}};
    for (int p = 0; p < 3; p++) {
        curvdem_warm_start ws = {{0.0, 0.0, 0.0}, 0, {0.0, 0.0, 0.0}, 0.0};
        for (int pass = 0; pass < 2; pass++) {
            curvdem_contact_result cr;
            curvdem_curvature_pair cc;
            char name[64];
            expect_code("contact", curvdem_contact(&bodies[pairs[p][0]], &bodies[pairs[p][1]], &ws, &cr), CURVDEM_OK, NULL);
            if (!cr.touching) { fprintf(stderr, "pair %d not touching\n", p); failures++; continue; }
            expect_code("contact_curvatures", curvdem_contact_curvatures(&bodies[pairs[p][0]], &bodies[pairs[p][1]], &cr, &cc), CURVDEM_OK, NULL);
            snprintf(name, sizeof name, "contact_%d_%d_delta", p, pass); put(name, cr.delta);
            for (int c = 0; c < 3; c++) {
                snprintf(name, sizeof name, "contact_%d_%d_n%d", p, pass, c); put(name, cr.normal[c]);
                snprintf(name, sizeof name, "contact_%d_%d_c%d", p, pass, c); put(name, cr.point[c]);
            }
            double v[5] = {cc.rho1_i, cc.rho2_i, cc.rho1_j, cc.rho2_j, cc.omega};
            for (int q = 0; q < 5; q++) { snprintf(name, sizeof name, "contact_%d_%d_k%d", p, pass, q); put(name, v[q]); }
            /* the loop's curvature bounds, defaults (NULL) and explicit factors */
            curvdem_curvature_pair cd = cc, cx = cc;
            curvdem_curvature_regularisation rg = {0.5, 2.0};
            expect_code("regularise", curvdem_regularise_curvatures(&bodies[pairs[p][0]], &bodies[pairs[p][1]], NULL, &cd), CURVDEM_OK, NULL);
            expect_code("regularise", curvdem_regularise_curvatures(&bodies[pairs[p][0]], &bodies[pairs[p][1]], &rg, &cx), CURVDEM_OK, NULL);
            double w[10] = {cd.rho1_i, cd.rho2_i, cd.rho1_j, cd.rho2_j, cd.omega, cx.rho1_i, cx.rho2_i, cx.rho1_j, cx.rho2_j, cx.omega};
            for (int q = 0; q < 10; q++) { snprintf(name, sizeof name, "contact_%d_%d_r%d", p, pass, q); put(name, w[q]); }
        }
    }

    /* Tangential law: a ramp past sliding with a turning normal, both history modes. */
    for (int mode = 0; mode < 2; mode++) {
        curvdem_tangential_history th = {{0.0, 0.0, 0.0}, 0};
        for (int step = 0; step < 6; step++) {
            double ang = 0.05 * step;
            double n[3] = {cos(ang), sin(ang), 0.0};
            double du[3] = {-1e-7 * sin(ang), 1e-7 * cos(ang), 3e-8};
            double fs[3];
            char name[64];
            expect_code("tangential", curvdem_tangential_update(mode, &th, n, du, 3e5, 0.05 + 0.01 * step, 0.3, fs), CURVDEM_OK, NULL);
            for (int c = 0; c < 3; c++) { snprintf(name, sizeof name, "tan_%d_%d_f%d", mode, step, c); put(name, fs[c]); }
            snprintf(name, sizeof name, "tan_%d_%d_sliding", mode, step); put(name, (double)th.sliding);
        }
    }
    double fs_dummy[3], n0[3] = {1.0, 0.0, 0.0};
    curvdem_tangential_history th0 = {{0.0, 0.0, 0.0}, 0};
    expect_code("bad_mu", curvdem_tangential_update(0, &th0, n0, n0, 3e5, 0.1, -0.3, fs_dummy), CURVDEM_INVALID_PARAMETER, "mu");
    curvdem_curvature_pair kp = {1.0, 1.0, 1.0, 1.0, 0.0};
    curvdem_curvature_regularisation bad_floor = {0.0, 100.0};
    expect_code("bad_floor", curvdem_regularise_curvatures(&bodies[0], &bodies[1], &bad_floor, &kp), CURVDEM_INVALID_PARAMETER, "curvature.floor");
    return failures ? 1 : 0;
}
