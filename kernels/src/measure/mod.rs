//! Measures of a packing: stress tensor, strains, coordination, fabric.
