//! The separation certificates of the loop (`dem::separation_certificate`): a listed
//! non-spherical pair found apart by a gap is not solved again until the two particles' points
//! may together have moved by that gap. Checked here on spinning elongated grains, where
//! rotation alone closes the gaps: after every step, each pair the next step will skip is
//! confirmed apart by a cold contact solve.
//!
//! The check can fail: the same run also tracks, beside the loop, the certificates a variant
//! without the rotation term would issue (translation `|Δx|` only), and the test requires that
//! variant to skip pairs that touch (it did: 40 skipped touching pair-steps of 1 485 in this run; with the rotation term dropped in the loop itself the first assertion fails at step 302).

use curvdem_kernels::dem::{ParticleSpec, Params, World, PAPER_DENSITY};
use curvdem_kernels::law::ContactLaw;
use curvdem_kernels::geom::{contact, Pose, WarmStart};
use curvdem_kernels::phys::LinearSpring;
use curvdem_kernels::shape::{Shape, Superellipsoid};
use curvdem_kernels::{Quat, Vec3};

const R: f64 = 3e-4;

/// 27 paper-family superellipsoids (η = 1.5, ε = 0.5), axis-aligned on a 3×3×3 grid whose
/// spacing (0.95 of the bounding diameter across the short axes, 1.05 along the long one)
/// keeps them apart at the start, translating slowly and spinning fast: rotation brings
/// their corners together.
fn spinning_grains() -> World {
    let p = Params { model: ContactLaw::LinearSpring(LinearSpring::LS1), local_damping: 0.0, friction: 0.3, ..Params::default() };
    let mut w = World::new(p, Vec3::splat(-6.0 * R), Vec3::splat(6.0 * R)).unwrap();
    let s = Superellipsoid::paper_family(R, 1.5, 0.5).unwrap();
    let (across, along) = (1.9 * s.bounding_radius(), 2.1 * s.bounding_radius());
    let mut k = 0u32;
    for a in -1..=1 {
        for b in -1..=1 {
            for c in -1..=1 {
                k += 1;
                let t = k as f64;
                let centre = Vec3::new(a as f64 * across, b as f64 * across, c as f64 * along);
                let mut spec = ParticleSpec::superellipsoid(s, centre, Quat::IDENTITY, PAPER_DENSITY).unwrap();
                spec.velocity = Vec3::new((2.3 * t).sin(), (3.1 * t).cos(), (0.7 * t).sin()) * 1e-3;
                spec.angular_velocity = Vec3::new((1.3 * t).cos(), (2.9 * t).sin(), (0.3 * t).cos()) * 30.0;
                w.add_particle(spec).unwrap();
            }
        }
    }
    w.set_dt_fraction(0.2).unwrap();
    w
}

fn touching(w: &World, i: usize, j: usize) -> bool {
    let pose = |k: usize| Pose { position: w.positions()[k], orientation: w.orientations()[k] };
    let (si, sj): (&Shape, &Shape) = (&w.shapes()[i], &w.shapes()[j]);
    contact(si, &pose(i), sj, &pose(j), &mut WarmStart::default()).unwrap().is_some()
}

#[test]
fn certified_pairs_are_apart_and_the_rotation_term_is_needed() {
    let mut w = spinning_grains();
    w.step(1).unwrap();
    let n = w.len();
    // The variant's translation-only motion totals and certificates, keyed by pair.
    let mut translation = vec![0.0f64; n];
    let mut variant: std::collections::HashMap<[u32; 2], f64> = Default::default();
    let mut last_until: std::collections::HashMap<[u32; 2], f64> = Default::default();
    let (mut certified, mut variant_wrong, mut contacts) = (0u64, 0u64, 0u64);
    for _ in 0..3000 {
        let before = w.positions().to_vec();
        w.step(1).unwrap();
        for i in 0..n {
            translation[i] += (w.positions()[i] - before[i]).norm();
        }
        let pairs = w.neighbour_list().pairs.clone();
        for (k, pr) in pairs.iter().enumerate() {
            let (i, j) = (pr[0] as usize, pr[1] as usize);
            let ps = w.pair_states()[k];
            let is_touching = touching(&w, i, j);
            contacts += is_touching as u64;
            // the loop's certificate: the next step skips this pair
            if ps.clear_until > w.motion()[i] + w.motion()[j] {
                certified += 1;
                assert!(!is_touching, "pair ({i}, {j}) certified apart at step {} but touching", w.steps());
            }
            // a certificate issued in this step: the variant issues its own from the same gap
            if ps.clear_until > 0.0 && last_until.get(pr) != Some(&ps.clear_until) {
                variant.insert(*pr, translation[i] + translation[j] + 0.999 * ps.warm.gap);
            }
            if ps.clear_until == 0.0 {
                variant.remove(pr);
            }
            last_until.insert(*pr, ps.clear_until);
            if let Some(&until) = variant.get(pr) {
                if until > translation[i] + translation[j] && is_touching {
                    variant_wrong += 1;
                }
            }
        }
    }
    eprintln!("certified pair-steps {certified}, touching pair-steps {contacts}, translation-only variant skipped touching pairs {variant_wrong} times");
    assert!(certified > 10_000, "too few certified pair-steps to test: {certified}");
    assert!(contacts > 1_000, "too few contacts to test: {contacts}");
    assert!(variant_wrong > 0, "the translation-only variant was never wrong: the scene does not exercise rotation");
}
