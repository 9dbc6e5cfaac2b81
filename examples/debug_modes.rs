use gantry_crane::model::assembly::StructuralMatrices;
use gantry_crane::model::modal::lowest_modes;
use gantry_crane::model::structures::PortalParameters;
fn main() {
    let portal = PortalParameters {
        planar: false,
        ..Default::default()
    }
    .build()
    .unwrap();
    let m = StructuralMatrices::assemble(&portal.frame);
    println!(
        "{:?}",
        lowest_modes(&m, 2).map(|m| (m.frequency_hz(0), m.frequency_hz(1), m.iterations))
    );
}
