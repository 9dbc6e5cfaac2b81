//! EN 13001-2's buffer case on the default crane (docs/operating-events.md): prints what the
//! buffer, the frame and the payload see when the trolley runs into its end buffer at 0.7 of
//! its rated speed with the drive off.
//!
//! `cargo run --release --example buffer_case -- [SOLVER_DT]`

#[path = "../tests/support/buffer_case.rs"]
mod buffer_case;

fn main() {
    let dt: f64 = std::env::args()
        .nth(1)
        .map_or(buffer_case::H, |a| a.parse().expect("SOLVER_DT in s"));
    buffer_case::run(dt).print();
}
