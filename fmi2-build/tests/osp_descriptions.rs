//! The OSP interface descriptions beside the three FMUs' model descriptions (issue 15): each
//! checked against its model description by the build recipe, and the groups a system joins
//! by variable-group connections (crane and drive train ports, crane measurements and
//! controller inputs) fit one another: the same length, units, and one side giving what the
//! other takes.

use std::path::Path;

use fmi2_build::description::ModelDescription;
use fmi2_build::osp::{self, VariableGroup};
use fmi2_build::Fmu;

/// The FMU in `dir` of the workspace (`.`: the crane).
fn fmu(dir: &str) -> Fmu {
    Fmu::at(&Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(dir)).unwrap()
}

fn groups(f: &Fmu) -> Vec<VariableGroup> {
    let (_, text) = f.osp_description().unwrap().expect("an OSP description");
    osp::parse(&text).unwrap()
}

fn group<'a>(groups: &'a [VariableGroup], name: &str) -> &'a VariableGroup {
    groups.iter().find(|g| g.name == name).unwrap()
}

fn causality<'a>(d: &'a ModelDescription, name: &str) -> &'a str {
    &d.variables
        .iter()
        .find(|v| v.name == name)
        .unwrap()
        .causality
}

fn unit<'a>(d: &'a ModelDescription, name: &str) -> Option<&'a str> {
    d.variables
        .iter()
        .find(|v| v.name == name)
        .unwrap()
        .unit
        .as_deref()
}

/// The groups `a` of FMU `fa` and `b` of `fb` connect variable by variable: as many, the
/// same units, and each pair one output and one input.
fn fit(fa: &Fmu, a: &VariableGroup, fb: &Fmu, b: &VariableGroup) {
    let (va, vb) = (a.all_variables(), b.all_variables());
    assert_eq!(va.len(), vb.len(), "{} and {}", a.name, b.name);
    for (x, y) in va.iter().zip(&vb) {
        let (da, db) = (&fa.description, &fb.description);
        assert_eq!(unit(da, x), unit(db, y), "{x} and {y}");
        let mut pair = [causality(da, x), causality(db, y)];
        pair.sort_unstable();
        assert_eq!(pair, ["input", "output"], "{x} and {y}");
    }
}

#[test]
fn every_fmu_has_a_checked_osp_description_named_as_libcosim_looks_for_it() {
    for (dir, name) in [
        (".", "GantryCrane_OspModelDescription.xml"),
        (
            "controller/fmu",
            "CraneDriveController_OspModelDescription.xml",
        ),
        ("drivetrain/fmu", "CraneDriveTrain_OspModelDescription.xml"),
    ] {
        let (file, _) = fmu(dir).osp_description().unwrap().unwrap();
        assert_eq!(file, name);
    }
}

#[test]
fn the_cranes_ports_fit_the_drive_trains_and_its_measurements_the_controllers() {
    let (crane, train, controller) = (fmu("."), fmu("drivetrain/fmu"), fmu("controller/fmu"));
    let (c, t, k) = (groups(&crane), groups(&train), groups(&controller));
    for axis in ["trolley", "gantry", "hoist"] {
        let port = format!("{axis}.port");
        let (a, b) = (group(&c, &port), group(&t, &port));
        assert_eq!(a.kind, "LinearMechanicalPort");
        // Force first, velocity second on both sides: libcosim pairs nested groups in order.
        let kinds = |g: &VariableGroup| g.groups.iter().map(|x| x.kind.clone()).collect::<Vec<_>>();
        assert_eq!(kinds(a), ["Force", "LinearVelocity"]);
        assert_eq!(kinds(a), kinds(b));
        fit(&crane, a, &train, b);
        // The crane takes the force and gives the speed.
        assert_eq!(causality(&crane.description, a.all_variables()[0]), "input");
    }
    fit(
        &crane,
        group(&c, "measurements"),
        &controller,
        group(&k, "measurements"),
    );
}

#[test]
fn a_broken_description_is_refused_naming_what_is_wrong() {
    let crane = fmu(".");
    let (_, text) = crane.osp_description().unwrap().unwrap();
    let refused = |from: &str, to: &str| {
        assert!(text.contains(from), "{from}");
        let groups = osp::parse(&text.replacen(from, to, 1)).unwrap();
        osp::check(&groups, &crane.description).unwrap_err()
    };
    let e = refused("ref=\"trolley.forceIn\"", "ref=\"trolley.forceOut\"");
    assert!(e.contains("trolley.forceOut is not a variable"), "{e}");
    let e = refused(
        "ref=\"trolley.v\" unit=\"m/s\"",
        "ref=\"trolley.accelerationIn\" unit=\"m/s2\"",
    );
    assert!(e.contains("a port takes one of force and velocity"), "{e}");
    let e = refused(
        "ref=\"trolley.v\" unit=\"m/s\"",
        "ref=\"trolley.v\" unit=\"N\"",
    );
    assert!(e.contains("unit"), "{e}");
}
