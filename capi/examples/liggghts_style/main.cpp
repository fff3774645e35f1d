// Drives the LIGGGHTS-style contact model through a short kinematic approach of two
// superellipsoids with sliding, and checks what a pair loop relies on: no contact before
// touching, a normal force that grows with the overlap, a tangential force capped at mu*Fn,
// and a history reset on separation. Exit code 0 when all hold.
#include <cstdio>

#include "curvdem_contact_model.hpp"

using namespace curvdem_example;

int main() {
    HertzMindlinSuperellipsoid model;
    ContactData d;
    d.body_i = {CURVDEM_SHAPE_SUPERELLIPSOID, {3.5e-4, 3.5e-4, 5.0e-4, 0.7, 0.7}, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0, 0.0}};
    d.body_j = {CURVDEM_SHAPE_SUPERELLIPSOID, {3.0e-4, 4.0e-4, 3.0e-4, 1.3, 1.1}, {6.68e-4, 1.0e-5, 0.0}, {0.9238795325112867, 0.0, 0.0, 0.3826834323650898}};
    d.mat_i = d.mat_j = {29e9, 0.31};
    d.v_rel = {-1e-3, 2e-3, 0.0};
    PairHistory h;
    const double dt = 1e-6;
    int failures = 0, touching_steps = 0;
    double last_fn = 0.0, last_delta = 0.0;
    for (int step = 0; step < 200; step++) {
        d.body_j.position[0] -= 2e-8;   // approach along x
        model.step(d, h, dt);
        if (!d.touching) {
            if (touching_steps > 0) { std::fprintf(stderr, "lost contact while approaching at step %d\n", step); failures++; }
            continue;
        }
        touching_steps++;
        double fs2 = d.fs[0] * d.fs[0] + d.fs[1] * d.fs[1] + d.fs[2] * d.fs[2];
        if (std::sqrt(fs2) > d.friction * d.fn * (1.0 + 1e-12)) { std::fprintf(stderr, "Coulomb cap violated at step %d\n", step); failures++; }
        if (d.contact.delta > last_delta && d.fn < last_fn) { std::fprintf(stderr, "Fn decreased with growing overlap at step %d\n", step); failures++; }
        last_fn = d.fn;
        last_delta = d.contact.delta;
    }
    std::printf("touching steps %d, final delta %.6e m, Fn %.6e N, |Fs| %.6e N, sliding %d\n", touching_steps, d.contact.delta, d.fn,
                std::sqrt(d.fs[0] * d.fs[0] + d.fs[1] * d.fs[1] + d.fs[2] * d.fs[2]), (int)h.tangential.sliding);
    if (touching_steps == 0) { std::fprintf(stderr, "never touched\n"); failures++; }
    d.body_j.position[0] += 1e-3;   // separate
    model.step(d, h, dt);
    if (d.touching || h.warm.valid != 0 || h.tangential.h[0] != 0.0) { std::fprintf(stderr, "history not reset on separation\n"); failures++; }
    return failures ? 1 : 0;
}
