//! Physical guard rails and resource limits through the real cdylib and its logger
//! (docs/guard-rails.md): each alarm raises its flag while its condition holds, logs once per
//! episode (a run of communication steps with the flag raised), clears when the condition goes
//! away and logs again in the next episode; absurd sizes are fmi2Error with the limit named.

mod common;

use common::*;

const H: f64 = 0.01;

/// Steps once with the given inputs; returns the flags (slack, endStop, notConverged,
/// minLength, coarseStep) after the step.
fn step(inst: &Instance, t: &mut f64, h: f64, trolley: f64, hoist: f64) -> [bool; 5] {
    let u = [vr("trolley.accelerationIn"), vr("hoist.accelerationIn")];
    assert_eq!(inst.set_real(&u, &[trolley, hoist]), OK);
    assert_eq!(inst.do_step(*t, h), OK, "{:?}", inst.log.take());
    *t += h;
    let names = [
        "flag.slackCable",
        "flag.endStop",
        "flag.notConverged",
        "flag.minLength",
        "flag.coarseStep",
    ];
    let (s, b) = inst.get_boolean(&names.map(vr));
    assert_eq!(s, OK);
    [b[0] != 0, b[1] != 0, b[2] != 0, b[3] != 0, b[4] != 0]
}

fn real(inst: &Instance, name: &str) -> f64 {
    let (s, v) = inst.get_real(&[vr(name)]);
    assert_eq!(s, OK);
    v[0]
}

/// Messages since the last call that contain `text`, with their status and category.
fn messages(inst: &Instance, text: &str) -> Vec<Message> {
    inst.log
        .take()
        .into_iter()
        .filter(|m| m.text.contains(text))
        .collect()
}

fn input_mode<'a>(fmu: &'a Fmu, name: &str, reals: &[(&str, f64)]) -> Instance<'a> {
    let inst = fmu.instantiate(name);
    let modes = [vr("trolley.mode"), vr("gantry.mode"), vr("hoist.mode")];
    assert_eq!(inst.set_integer(&modes, &[3, 0, 1]), OK);
    for (n, v) in reals {
        assert_eq!(inst.set_real(&[vr(n)], &[*v]), OK, "{n}");
    }
    inst.initialize();
    let _ = inst.log.take();
    inst
}

#[test]
fn the_end_stop_flag_holds_while_the_trolley_is_at_a_stop_and_logs_once_per_episode() {
    let fmu = Fmu::load();
    let inst = input_mode(&fmu, "end stop", &[("trolley.s0", 11.0)]);
    let mut t = 0.0;
    let mut logged = 0;
    for episode in 0..2 {
        // Push outwards at 1 m/s^2: the stop at 12 m is reached after about 1.4 s.
        let mut raised = 0;
        for _ in 0..400 {
            let flags = step(&inst, &mut t, H, 1.0, 0.0);
            let at_stop = real(&inst, "trolley.s") == 12.0;
            assert_eq!(flags[1], at_stop, "t = {t}");
            raised += flags[1] as usize;
        }
        assert!(raised > 100, "held at the stop for most of the push");
        let m = messages(&inst, "end stop");
        assert_eq!(m.len(), 1, "episode {episode}: {m:?}");
        assert_eq!(
            (m[0].status, m[0].category.as_str()),
            (WARNING, "logStatusWarning")
        );
        assert!(
            m[0].text.contains("s = 12 m") && m[0].text.contains("frame.L"),
            "{m:?}"
        );
        logged += m.len();
        // Pull back: the flag clears at once and no message comes.
        for _ in 0..100 {
            let flags = step(&inst, &mut t, H, -1.0, 0.0);
            assert!(!flags[1], "t = {t}");
        }
        // Brake to rest before the next push.
        for _ in 0..100 {
            let v = real(&inst, "trolley.v");
            assert!(!step(&inst, &mut t, H, (-v / H).clamp(-1.0, 1.0), 0.0)[1]);
        }
        assert!(messages(&inst, "end stop").is_empty());
    }
    assert_eq!(logged, 2, "one message per episode");
}

#[test]
fn a_slack_cable_raises_its_flag_and_logs_once_per_episode() {
    let fmu = Fmu::load();
    let inst = input_mode(&fmu, "slack", &[]);
    let mut t = 0.0;
    for kick in 0..2 {
        // Paying out at 20 m/s^2 > g for five steps, then braking the hoist to rest: the
        // tension goes negative (the beam, unloaded, rings, so it may cross zero more than once).
        let (mut episodes, mut raised) = (0, false);
        for k in 0..300 {
            let rate = real(&inst, "hoist.rate");
            let hoist = if k < 5 {
                20.0
            } else {
                (-rate / H).clamp(-2.0, 2.0)
            };
            let flags = step(&inst, &mut t, H, 0.0, hoist);
            // One internal step per communication step: the flag is the end tension's sign.
            assert_eq!(flags[0], real(&inst, "cable.tension") < 0.0, "t = {t}");
            episodes += usize::from(flags[0] && !raised);
            raised = flags[0];
        }
        assert!(!raised, "taut again at rest");
        assert!(episodes >= 1, "kick {kick}");
        let m = messages(&inst, "slack");
        assert_eq!(
            m.len(),
            episodes,
            "kick {kick}: one message per episode: {m:?}"
        );
        assert!(m
            .iter()
            .all(|m| m.status == WARNING && m.text.contains("cable.tension")));
    }
}

#[test]
fn the_minimum_length_flag_holds_while_the_hoist_is_stopped_there_and_logs_once_per_episode() {
    let fmu = Fmu::load();
    let inst = input_mode(&fmu, "min length", &[("hoist.length0", 1.0)]);
    let mut t = 0.0;
    for episode in 0..2 {
        // Hoist in at 0.25 m/s: the 0.5 m minimum is reached after about 2 s and held.
        for _ in 0..400 {
            let rate = real(&inst, "hoist.rate");
            let flags = step(&inst, &mut t, H, 0.0, ((-0.25 - rate) / H).clamp(-1.0, 1.0));
            let at_min = real(&inst, "hoist.length") <= 0.5 && real(&inst, "hoist.rate") == 0.0;
            assert_eq!(flags[3], at_min, "t = {t}");
        }
        assert!(step(&inst, &mut t, H, 0.0, -0.1)[3], "held at the minimum");
        let m = messages(&inst, "minimum length");
        assert_eq!(m.len(), 1, "episode {episode}: {m:?}");
        assert_eq!((m[0].status, m[0].category.as_str()), (OK, "logEvents"));
        assert!(m[0].text.contains("hoist.minLength = 0.5 m"), "{m:?}");
        // Pay out to 1 m again: the flag clears.
        for _ in 0..400 {
            let r = real(&inst, "hoist.length");
            let rate = real(&inst, "hoist.rate");
            let target = if r < 1.0 { 0.25 } else { 0.0 };
            let flags = step(
                &inst,
                &mut t,
                H,
                0.0,
                ((target - rate) / H).clamp(-1.0, 1.0),
            );
            assert!(!flags[3], "t = {t}");
        }
        assert!(messages(&inst, "minimum length").is_empty());
    }
}

#[test]
fn a_step_too_coarse_for_the_swing_raises_its_flag_and_logs_once_per_episode() {
    // dt = 0.2 s: coarse once the period 2 pi sqrt(r/g) < 2 s, i.e. r < 0.994 m.
    let fmu = Fmu::load();
    let dt = 0.2;
    let inst = input_mode(&fmu, "coarse", &[("solver.dt", dt), ("hoist.length0", 1.5)]);
    let mut t = 0.0;
    let coarse = |r: f64| dt > 0.1 * 2.0 * std::f64::consts::PI * (r / 9.81).sqrt();
    for episode in 0..2 {
        for (target, steps) in [(0.7, 40), (1.5, 40)] {
            for _ in 0..steps {
                let r = real(&inst, "hoist.length");
                let rate = real(&inst, "hoist.rate");
                let v = (0.5 * (target - r)).clamp(-0.2, 0.2);
                let flags = step(&inst, &mut t, dt, 0.0, ((v - rate) / dt).clamp(-0.5, 0.5));
                assert_eq!(flags[4], coarse(real(&inst, "hoist.length")), "t = {t}");
            }
            let m = messages(&inst, "swing period");
            let expected = usize::from(target < 1.0);
            assert_eq!(
                m.len(),
                expected,
                "episode {episode}, target {target}: {m:?}"
            );
            if let Some(m) = m.first() {
                assert_eq!(m.status, WARNING);
                assert!(m.text.contains("solver.dt = 0.2 s"), "{m:?}");
            }
        }
    }
}

#[test]
fn a_coupling_that_does_not_converge_logs_once_per_episode() {
    // Two iterations to a tolerance no iteration reaches while the trolley accelerates.
    let fmu = Fmu::load();
    let inst = fmu.instantiate("not converged");
    let modes = [vr("trolley.mode"), vr("gantry.mode"), vr("hoist.mode")];
    assert_eq!(inst.set_integer(&modes, &[3, 0, 1]), OK);
    assert_eq!(inst.set_integer(&[vr("solver.maxIterations")], &[2]), OK);
    assert_eq!(inst.set_real(&[vr("solver.tolerance")], &[1e-300]), OK);
    assert_eq!(inst.set_real(&[vr("trolley.s0")], &[2.0]), OK);
    inst.initialize();
    let _ = inst.log.take();
    let mut t = 0.0;
    let mut raised = 0;
    for _ in 0..100 {
        raised += step(&inst, &mut t, H, 0.5, 0.0)[2] as usize;
    }
    assert_eq!(raised, 100, "every step is unconverged");
    let m = messages(&inst, "did not converge");
    assert_eq!(m.len(), 1, "{m:?}");
    assert_eq!(m[0].status, WARNING);
    assert!(m[0].text.contains("solver.maxIterations = 2"), "{m:?}");
}

#[test]
fn absurd_sizes_are_errors_naming_the_limit_and_the_instance_can_be_corrected() {
    let fmu = Fmu::load();
    let inst = fmu.instantiate("limits");
    assert_eq!(inst.enter(), OK);
    let (top, leg) = (vr("frame.nTop"), vr("frame.nLeg"));
    assert_eq!(inst.set_integer(&[top, leg], &[9_000, 1_000]), OK);
    assert_eq!(inst.exit(), ERROR);
    inst.expect_error(&[
        "frame.nTop + 2 frame.nLeg = 11000",
        "at most 10000 elements",
    ]);
    // Beyond the XML's max the set itself is refused, and changes nothing.
    assert_eq!(inst.set_integer(&[top, leg], &[2_000_000_000, 20]), ERROR);
    inst.expect_error(&["frame.nTop = 2000000000", "[1, 10000]"]);
    assert_eq!(inst.get_integer(&[top, leg]), (OK, vec![9_000, 1_000]));
    assert_eq!(inst.set_integer(&[top, leg], &[30, 20]), OK);
    assert_eq!(inst.set_real(&[vr("solver.dt")], &[1e-7]), OK);
    assert_eq!(inst.exit(), ERROR);
    inst.expect_error(&["solver.dt = 0.0000001", "at least 0.000001 s"]);
    assert_eq!(inst.set_real(&[vr("solver.dt")], &[1e-3]), OK);
    assert_eq!(inst.exit(), OK, "corrected, the model builds");
    // 10^5 s in internal steps of 1e-3 s: 10^8 internal steps, refused before any step.
    assert_eq!(inst.do_step(0.0, 1e5), ERROR);
    inst.expect_error(&["at most 10000000 internal steps", "solver.dt = 0.001 s"]);
    assert_eq!(inst.real_status(2), (OK, 0.0), "no time passed");
    assert_eq!(inst.do_step(0.0, 0.01), OK);
}
