//! Box void ratio and interior void ratios (sub-boxes 0.5, 1, 2 and 3 d50 in from every wall)
//! of saved specimens, to size the wall layer.
//!
//! ```text
//! cargo run --release --example interior_void -- DIR/G1-HM.world.json ...
//! ```

use curvdem_lab::measures::{interior_void_ratio, mass_median_diameter};
use curvdem_lab::protocol::Rig;
use curvdem_lab::world_rig::DemRig;

fn main() -> Result<(), curvdem_lab::Error> {
    println!("file,particles,box_side_d50,e_box,e_int_0.5d50,e_int_1d50,e_int_2d50,e_int_3d50");
    for path in std::env::args().skip(1) {
        let s = DemRig::from_world(curvdem_lab::checkpoint::load(std::path::Path::new(&path))?, 0.2).snapshot();
        let d50 = mass_median_diameter(&s);
        let e = |m: f64| interior_void_ratio(&s, m * d50).map_or("-".to_string(), |x| format!("{x:.4}"));
        let ext = s.extents();
        println!("{path},{},{:.2},{:.4},{},{},{},{}", s.particles.len(), ext.x.min(ext.y).min(ext.z) / d50, s.box_volume() / s.solid_volume() - 1.0, e(0.5), e(1.0), e(2.0), e(3.0));
    }
    Ok(())
}
