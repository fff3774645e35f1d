//! Contact laws: the model value ([`ContactLaw`], [`WallLaw`]), normal force, tangential
//! history, Coulomb slip, rolling resistance ([`RollingResistance`]), damping.
//!
//! The third layer of a contact, after geometry ([`crate::geom`]: overlap, normal, point) and
//! stiffness ([`crate::phys`]: `Kn`, `kn`, `ks`). A law chooses the stiffness kernel, turns
//! stiffness into forces and updates the contact's history; it knows nothing about particles,
//! neighbour lists or integration.
//!
//! Sign convention: the contact normal `n` points from body `i` to body `j`; the forces
//! returned are those acting on `j` (those on `i` are their negatives).

pub mod contact_law;
pub mod damping;
pub mod rolling;
pub mod tangential;
pub mod wall_law;

pub use damping::{local_damping, local_damping_vec, viscous_normal_coefficient};
pub use contact_law::{contact_force, normal_force, ContactForce, ContactLaw, ContactStiffness, NormalDamping, PairLaw, Tangential};
pub use wall_law::{WallLaw, WallPairLaw};
pub use rolling::{rolling_energy, rolling_epsd2_update, rolling_stiffness, RollingResistance};
pub use tangential::{tangential_update, tangential_update_checked, ContactHistory, TangentialHistory};
