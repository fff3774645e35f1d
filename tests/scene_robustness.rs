//! Scene files with hostile values: every field of a small grid scene is drawn from a list of
//! valid values, boundary values and garbage (0, negative, 1e300, ±inf, nan, huge integers,
//! unknown words). `curvdem run` must then either finish with a finite state or refuse with an
//! error that names the section of the offending field — never panic, hang, or return NaN.

use std::path::PathBuf;

use proptest::prelude::*;

/// Real-valued field candidates: `valid` first, then the hostile ones (TOML spellings).
fn real(valid: &'static [&'static str]) -> impl Strategy<Value = String> {
    let hostile: &[&str] = &["0.0", "-1.0", "-0.0", "1e300", "-1e300", "1e-300", "inf", "-inf", "nan"];
    let mut all: Vec<String> = valid.iter().map(|s| s.to_string()).collect();
    all.extend(hostile.iter().map(|s| s.to_string()));
    choose(valid, all)
}

/// One of `valid` nine times in ten, else any of `all`: with ~20 fields, about one scene in
/// six runs to the end (42–44 of 256 when measured); the others are refused at their first
/// hostile field.
fn choose(valid: &[&str], all: Vec<String>) -> impl Strategy<Value = String> {
    prop_oneof![9 => proptest::sample::select(valid.iter().map(|s| s.to_string()).collect::<Vec<_>>()), 1 => proptest::sample::select(all)]
}

/// A word field: the first `valid` options are valid, the rest hostile.
fn word(options: &'static [&'static str], valid: usize) -> impl Strategy<Value = String> {
    choose(&options[..valid], options.iter().map(|s| s.to_string()).collect())
}

/// Grid cells per axis: includes 0 and 2^32 (whose cube overflows a 64-bit product).
fn cells() -> impl Strategy<Value = String> { word(&["1", "2", "3", "0", "4294967296"], 3) }

fn control() -> impl Strategy<Value = String> {
    word(&["\"fixed\"", "\"stress:1e5\"", "\"velocity:0.01\"", "\"stress:-1e5\"", "\"stress:nan\"", "\"velocity:inf\"", "\"speed:1\"", "\"stress:\""], 3)
}

#[derive(Debug, Clone)]
struct Hostile {
    box_hi: String,
    box_lo: String,
    n: [String; 3],
    r0: String,
    density: String,
    kind: String,
    hm_stiffness: [String; 2],
    ls_stiffness: [String; 2],
    friction: String,
    damping: [String; 2],
    wall_law: String,
    wall_kn: String,
    controls: Vec<String>,
    servo: [String; 2],
    steps: String,
    dt: String,
}

fn hostile() -> impl Strategy<Value = Hostile> {
    (
        (real(&["2.64e-3"]), real(&["0.0"]), [cells(), cells(), cells()], real(&["3e-4"]), real(&["2650e6"])),
        (word(&["\"hm\"", "\"ls\"", "\"xx\""], 2), [real(&["29e9"]), real(&["0.31"])], [real(&["1e6"]), real(&["1e6", "5e5"])], real(&["0.5"]), [real(&["0.3"]), real(&["0.0", "0.2"])]),
        (word(&["", "law = \"linear\"", "law = \"hm\"", "law = \"soft\""], 3), real(&["1e6"]), prop_oneof![9 => proptest::collection::vec(control(), 6), 1 => proptest::collection::vec(control(), 5..=7)], [real(&["0.5"]), real(&["0.01"])]),
        (word(&["0", "1", "20", "-1"], 3), word(&["dt_fraction = 0.5", "dt_fraction = 1.5", "dt_fraction = nan", "dt = 1e-9", "dt = 1.0", "dt = -1e-9", "dt = 1.0\nforce_dt = true", ""], 1)),
    )
        .prop_map(|((box_hi, box_lo, n, r0, density), (kind, hm_stiffness, ls_stiffness, friction, damping), (wall_law, wall_kn, controls, servo), (steps, dt))| Hostile {
            box_hi, box_lo, n, r0, density, kind, hm_stiffness, ls_stiffness, friction, damping, wall_law, wall_kn, controls, servo, steps, dt,
        })
}

impl Hostile {
    fn toml(&self) -> String {
        let ((k1, k2), stiffness) = if self.kind.contains("ls") { (("kn", "ks"), &self.ls_stiffness) } else { (("shear_modulus", "poisson"), &self.hm_stiffness) };
        let wall_kn = if self.wall_law.contains("hm") { String::new() } else { format!("kn = {}\n", self.wall_kn) };
        format!(
            "[box]\nlo = [{lo}, 0.0, 0.0]\nhi = [{hi}, 2.64e-3, 2.64e-3]\n\
             [particles]\ngrid = {{ n = [{n0}, {n1}, {n2}], r0 = {r0}, seed = 7 }}\ndensity = {rho}\n\
             [model]\nkind = {kind}\n{k1} = {s1}\n{k2} = {s2}\nfriction = {mu}\n\
             [damping]\nlocal = {dl}\nnormal = {dn}\n\
             [walls]\n{law}\n{wall_kn}control = [{ctl}]\nservo_alpha = {sa}\nservo_max_velocity = {sv}\n\
             [run]\nsteps = {steps}\n{dt}\n",
            lo = self.box_lo, hi = self.box_hi, n0 = self.n[0], n1 = self.n[1], n2 = self.n[2], r0 = self.r0, rho = self.density,
            kind = self.kind, s1 = stiffness[0], s2 = stiffness[1], mu = self.friction, dl = self.damping[0], dn = self.damping[1],
            law = self.wall_law, ctl = self.controls.join(", "), sa = self.servo[0], sv = self.servo[1], steps = self.steps, dt = self.dt,
        )
    }
}

/// The sections an error may name (`section.field` or `section:`), plus parse errors, which
/// start with the scene's path, and watchdog stops.
const SECTIONS: &[&str] = &["box", "particles", "model", "damping", "walls", "run"];

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn hostile_scenes_finish_finite_or_are_refused_naming_the_field(h in hostile()) {
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("scene_robustness");
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("scene.toml");
        std::fs::write(&path, h.toml()).unwrap();
        match curvdem_lab::scene::run(&path, false) {
            Ok((w, rep)) => {
                prop_assert!(rep.dt > 0.0 && rep.dt.is_finite(), "dt {} accepted\n{}", rep.dt, h.toml());
                for p in w.positions() {
                    prop_assert!(p.is_finite(), "non-finite position after a run that reported success\n{}", h.toml());
                }
            }
            Err(e) => {
                let e = e.to_string();
                let p = path.display().to_string();
                let named = e.starts_with(&p)
                    || e.starts_with("run stopped:")
                    || SECTIONS.iter().any(|s| e.strip_prefix(s).is_some_and(|rest| rest.starts_with(['.', ':', ' '])));
                prop_assert!(named, "error names no section: `{}`\n{}", e, h.toml());
                // A range error names the scene key, not the kernel's parameter name.
                prop_assert!(!e.contains(".invalid "), "kernel wording leaked: `{}`", e);
            }
        }
    }
}

/// A grid whose particle count overflows 64 bits (2^32 · 2^32 wraps to 0) is refused before
/// anything is allocated, naming the field; it once passed a wrapping product check and then
/// tried to generate 2^64 spheres.
#[test]
fn grid_count_overflow_is_refused() {
    let g = curvdem_lab::scene::GridSpec { n: [1 << 32, 1 << 32, 1], r0: 3e-4, seed: 1 };
    let e = curvdem_lab::scene::jittered_grid(g, curvdem_kernels::Vec3::ZERO, 2650e6).err().expect("overflowing grid accepted").to_string();
    assert!(e.starts_with("particles.grid.n = [4294967296, 4294967296, 1]: each entry >= 1, product <= 10000000"), "{e}");
}
