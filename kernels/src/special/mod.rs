//! Special functions: complete elliptic integrals and the contact-ellipse semi-axis ratio.
