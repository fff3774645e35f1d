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
    return failures ? 1 : 0;
}
