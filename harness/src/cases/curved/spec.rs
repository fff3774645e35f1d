//! Case 6, the description: pairs of curved bodies (ellipsoids and superellipsoids) at fixed
//! poses, each with its independent high-precision reference for the whole Hertz–Mindlin
//! chain. Two reference sets, both from mpmath (committed with their generators):
//!
//! * `unit`: the 55 superellipsoid pairs of `reference/vectors/contact_reference.csv` (bodies of
//!   size 1 m, η 1–3, ε 0.3–1.9; contact polished at 40 digits on the implicit surfaces,
//!   `reference/generate/contact_reference.py`) with their chain in
//!   `reference/vectors/contact_chain.csv` (curvatures of the implicit surfaces at those points,
//!   ω, kn and ks by Boussinesq/Cerruti quadrature, `reference/generate/contact_chain_reference.py`;
//!   the 12 pairs touching on a ridge of an ε = 1.9 body are left out there). The normal force is
//!   `Fn = 2 kn δ/3`, Hertz's `Fn ∝ δ^{3/2}` at fixed curvatures.
//! * `dem`: the 32 pairs of `reference/vectors/curved_chain.csv` (the paper's range, η 1–1.5,
//!   ε 0.5–1.4, at grain size r ≈ 0.35 mm and δ/r 3e-4–1e-2: ellipsoids with three distinct
//!   axes, near-spherical bodies with near-circular contacts, β − 1 from 5e-17 to 4.4e-2,
//!   blocky and pointed superellipsoids, spheres against each; contact by construction and
//!   40-digit polish, curvatures, ω, α, Fn, kn, ks at 34–40 digits,
//!   `reference/generate/curved_chain_reference.py`).
//!
//! The `dem` rows fall into three groups (their own checks): ellipsoid pairs (ε = 1, a sphere
//! allowed), near-circular contacts (reference β − 1 ≤ [`NEAR_CIRCULAR_BETA`]), and the other
//! superellipsoid pairs. The material is quartz on quartz ([`ElasticMaterial::QUARTZ`], the
//! references' G = 29 GPa, ν = 0.31).

use crate::error::{Error, Result};
use curvdem_kernels::geom::Pose;
use curvdem_kernels::phys::ElasticMaterial;
use curvdem_kernels::shape::{CurvatureRegularisation, Shape, Sphere, Superellipsoid};
use curvdem_kernels::{Quat, Vec3};

/// The unit-size contacts (`contact_reference.py`).
const CONTACT_REFERENCE: &str = include_str!("../../../../reference/vectors/contact_reference.csv");
/// Their HM chain (`contact_chain_reference.py`).
const CONTACT_CHAIN: &str = include_str!("../../../../reference/vectors/contact_chain.csv");
/// The grain-size contacts of the paper's range with their chain (`curved_chain_reference.py`).
const CURVED_CHAIN: &str = include_str!("../../../../reference/vectors/curved_chain.csv");

/// Rows of `contact_chain.csv` (the row-count guard).
pub const UNIT_ROWS: usize = 55;
/// Rows of `contact_chain.csv` whose reference curvatures lie inside the run's curvature
/// limits with a factor 2 to spare ([`inside_limits`]); the others (flat faces of ε = 0.3
/// bodies, tips of ε = 1.9 ones, outside the paper's range) have their stiffness set by the
/// floor or ceiling, which the reference does not model.
pub const UNIT_KEPT: usize = 50;
/// Rows of `curved_chain.csv` (all inside the limits by construction).
pub const DEM_ROWS: usize = 32;

/// A `dem` row is near-circular when its reference `β − 1` is at most this: the contacts of
/// near-spherical bodies (the accurate ellipse ratio's series branch below 1e-3, its Newton
/// branch above).
pub const NEAR_CIRCULAR_BETA: f64 = 0.05;

/// The material of every pair (the references' G = 29 GPa, ν = 0.31).
pub const MATERIAL: ElasticMaterial = ElasticMaterial::QUARTZ;

/// Friction coefficient of the law's single step (large: the tangential step must not slide).
pub const FRICTION: f64 = 0.5;

/// Tangential displacement of the law's single step as a fraction of the overlap: the
/// tangential force is then `ks` times it (no slip: `ks du ≪ μ Fn ≈ μ 2 kn δ/3`).
pub const TANGENTIAL_FRACTION: f64 = 1e-3;

/// The reference set a pair comes from, and its group.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Group {
    /// `contact_chain.csv`: bodies of size 1 m, η 1–3, ε 0.3–1.9.
    Unit,
    /// `curved_chain.csv`, both bodies ε = 1 (ellipsoids; spheres allowed), not near-circular.
    Ellipsoids,
    /// `curved_chain.csv`, reference `β − 1 ≤` [`NEAR_CIRCULAR_BETA`].
    NearCircular,
    /// `curved_chain.csv`, the other (blocky and pointed) superellipsoid pairs.
    Superellipsoids,
}

impl Group {
    /// Every group, in the report's order.
    pub const ALL: [Group; 4] = [Group::Unit, Group::Ellipsoids, Group::NearCircular, Group::Superellipsoids];
    /// The position in [`Group::ALL`] (and in the tolerance arrays of `tol::CHAIN_*`).
    pub fn index(self) -> usize {
        self as usize
    }
    /// The check's case name.
    pub fn name(self) -> &'static str {
        match self {
            Group::Unit => "chain_unit",
            Group::Ellipsoids => "chain_ellipsoids",
            Group::NearCircular => "chain_near_circular",
            Group::Superellipsoids => "chain_superellipsoids",
        }
    }
    /// One line for the report.
    pub fn description(self) -> &'static str {
        match self {
            Group::Unit => "`contact_chain.csv`: size 1 m, η 1–3, ε 0.3–1.9",
            Group::Ellipsoids => "`curved_chain.csv`: ellipsoids (three axes, spheroids, a sphere), r ≈ 0.35 mm",
            Group::NearCircular => "`curved_chain.csv`: near-spherical bodies, β − 1 from 5e-17 to 4.4e-2",
            Group::Superellipsoids => "`curved_chain.csv`: blocky (ε ≥ 0.5) and pointed (ε ≤ 1.4) superellipsoids, η ≤ 1.5",
        }
    }
}

/// The reference of one pair: its contact and its chain.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reference {
    /// Overlap δ, m.
    pub delta: f64,
    /// Unit normal from `i` to `j`.
    pub normal: Vec3,
    /// Surface point of `i`, m.
    pub point_i: Vec3,
    /// Surface point of `j`, m.
    pub point_j: Vec3,
    /// `[ρI_i, ρII_i, ρI_j, ρII_j]`, 1/m.
    pub rho: [f64; 4],
    /// ω, rad.
    pub omega: f64,
    /// Normal force at δ, N.
    pub fn_: f64,
    /// Normal tangent stiffness `kn = dFn/dδ`, N/m.
    pub kn: f64,
    /// Tangential stiffness `ks = (kx + ky)/2`, N/m.
    pub ks: f64,
}

/// One pair of posed bodies with its reference.
#[derive(Clone, Copy, Debug)]
pub struct Pair {
    /// The reference set and group.
    pub group: Group,
    /// The case number in its reference file.
    pub id: u32,
    /// Body `i`.
    pub shape_i: Shape,
    /// Pose of `i`.
    pub pose_i: Pose,
    /// Body `j`.
    pub shape_j: Shape,
    /// Pose of `j`.
    pub pose_j: Pose,
    /// The smallest semi-axis of the two, m (the scale of δ and of the points).
    pub size: f64,
    /// The reference.
    pub reference: Reference,
}

/// Whether both principal curvatures `rho` of `shape` lie inside its curvature floor and
/// ceiling of the project's default regularisation (`CurvatureRegularisation::DEFAULT`, the
/// run's default, which the case's chain applies) with a factor 2 to spare: there the
/// regularisation does not act and the chain is the Hertz–Mindlin theory the references
/// compute.
pub fn inside_limits(shape: &Shape, rho: &[f64]) -> bool {
    let l = shape.curvature_limits_with(CurvatureRegularisation::DEFAULT);
    rho.iter().all(|&r| r >= 2.0 * l.rho_min && r <= 0.5 * l.rho_max)
}

/// A sphere when the three semi-axes are equal and both exponents 1 (what a scene would
/// give), else a superellipsoid.
fn shape(v: &[f64], at: &str) -> Result<Shape> {
    Ok(if v[0] == v[1] && v[1] == v[2] && v[3] == 1.0 && v[4] == 1.0 {
        Shape::Sphere(Sphere::new(v[0]).map_err(|e| Error::from(e).context(at.to_string()))?)
    } else {
        Shape::Superellipsoid(Superellipsoid::new(v[0], v[1], v[2], v[3], v[4]).map_err(|e| Error::from(e).context(at.to_string()))?)
    })
}

/// A body's 12 columns (rx, ry, rz, ε1, ε2, x, y, z, qw, qx, qy, qz): its shape and pose (the
/// quaternion normalised, as the kernels' tests read it).
fn body(b: &[f64], at: &str) -> Result<(Shape, Pose, f64)> {
    let q = Quat::new(b[8], b[9], b[10], b[11]).try_normalize().ok_or_else(|| Error::parse(at.to_string(), "a non-zero quaternion"))?;
    Ok((shape(&b[..5], at)?, Pose { position: Vec3::new(b[5], b[6], b[7]), orientation: q }, b[0].min(b[1]).min(b[2])))
}

/// The data rows of a reference CSV (comment lines `#` and the header skipped), each split
/// on commas, with its file and row number for errors.
fn rows<'a>(text: &'a str, file: &'static str) -> impl Iterator<Item = (String, Vec<&'a str>)> + 'a {
    text.lines().filter(|l| !l.starts_with('#') && !l.trim().is_empty()).skip(1).enumerate().map(move |(k, l)| (format!("{file} row {}", k + 1), l.split(',').collect()))
}

fn numbers(at: &str, cols: &[&str]) -> Result<Vec<f64>> {
    cols.iter().map(|s| s.trim().parse::<f64>().map_err(|e| Error::number(format!("{at}: `{s}`"), e))).collect()
}

/// The unit-size pairs with their chain (`contact_reference.csv` joined with
/// `contact_chain.csv` on the case number).
pub fn unit_pairs() -> Result<Vec<Pair>> {
    let mut contacts = std::collections::BTreeMap::new();
    for (at, cols) in rows(CONTACT_REFERENCE, "contact_reference.csv") {
        let v = numbers(&at, &cols)?;
        if v.len() != 37 {
            return Err(Error::parse(at, format!("37 columns, found {}", v.len())));
        }
        contacts.insert(v[0] as u32, v);
    }
    let (mut out, mut parsed) = (Vec::new(), 0);
    for (at, cols) in rows(CONTACT_CHAIN, "contact_chain.csv") {
        let r = numbers(&at, &cols)?;
        if r.len() != 9 {
            return Err(Error::parse(at, format!("9 columns, found {}", r.len())));
        }
        let id = r[0] as u32;
        let v = contacts.get(&id).ok_or_else(|| Error::parse(at.clone(), format!("case {id} not in contact_reference.csv")))?;
        let (shape_i, pose_i, si) = body(&v[1..13], &at)?;
        let (shape_j, pose_j, sj) = body(&v[13..25], &at)?;
        let delta = r[6];
        let reference = Reference {
            delta,
            normal: Vec3::new(v[26], v[27], v[28]),
            point_i: Vec3::new(v[29], v[30], v[31]),
            point_j: Vec3::new(v[32], v[33], v[34]),
            rho: [r[1], r[2], r[3], r[4]],
            omega: r[5],
            fn_: 2.0 / 3.0 * r[7] * delta,
            kn: r[7],
            ks: r[8],
        };
        parsed += 1;
        if inside_limits(&shape_i, &reference.rho[..2]) && inside_limits(&shape_j, &reference.rho[2..]) {
            out.push(Pair { group: Group::Unit, id, shape_i, pose_i, shape_j, pose_j, size: si.min(sj), reference });
        }
    }
    if parsed != UNIT_ROWS || out.len() != UNIT_KEPT {
        return Err(Error::parse("contact_chain.csv", format!("{UNIT_ROWS} rows of which {UNIT_KEPT} inside the curvature limits, found {parsed} and {}", out.len())));
    }
    Ok(out)
}

/// The grain-size pairs of the paper's range (`curved_chain.csv`), each in its group.
pub fn dem_pairs() -> Result<Vec<Pair>> {
    let mut out = Vec::new();
    for (at, cols) in rows(CURVED_CHAIN, "curved_chain.csv") {
        if cols.len() != 46 {
            return Err(Error::parse(at, format!("46 columns, found {}", cols.len())));
        }
        let mut v = numbers(&at, &cols[..1])?;
        v.push(f64::NAN); // the label
        v.extend(numbers(&at, &cols[2..])?);
        let (shape_i, pose_i, si) = body(&v[2..14], &at)?;
        let (shape_j, pose_j, sj) = body(&v[14..26], &at)?;
        let reference = Reference {
            delta: v[26],
            normal: Vec3::new(v[27], v[28], v[29]),
            point_i: Vec3::new(v[30], v[31], v[32]),
            point_j: Vec3::new(v[33], v[34], v[35]),
            rho: [v[36], v[37], v[38], v[39]],
            omega: v[40],
            fn_: v[43],
            kn: v[44],
            ks: v[45],
        };
        let beta_minus_1 = v[41];
        let ellipsoids = v[5] == 1.0 && v[6] == 1.0 && v[17] == 1.0 && v[18] == 1.0;
        let group = if beta_minus_1 <= NEAR_CIRCULAR_BETA {
            Group::NearCircular
        } else if ellipsoids {
            Group::Ellipsoids
        } else {
            Group::Superellipsoids
        };
        if !(inside_limits(&shape_i, &reference.rho[..2]) && inside_limits(&shape_j, &reference.rho[2..])) {
            return Err(Error::parse(at, "reference curvatures inside the curvature limits (the generator's construction)"));
        }
        out.push(Pair { group, id: v[0] as u32, shape_i, pose_i, shape_j, pose_j, size: si.min(sj), reference });
    }
    if out.len() != DEM_ROWS {
        return Err(Error::parse("curved_chain.csv", format!("{DEM_ROWS} rows, found {}", out.len())));
    }
    Ok(out)
}

/// Every pair of the case: the unit set, then the grain-size set.
pub fn pairs() -> Result<Vec<Pair>> {
    let mut p = unit_pairs()?;
    p.extend(dem_pairs()?);
    Ok(p)
}
