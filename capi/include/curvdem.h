/* curvdem C ABI: Hertz–Mindlin and linear-spring contact kernels for spheres and
 * superellipsoids. Link with libcurvdem_c.a (static; also -lm -lpthread -ldl) or
 * libcurvdem_c.so. Every function returns a curvdem_status; outputs are written only on
 * success. Units are SI. */
#ifndef CURVDEM_H
#define CURVDEM_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

enum {
    CURVDEM_OK = 0,
    CURVDEM_INVALID_PARAMETER = 1, /* field/value/range say which input is out of range */
    CURVDEM_NOT_CONVERGED = 2,     /* an iteration did not converge; field names it */
    CURVDEM_UNSUPPORTED = 3,       /* e.g. a shape pair without a contact routine */
    CURVDEM_NULL_POINTER = 4,      /* field names the NULL argument */
    CURVDEM_PANIC = 5              /* internal error caught at the boundary */
};

typedef struct {
    int32_t code;
    double value;     /* the offending value, NaN if not applicable */
    char field[32];   /* NUL-terminated field name */
    char range[64];   /* NUL-terminated valid range */
} curvdem_status;

typedef struct {
    double shear_modulus; /* G, Pa, (0, inf) */
    double poisson;       /* nu, [0, 0.5] */
} curvdem_material;

typedef struct {
    double fn;        /* normal force, N */
    double kn_secant; /* Fn/delta, N/m */
    double kn;        /* dFn/ddelta, N/m */
    double ks;        /* tangential no-slip stiffness, N/m */
} curvdem_hm_sphere_result;

/* Hertz–Mindlin stiffness of spheres of radii r_i, r_j (m) at overlap delta (m). */
curvdem_status curvdem_hm_sphere(double r_i, double r_j, double delta,
                                 const curvdem_material *mat_i, const curvdem_material *mat_j,
                                 curvdem_hm_sphere_result *out);

/* Linear-spring normal force kn*delta, validating kn in (0, inf) and ks in [0, inf). */
curvdem_status curvdem_linear_spring_normal_force(double kn, double ks, double delta, double *out_fn);

#ifdef __cplusplus
}
#endif

#endif /* CURVDEM_H */
