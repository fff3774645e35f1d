//! Contact force laws: normal force, tangential history, Coulomb slip, damping.
