//! curvdem-harness: runs cases in YADE and LIGGGHTS and compares them with curvdem.
