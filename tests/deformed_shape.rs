//! The deformed shape through the C ABI (`frame.x0[k]`, `frame.z0[k]`, `frame.ux[k]` …,
//! docs/model.md "Deformed shape"): station positions, a hand-made static case, agreement
//! with the mid-span outputs while the crane moves, and a mesh the stations do not share.

mod common;

use common::*;

const STATIONS: usize = 71;
const MIDSPAN: usize = 36;

fn station_vrs(array: &str) -> Vec<Vr> {
    (1..=STATIONS)
        .map(|k| vr(&format!("{array}[{k}]")))
        .collect()
}

fn read(inst: &Instance, array: &str) -> Vec<f64> {
    let (status, values) = inst.get_real(&station_vrs(array));
    assert_eq!(status, OK, "{:?}", inst.log.take());
    values
}

/// An instance with the trolley parked at `s0` (no motion), initialised.
fn parked<'a>(fmu: &'a Fmu, s0: f64, set: &[(&str, f64)], counts: &[(&str, i32)]) -> Instance<'a> {
    let inst = fmu.instantiate("shape");
    inst.enter_initialization();
    assert_eq!(
        inst.set_integer(&[vr("trolley.mode"), vr("gantry.mode")], &[0, 0]),
        OK
    );
    assert_eq!(inst.set_real(&[vr("trolley.s0")], &[s0]), OK);
    for (name, value) in set {
        assert_eq!(inst.set_real(&[vr(name)], &[*value]), OK, "{name}");
    }
    for (name, value) in counts {
        assert_eq!(inst.set_integer(&[vr(name)], &[*value]), OK, "{name}");
    }
    assert_eq!(inst.exit(), OK, "{:?}", inst.log.take());
    inst
}

#[test]
fn stations_run_up_the_left_column_across_the_top_and_down_the_right() {
    let fmu = Fmu::load();
    let inst = parked(&fmu, 6.0, &[("frame.L", 15.0), ("frame.H", 7.0)], &[]);
    let (x, z) = (read(&inst, "frame.x0"), read(&inst, "frame.z0"));
    for j in 0..=20 {
        let h = 7.0 * j as f64 / 20.0;
        assert!(
            (x[j] - 0.0).abs() < 1e-12 && (z[j] - h).abs() < 1e-12,
            "left {j}"
        );
        assert!((x[50 + j] - 15.0).abs() < 1e-12 && (z[50 + j] - (7.0 - h)).abs() < 1e-12);
    }
    for j in 0..=30 {
        let s = 15.0 * j as f64 / 30.0;
        assert!(
            (x[20 + j] - s).abs() < 1e-12 && (z[20 + j] - 7.0).abs() < 1e-12,
            "top {j}"
        );
    }
}

#[test]
fn a_load_parked_at_mid_span_deflects_the_frame_as_the_portal_formula_says() {
    // No self-weight: the frame carries only the trolley and the payload hanging at mid-span,
    // P = (m_T + m_P) g. With the top beam's EA x 1000 the closed form for a portal with
    // clamped column bases, delta = P L^3 / (96 E I_b) (2 + k) / (1 + 2 k) + P H / (2 E A_c),
    // holds to 2.6e-7 (model/tests/statics.rs); each column shortens by P H / (2 E A_c).
    let fmu = Fmu::load();
    let inst = fmu.instantiate("shape");
    inst.enter_initialization();
    assert_eq!(
        inst.set_integer(&[vr("trolley.mode"), vr("gantry.mode")], &[0, 0]),
        OK
    );
    assert_eq!(inst.set_boolean(&[vr("options.selfWeight")], &[0]), OK);
    assert_eq!(inst.set_real(&[vr("trolley.s0")], &[6.0]), OK);
    let read_one = |name: &str| inst.get_real(&[vr(name)]).1[0];
    let stiff_beam = read_one("topBeam.A") * 1e3;
    assert_eq!(inst.set_real(&[vr("topBeam.A")], &[stiff_beam]), OK);
    assert_eq!(inst.exit(), OK, "{:?}", inst.log.take());
    let (l, h, e) = (
        read_one("frame.L"),
        read_one("frame.H"),
        read_one("material.E"),
    );
    let (i_b, i_c, a_c) = (
        read_one("topBeam.Ivertical"),
        read_one("legs.IinPlane"),
        read_one("legs.A"),
    );
    let p = (read_one("trolley.mass") + read_one("payload.mass")) * read_one("g");
    let k = (i_c / h) / (i_b / l);
    let shortening = p * h / (2.0 * e * a_c);
    let bending = p * l.powi(3) / (96.0 * e * i_b) * (2.0 + k) / (1.0 + 2.0 * k);
    let uz = read(&inst, "frame.uz");
    let ux = read(&inst, "frame.ux");
    let w = -uz[MIDSPAN - 1];
    println!(
        "mid-span {w:.6e} m against {:.6e} ({:.1e}), corner {:.3e} against {shortening:.3e} \
         ({:.1e})",
        bending + shortening,
        w / (bending + shortening) - 1.0,
        -uz[20],
        -uz[20] / shortening - 1.0
    );
    assert!((w / (bending + shortening) - 1.0).abs() < 1e-6, "{w}");
    assert!((-uz[20] / shortening - 1.0).abs() < 1e-10); // measured 1e-12: exact
                                                         // The station of the mid-span outputs, and a symmetric deflection line: the beam sags the
                                                         // same either side, the corners move apart by the same amount, no sway.
    assert!((uz[MIDSPAN - 1] - read_one("midspan.z")).abs() < 1e-15);
    for j in 0..=30 {
        assert!((uz[20 + j] - uz[50 - j]).abs() < 1e-12 * w, "top {j}");
    }
    for j in 0..=20 {
        assert!((ux[j] + ux[70 - j]).abs() < 1e-12 * w, "columns {j}");
        assert!((uz[j] - uz[70 - j]).abs() < 1e-12 * w, "columns {j}");
    }
    assert_eq!((uz[0], ux[0], uz[70]), (0.0, 0.0, 0.0), "clamped bases");
}

#[test]
fn while_the_crane_moves_the_mid_span_station_is_the_mid_span_output() {
    // The default scenario (trolley, gantry and hoist moving, 3D frame) at 10 ms for 8 s.
    let fmu = Fmu::load();
    let inst = fmu.instantiate("shape");
    inst.initialize();
    let mid = [
        vr(&format!("frame.ux[{MIDSPAN}]")),
        vr(&format!("frame.uy[{MIDSPAN}]")),
        vr(&format!("frame.uz[{MIDSPAN}]")),
        vr("midspan.x"),
        vr("midspan.y"),
        vr("midspan.z"),
    ];
    let mut largest: f64 = 0.0;
    for n in 0..800 {
        assert_eq!(inst.do_step(n as f64 * 0.01, 0.01), OK);
        let (_, v) = inst.get_real(&mid);
        for axis in 0..3 {
            assert!(
                (v[axis] - v[axis + 3]).abs() <= 1e-15,
                "t = {}: {v:?}",
                n + 1
            );
        }
        largest = largest.max(v[2].abs());
    }
    assert!(largest > 1e-3, "the beam deflects: {largest}");
}

#[test]
fn on_a_coarser_mesh_the_stations_interpolate_the_elements() {
    // 10 top-beam elements: station 36 (mid-span) is a node, station 22 lies a third of the way
    // into the first element. Under the load parked at mid-span alone (no self-weight by
    // default) the exact deflection between nodes is a cubic, which the Hermite functions
    // interpolate exactly: both meshes give it to round-off at every station (measured 1.5e-13
    // of the deflection), so the stations read the elements' field, not the nearest node.
    let fmu = Fmu::load();
    let coarse = parked(&fmu, 6.0, &[], &[("frame.nTop", 10)]);
    let fine = parked(&fmu, 6.0, &[], &[]);
    let (c, f) = (read(&coarse, "frame.uz"), read(&fine, "frame.uz"));
    let w = f[MIDSPAN - 1].abs();
    println!(
        "10 vs 30 elements, of the mid-span deflection: mid-span {:.1e}, station 22 {:.1e}",
        (c[MIDSPAN - 1] - f[MIDSPAN - 1]).abs() / w,
        (c[21] - f[21]).abs() / w
    );
    assert!((c[MIDSPAN - 1] - f[MIDSPAN - 1]).abs() < 1e-11 * w);
    assert!((c[21] - f[21]).abs() < 1e-11 * w);
    // Not a node's value: station 22 differs from both of the coarse element's nodes (stations
    // 21 and 24, at x = 0 and 1.2 m) by more than 5 % of the mid-span deflection.
    assert!((c[21] - c[20]).abs() > 0.05 * w && (c[21] - c[23]).abs() > 0.05 * w);
}
