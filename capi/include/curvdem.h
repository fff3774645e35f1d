/* curvdem C ABI: Hertz–Mindlin and linear-spring contact kernels for spheres and
 * superellipsoids. Link with libcurvdem_c.a (static; also -lm -lpthread -ldl) or
 * libcurvdem_c.so. Every function returns a curvdem_status; outputs are written only on
 * success. Units are SI.
 *
 * Every input is checked: a NaN or infinite value, a negative overlap, a normal that is not a
 * unit vector (| |n| - 1 | > 1e-9), or superellipsoid semi-axes outside [1e-50, 1e50] m where
 * curvatures are computed, returns CURVDEM_INVALID_PARAMETER naming the field; so does a result
 * that would not be finite (inputs that overflow double together), naming the output. */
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

/* Hertz–Mindlin stiffness of spheres of radii r_i, r_j (m) at overlap delta (m): r in (0, inf),
 * delta in [0, inf); outputs that overflow are refused naming them ("Fn", "Kn", "kn", "ks"). */
curvdem_status curvdem_hm_sphere(double r_i, double r_j, double delta,
                                 const curvdem_material *mat_i, const curvdem_material *mat_j,
                                 curvdem_hm_sphere_result *out);

/* Linear-spring normal force kn*delta, validating kn in (0, inf), ks in [0, inf), delta in
 * [0, inf) (a gap carries no force) and a finite result (field "Fn"). */
curvdem_status curvdem_linear_spring_normal_force(double kn, double ks, double delta, double *out_fn);


enum { CURVDEM_METHOD_ACCURATE = 0, CURVDEM_METHOD_PAPER = 1 };

/* Principal curvatures (1/m, rho1 >= rho2 >= 0) of both bodies at the contact and the angle
 * omega (rad) between their rho1 directions. */
typedef struct {
    double rho1_i, rho2_i, rho1_j, rho2_j, omega;
} curvdem_curvature_pair;

typedef struct {
    double alpha;     /* a/b <= 1 */
    double a, b;      /* minor and major semi-axes, m */
    double fn;        /* normal force, N */
    double kn_secant; /* N/m */
    double kn;        /* N/m */
    double kx, ky;    /* tangential stiffness along the minor and major axes, N/m */
    double ks;        /* (kx + ky)/2, N/m */
} curvdem_hm_elliptic_result;

/* Elliptical Hertz–Mindlin stiffness (paper eq. 13-25) at overlap delta (m). */
curvdem_status curvdem_hm_elliptic(const curvdem_curvature_pair *curvatures, double delta,
                                   const curvdem_material *mat_i, const curvdem_material *mat_j,
                                   int32_t method, curvdem_hm_elliptic_result *out);

typedef struct {
    double rx, ry, rz; /* semi-axes, m, (0, inf) */
    double eps1, eps2; /* exponents, (0, 2) */
} curvdem_superellipsoid;

typedef struct {
    double point[3];  /* R(theta, phi), body frame, m */
    double normal[3]; /* outward unit normal */
    double rho1, rho2; /* principal curvatures, 1/m */
    double dir1[3];   /* unit direction of rho1 (any unit tangent at umbilic points) */
} curvdem_surface_curvature;

/* Surface point, normal and principal curvatures at parametric angles (theta, phi); semi-axes
 * in [1e-50, 1e50] m (field "shape"; outside, the curvature loses all accuracy). */
curvdem_status curvdem_superellipsoid_curvature(const curvdem_superellipsoid *shape, double theta,
                                                double phi, curvdem_surface_curvature *out);

enum { CURVDEM_SHAPE_SPHERE = 0, CURVDEM_SHAPE_SUPERELLIPSOID = 1 };

typedef struct {
    int32_t kind;                 /* CURVDEM_SHAPE_*; a sphere's radius is shape.rx */
    curvdem_superellipsoid shape;
    double position[3];           /* centre, world frame, m */
    double orientation[4];        /* unit quaternion w, x, y, z (body -> world) */
} curvdem_body;

/* Per-contact warm start: zero-initialise, keep between steps. */
typedef struct {
    double normal_body_i[3];
    int32_t valid;
    double previous_body_i[3];    /* the solution before normal_body_i, or zeros */
    double gap;                   /* output: the gap when the last solve found the bodies apart, else 0 */
} curvdem_warm_start;

typedef struct {
    int32_t touching;   /* 1 if the bodies overlap (else all fields are zero) */
    int32_t status;     /* 0 converged or closed form, 1 converged through the fallback */
    uint32_t iterations;
    double delta;       /* penetration depth, m */
    double normal[3];   /* unit normal from i to j */
    double point[3];    /* contact point */
    double point_i[3];  /* deepest point of i inside j */
    double point_j[3];  /* deepest point of j inside i */
} curvdem_contact_result;

/* Contact detection; warm may be NULL. A failed solve returns CURVDEM_NOT_CONVERGED. A warm
 * start with valid != 0 must hold a finite unit normal (field "warm.normal_body_i") and a
 * previous_body_i that is zero or a finite unit normal (field "warm.previous_body_i"). */
curvdem_status curvdem_contact(const curvdem_body *body_i, const curvdem_body *body_j,
                               curvdem_warm_start *warm, curvdem_contact_result *out);

/* Curvatures of both bodies at a contact from curvdem_contact (HM needs them; LS does not).
 * The contact is checked: delta in [0, inf), a finite unit normal, finite points, poses as in
 * curvdem_contact, superellipsoid semi-axes in [1e-50, 1e50] m. */
curvdem_status curvdem_contact_curvatures(const curvdem_body *body_i, const curvdem_body *body_j,
                                          const curvdem_contact_result *contact,
                                          curvdem_curvature_pair *out);

/* The curvature bounds of curvdem's own loop: each body's curvatures are clamped to
 * [floor / L_max, ceiling / L_min] (L_max, L_min its largest and smallest semi-axis; a sphere's
 * radius for both) before the Hertz-Mindlin stiffness. Defaults 0.01 and 100: no surface flatter
 * than a sphere of 100 L_max (flat faces: A + B > 0), none sharper than L_min / 100 (tips). */
#define CURVDEM_CURVATURE_FLOOR_FACTOR 0.01
#define CURVDEM_CURVATURE_CEILING_FACTOR 100.0
typedef struct {
    double floor;   /* (0, 1] */
    double ceiling; /* [1, inf) */
} curvdem_curvature_regularisation;

/* Clamps pair's curvatures in place by each body's bounds, as curvdem's loop does; reg NULL:
 * the defaults. Refused, pair unchanged: floor or ceiling outside their ranges (fields
 * "curvature.floor", "curvature.ceiling"), a NaN or negative curvature ("pair.rho1_i", ...),
 * an invalid body. */
curvdem_status curvdem_regularise_curvatures(const curvdem_body *body_i, const curvdem_body *body_j,
                                             const curvdem_curvature_regularisation *reg,
                                             curvdem_curvature_pair *pair);

enum { CURVDEM_HISTORY_FORCE = 0, CURVDEM_HISTORY_DISPLACEMENT = 1 };

/* Tangential history of one contact: zero-initialise when the contact forms. */
typedef struct {
    double h[3];     /* stored force (N) or displacement (m) */
    int32_t sliding; /* non-zero while sliding */
} curvdem_tangential_history;

/* One step of the incremental tangential law with Coulomb slip: rotates the history into the
 * plane normal to `normal`, adds the increment du (of j relative to i), caps at mu*fn, and
 * writes the tangential force on j. Refused, with hist unchanged: ks, fn, mu outside [0, inf);
 * a normal that is not a finite unit vector (| |n| - 1 | <= 1e-9); du or hist->h not finite;
 * a force or history that overflows ("Fs", "hist.h"). */
curvdem_status curvdem_tangential_update(int32_t mode, curvdem_tangential_history *hist,
                                         const double normal[3], const double du[3], double ks,
                                         double fn, double mu, double out_fs[3]);

#ifdef __cplusplus
}
#endif

#endif /* CURVDEM_H */
