//! The recorder: one CSV row per recording interval with the paper's macro- and
//! micro-measures (p, q, q/p, εz, εv, e, Z, ⟨fn⟩, ζs, ζw, Ac, Abv, Af, b, ⟨Kn⟩, ⟨ks⟩) plus the
//! wall stresses, the inertial number and the kinetic energy.
//!
//! Three stresses, side by side (definitions in `reference/crosscheck/DEFINITIONS.md`):
//! * `p`, `q`, `qp` — **the paper's**: eq. 6 over the particle–particle contacts, V the box
//!   volume ("V is the total volume of the assembly … l the branch vector joining the centres
//!   of the two contacting particles"): the headline q/p of every table and figure;
//! * `p_full`, `q_full`, `qp_full` — eq. 6 over all contacts including the particle–wall
//!   contacts the step recorded (equals the wall stress in static equilibrium);
//! * `p_wall`, `q_wall`, `qp_wall` — from the wall forces (`sx`, `sy`, `sz` per axis, and each
//!   wall on its own in `s_xlo` … `s_zhi`).

use crate::measures;
use crate::snapshot::Snapshot;
use curvdem_kernels::measure::{b_value, p_q, Micro};
use curvdem_kernels::{Mat3, Vec3};
use std::path::Path;

/// One recorded row. Column names are the field names, the micro-measures' in their place
/// between `b` and `inertial` (a CSV row is flat). A record dereferences to its micro-measures
/// (`r.z` is `r.micro.z`).
#[derive(Clone, Debug, PartialEq, Default, serde::Deserialize)]
pub struct Record {
    /// Protocol phase (e.g. `iso-HM`, `compression`).
    pub phase: String,
    /// DEM steps since the start of the phase.
    pub step: u64,
    /// Simulated time, s.
    pub time: f64,
    /// Axial strain `ln(H0/H)`, compression positive (0 outside shear).
    pub ez: f64,
    /// Volumetric strain `ln(V/V0)`, dilation positive (0 outside shear).
    pub ev: f64,
    /// Box void ratio.
    pub e: f64,
    /// Mean stress from contacts (eq. 6–7), Pa.
    pub p: f64,
    /// Deviatoric stress from contacts, Pa.
    pub q: f64,
    /// Stress ratio q/p from contacts.
    pub qp: f64,
    /// Mean stress from particle–particle and particle–wall contacts, Pa
    /// ([`measures::full_stress`]).
    pub p_full: f64,
    /// Deviatoric stress from particle–particle and particle–wall contacts, Pa.
    #[serde(default)]
    pub q_full: f64,
    /// q/p from particle–particle and particle–wall contacts.
    #[serde(default)]
    pub qp_full: f64,
    /// Mean stress from the walls, Pa.
    pub p_wall: f64,
    /// Deviatoric stress from the walls, Pa.
    pub q_wall: f64,
    /// q/p from the walls.
    #[serde(default)]
    pub qp_wall: f64,
    /// Wall stress on the x walls, Pa.
    pub sx: f64,
    /// Wall stress on the y walls, Pa.
    pub sy: f64,
    /// Wall stress on the z walls, Pa.
    pub sz: f64,
    /// Stress on wall 0 (x_lo), Pa; likewise `s_xhi` … `s_zhi` for walls 1–5.
    #[serde(default)]
    pub s_xlo: f64,
    /// Stress on wall 1 (x_hi), Pa.
    #[serde(default)]
    pub s_xhi: f64,
    /// Stress on wall 2 (y_lo), Pa.
    #[serde(default)]
    pub s_ylo: f64,
    /// Stress on wall 3 (y_hi), Pa.
    #[serde(default)]
    pub s_yhi: f64,
    /// Stress on wall 4 (z_lo), Pa.
    #[serde(default)]
    pub s_zlo: f64,
    /// Stress on wall 5 (z_hi), Pa.
    #[serde(default)]
    pub s_zhi: f64,
    /// Intermediate principal stress ratio b of the contact stress.
    pub b: f64,
    /// The micro-measures, columns `z`, `mean_fn`, `zeta_s`, `zeta_w`, `a_c`, `a_bv`, `a_f`,
    /// `mean_kn`, `mean_ks`, `contacts` (mean coordination number, mean normal contact force
    /// in N, sliding and weak contact proportions, contact normal, branch vector and contact
    /// force anisotropies, mean normal-secant and tangential stiffness in N/m, number of
    /// particle–particle contacts).
    #[serde(flatten)]
    pub micro: Micro,
    /// Inertial number `ε̇ d50 sqrt(ρ/p)` (0 outside shear).
    pub inertial: f64,
    /// Translational kinetic energy, J.
    pub kinetic: f64,
    /// Void ratio of the interior sub-box one d50 in from every wall
    /// ([`measures::interior_void_ratio_d50`]); empty in records written before it existed.
    #[serde(default)]
    pub e_interior: Option<f64>,
}

/// Serialised flat, in the column order of the record files (the derived form of the nested
/// [`Micro`] would be a map, which CSV cannot write); reading back uses the derived
/// `Deserialize` by column name.
impl serde::Serialize for Record {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut row = serializer.serialize_struct("Record", 38)?;
        row.serialize_field("phase", &self.phase)?;
        row.serialize_field("step", &self.step)?;
        row.serialize_field("time", &self.time)?;
        row.serialize_field("ez", &self.ez)?;
        row.serialize_field("ev", &self.ev)?;
        row.serialize_field("e", &self.e)?;
        row.serialize_field("p", &self.p)?;
        row.serialize_field("q", &self.q)?;
        row.serialize_field("qp", &self.qp)?;
        row.serialize_field("p_full", &self.p_full)?;
        row.serialize_field("q_full", &self.q_full)?;
        row.serialize_field("qp_full", &self.qp_full)?;
        row.serialize_field("p_wall", &self.p_wall)?;
        row.serialize_field("q_wall", &self.q_wall)?;
        row.serialize_field("qp_wall", &self.qp_wall)?;
        row.serialize_field("sx", &self.sx)?;
        row.serialize_field("sy", &self.sy)?;
        row.serialize_field("sz", &self.sz)?;
        row.serialize_field("s_xlo", &self.s_xlo)?;
        row.serialize_field("s_xhi", &self.s_xhi)?;
        row.serialize_field("s_ylo", &self.s_ylo)?;
        row.serialize_field("s_yhi", &self.s_yhi)?;
        row.serialize_field("s_zlo", &self.s_zlo)?;
        row.serialize_field("s_zhi", &self.s_zhi)?;
        row.serialize_field("b", &self.b)?;
        row.serialize_field("z", &self.micro.z)?;
        row.serialize_field("mean_fn", &self.micro.mean_fn)?;
        row.serialize_field("zeta_s", &self.micro.zeta_s)?;
        row.serialize_field("zeta_w", &self.micro.zeta_w)?;
        row.serialize_field("a_c", &self.micro.a_c)?;
        row.serialize_field("a_bv", &self.micro.a_bv)?;
        row.serialize_field("a_f", &self.micro.a_f)?;
        row.serialize_field("mean_kn", &self.micro.mean_kn)?;
        row.serialize_field("mean_ks", &self.micro.mean_ks)?;
        row.serialize_field("contacts", &self.micro.contacts)?;
        row.serialize_field("inertial", &self.inertial)?;
        row.serialize_field("kinetic", &self.kinetic)?;
        row.serialize_field("e_interior", &self.e_interior)?;
        row.end()
    }
}

impl std::ops::Deref for Record {
    type Target = Micro;
    fn deref(&self) -> &Micro { &self.micro }
}

/// Reference state for strains: height and volume at the start of shear.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StrainRef {
    /// Initial height H0, m.
    pub h0: f64,
    /// Initial box volume V0, m³.
    pub v0: f64,
}

/// Builds a record from a snapshot. `strain` is `None` outside shear.
pub fn make_record(phase: &str, step: u64, s: &Snapshot, strain: Option<StrainRef>, inertial: f64, kinetic: f64) -> Record {
    let sig = measures::contact_stress(s);
    let (p, q) = p_q(&sig);
    let w = s.wall_stress();
    let w6 = s.each_wall_stress();
    let (p_wall, q_wall) = p_q(&Mat3::diag(Vec3::from_array(w)));
    let (p_full, q_full) = p_q(&measures::full_stress(s));
    let ratio = |q: f64, p: f64| if p > 0.0 { q / p } else { 0.0 };
    let (ez, ev) = match strain {
        Some(r) => ((r.h0 / s.extents().z).ln(), (s.box_volume() / r.v0).ln()),
        None => (0.0, 0.0),
    };
    Record {
        phase: phase.to_string(),
        step,
        time: s.time,
        ez,
        ev,
        e: s.box_volume() / s.solid_volume() - 1.0,
        p,
        q,
        qp: ratio(q, p),
        p_full,
        q_full,
        qp_full: ratio(q_full, p_full),
        p_wall,
        q_wall,
        qp_wall: ratio(q_wall, p_wall),
        sx: w[0],
        sy: w[1],
        sz: w[2],
        s_xlo: w6[0],
        s_xhi: w6[1],
        s_ylo: w6[2],
        s_yhi: w6[3],
        s_zlo: w6[4],
        s_zhi: w6[5],
        b: b_value(&sig),
        micro: measures::micro(s),
        inertial,
        kinetic,
        e_interior: measures::interior_void_ratio_d50(s),
    }
}

/// Appends records to a CSV file, one flushed line per record, so that an interrupted run
/// keeps everything recorded so far. The header is written when the file is new or empty.
pub struct Recorder {
    w: csv::Writer<std::fs::File>,
}

impl Recorder {
    /// Opens `path` for appending (creating parent directories).
    pub fn append(path: &Path) -> std::io::Result<Self> {
        if let Some(d) = path.parent() {
            std::fs::create_dir_all(d)?;
        }
        let f = std::fs::OpenOptions::new().create(true).append(true).open(path)?;
        let fresh = f.metadata()?.len() == 0;
        let w = csv::WriterBuilder::new().has_headers(fresh).from_writer(f);
        Ok(Recorder { w })
    }

    /// Writes one record and flushes it.
    pub fn write(&mut self, r: &Record) -> std::io::Result<()> {
        self.w.serialize(r).map_err(std::io::Error::other)?;
        self.w.flush()
    }
}

/// Reads a record CSV back.
pub fn read_records(path: &Path) -> crate::Result<Vec<Record>> {
    let mut r = csv::Reader::from_path(path).map_err(|e| crate::Error::parse_file(path, e))?;
    r.deserialize().map(|x| x.map_err(|e| crate::Error::parse_file(path, e))).collect()
}
