//! What a run of a code yields: per-pair or per-step samples of the contact state.

/// One contact sample as a code reports it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairSample {
    /// Overlap as the code computes it, m (0 when not in contact).
    pub delta: f64,
    /// Normal force on sphere 2 (x component), N.
    pub fn_: f64,
    /// Tangential force on sphere 2 (y component), N.
    pub ft: f64,
    /// Normal stiffness, if the code reports it, N/m.
    pub kn: Option<f64>,
    /// Tangential stiffness, if the code reports it, N/m.
    pub ks: Option<f64>,
}

/// The samples of one run and its wall time.
#[derive(Clone, Debug, PartialEq)]
pub struct Trace {
    /// Samples (per pair of a sweep, or per step of a path).
    pub samples: Vec<PairSample>,
    /// Wall time of the external run, s.
    pub wall_seconds: f64,
}
