//! Why a step could not be completed: the watchdog's trips and the kernels' refusals.

use core::fmt;

use crate::error::Error;

/// The other party of a watchdog diagnostic.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Other {
    /// Another particle, and the index of the pair in the neighbour list.
    Particle {
        /// Particle index.
        j: u32,
        /// Pair index in the neighbour list.
        pair: u32,
    },
    /// Box wall `k` (0 x-min … 5 z-max).
    Wall(u8),
}

/// Why the watchdog stopped a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Trip {
    /// A non-finite force, position, velocity or orientation.
    NonFinite(&'static str),
    /// Mechanical energy above `energy_blowup_factor ×` the energy budget.
    EnergyBlowUp {
        /// Kinetic + elastic energy, J.
        energy: f64,
        /// Initial energy plus external work, J.
        budget: f64,
    },
    /// A contact stiffer than the time step allows: `k Δt² > m'`, `m' = min(m, I_min/r²)` of
    /// the lighter body (the critical-step estimate's own bound, checked at every contact and
    /// every step: HM stiffens with δ after the step was chosen).
    TimeStep {
        /// The contact's largest tangent stiffness (normal or tangential), N/m.
        stiffness: f64,
        /// The critical step of that contact, `sqrt(m'/k)`, s.
        critical: f64,
    },
    /// An overlap above `max_overlap_fraction` of the particle size.
    Overlap {
        /// Overlap, m.
        delta: f64,
        /// Overlap / size.
        fraction: f64,
    },
}

/// A step that could not be completed; the world keeps the state before it.
#[derive(Clone, Debug, PartialEq)]
pub enum StepError {
    /// The watchdog tripped at step `step` on particle `particle` (and `other`).
    Watchdog {
        /// Index of the failing step (0-based count of completed steps).
        step: u64,
        /// The reason.
        trip: Trip,
        /// The particle.
        particle: u32,
        /// The contact partner, if any.
        other: Option<Other>,
    },
    /// A kernel refused an input (e.g. a contact solve that did not converge).
    Kernel {
        /// Index of the failing step.
        step: u64,
        /// The particle.
        particle: u32,
        /// The contact partner, if any.
        other: Option<Other>,
        /// The kernel's error.
        error: Error,
        /// For a failed particle–particle contact solve: both shapes and poses and the warm
        /// start, so that the pair can be replayed outside the run (printed at full precision).
        pair: Option<alloc::boxed::Box<FailedPair>>,
    },
}

/// The inputs of a contact solve that failed inside a step (see [`StepError::Kernel`]).
#[derive(Clone, Debug, PartialEq)]
pub struct FailedPair {
    /// Shape of particle `i`.
    pub shape_i: crate::shape::Shape,
    /// Pose of particle `i` at the failing step.
    pub pose_i: crate::geom::Pose,
    /// Shape of particle `j`.
    pub shape_j: crate::shape::Shape,
    /// Pose of particle `j` at the failing step.
    pub pose_j: crate::geom::Pose,
    /// The warm start the solve began from.
    pub warm: crate::geom::WarmStart,
}

impl fmt::Display for StepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StepError::Watchdog { step, trip, particle, other } => {
                write!(f, "watchdog at step {step}, particle {particle}")?;
                match other {
                    Some(Other::Particle { j, pair }) => write!(f, ", contact with particle {j} (pair {pair})")?,
                    Some(Other::Wall(k)) => write!(f, ", contact with wall {k}")?,
                    None => {}
                }
                match trip {
                    Trip::NonFinite(what) => write!(f, ": non-finite {what}"),
                    Trip::EnergyBlowUp { energy, budget } => write!(f, ": energy {energy:e} J exceeds the budget {budget:e} J (blow-up)"),
                    Trip::Overlap { delta, fraction } => write!(f, ": overlap {delta:e} m = {fraction:.4} of the particle size"),
                    Trip::TimeStep { stiffness, critical } => write!(f, ": contact stiffness {stiffness:e} N/m needs dt <= {critical:e} s (the step is larger; lower dt_fraction)"),
                }
            }
            StepError::Kernel { step, particle, other, error, pair } => {
                write!(f, "step {step}, particle {particle}")?;
                match other {
                    Some(Other::Particle { j, pair }) => write!(f, ", contact with particle {j} (pair {pair})")?,
                    Some(Other::Wall(k)) => write!(f, ", contact with wall {k}")?,
                    None => {}
                }
                write!(f, ": {error}")?;
                if let Some(p) = pair {
                    write!(f, "; replay with geom::contact on {p:?}")?;
                }
                Ok(())
            }
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for StepError {}
