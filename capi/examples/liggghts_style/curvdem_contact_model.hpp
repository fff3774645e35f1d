// A contact model in the shape of a LIGGGHTS granular model (surface -> normal -> tangential
// parts sharing one plain data record), calling the curvdem C ABI for each part.
//
// Wiring into a solver's pair loop (per neighbour pair i-j, per step):
//   1. keep one PairHistory per pair in the solver's contact-history storage (LIGGGHTS:
//      fix contact/history; YADE: the interaction's physics object); zero it when the pair
//      is first seen;
//   2. fill ContactData with both bodies' shapes and poses and the relative velocity at the
//      contact point (the solver owns integration, so it supplies v_rel);
//   3. call ContactModel::step(data, history, dt); on return, when data.touching, apply
//      data.force to j and -data.force to i at data.contact.point (torques from the lever
//      arms point - x_i and point - x_j);
//   4. when the pair separates, reset its PairHistory.
// Every call returns a curvdem_status; this example turns failures into exceptions that name
// the field, which a solver would turn into its own error().
#pragma once

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "curvdem.h"

namespace curvdem_example {

inline void check(const curvdem_status &s, const char *what) {
    if (s.code != CURVDEM_OK) {
        throw std::runtime_error(std::string(what) + ": code " + std::to_string(s.code) + ", field " + s.field + ", valid " + s.range);
    }
}

// The plain record shared by the three parts (LIGGGHTS' SurfacesIntersectData analogue).
struct ContactData {
    curvdem_body body_i{}, body_j{};
    curvdem_material mat_i{}, mat_j{};
    double friction = 0.3;
    std::array<double, 3> v_rel{};   // velocity of j relative to i at the contact point
    // filled by the surface part
    bool touching = false;
    curvdem_contact_result contact{};
    curvdem_curvature_pair curvatures{};
    // filled by the normal part
    double fn = 0.0, ks = 0.0;
    // filled by the tangential part
    std::array<double, 3> fs{};
    std::array<double, 3> force{};   // total force on j
};

// Per-pair state kept by the solver between steps.
struct PairHistory {
    curvdem_warm_start warm{};
    curvdem_tangential_history tangential{};
};

// Surface part: contact detection (warm-started) and, for Hertz-Mindlin, the curvatures.
struct SurfaceModelCurvdem {
    void collide(ContactData &d, PairHistory &h) const {
        check(curvdem_contact(&d.body_i, &d.body_j, &h.warm, &d.contact), "curvdem_contact");
        d.touching = d.contact.touching != 0;
        if (d.touching) {
            check(curvdem_contact_curvatures(&d.body_i, &d.body_j, &d.contact, &d.curvatures), "curvdem_contact_curvatures");
        }
    }
};

// Normal part: elliptical Hertz-Mindlin (the sphere formula is its exact limit).
struct NormalModelHertzMindlinElliptic {
    int32_t method = CURVDEM_METHOD_ACCURATE;
    void force(ContactData &d) const {
        curvdem_hm_elliptic_result hm;
        check(curvdem_hm_elliptic(&d.curvatures, d.contact.delta, &d.mat_i, &d.mat_j, method, &hm), "curvdem_hm_elliptic");
        d.fn = hm.fn;
        d.ks = hm.ks;
    }
};

// Tangential part: incremental no-slip Mindlin stiffness with Coulomb slip and history.
struct TangentialModelIncremental {
    int32_t mode = CURVDEM_HISTORY_FORCE;
    void force(ContactData &d, PairHistory &h, double dt) const {
        const double *n = d.contact.normal;
        double vn = d.v_rel[0] * n[0] + d.v_rel[1] * n[1] + d.v_rel[2] * n[2];
        double du[3];
        for (int k = 0; k < 3; k++) du[k] = (d.v_rel[k] - vn * n[k]) * dt;
        double fs[3];
        check(curvdem_tangential_update(mode, &h.tangential, n, du, d.ks, d.fn, d.friction, fs), "curvdem_tangential_update");
        for (int k = 0; k < 3; k++) d.fs[k] = fs[k];
    }
};

template <class Surface, class Normal, class Tangential>
struct ContactModel {
    Surface surface;
    Normal normal;
    Tangential tangential;
    void step(ContactData &d, PairHistory &h, double dt) const {
        surface.collide(d, h);
        if (!d.touching) {
            h = PairHistory{};
            d.force = {0.0, 0.0, 0.0};
            return;
        }
        normal.force(d);
        tangential.force(d, h, dt);
        // The normal force pushes j away from i: along +n on j.
        for (int k = 0; k < 3; k++) d.force[k] = d.fn * d.contact.normal[k] + d.fs[k];
    }
};

using HertzMindlinSuperellipsoid = ContactModel<SurfaceModelCurvdem, NormalModelHertzMindlinElliptic, TangentialModelIncremental>;

}  // namespace curvdem_example
