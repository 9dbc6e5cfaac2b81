//! What each FMU is and how it behaves as an FMU: the prose of its documentation/index.html
//! (the page's layout and variable table are fmi2-build's, the same for every FMU).

use fmi2_build::Fmu;

/// How many variables have causality `causality`.
fn count(fmu: &Fmu, causality: &str) -> usize {
    fmu.description
        .variables
        .iter()
        .filter(|v| v.causality == causality)
        .count()
}

/// GantryCrane: the model, its use, its behaviour at the FMI boundary.
pub fn gantry_crane(fmu: &Fmu, guid: &str) -> String {
    let experiment = |key: &str| fmu.description.default_experiment[key].clone();
    format!(
        r#"<p>FMI 2.0 Co-Simulation FMU of the nonlinear vibration of a moving gantry crane: a 3D
finite-element portal frame (top beam and two columns), a trolley travelling along the top
beam, a gantry travelling along the rails, and a hoisted payload swinging on its cable.
Outputs are in SI units, Z up, angles in rad. guid <code>{guid}</code>.</p>
<h2>Use</h2>
<ul>
<li>{params} parameters (fixed: set them before <code>fmi2ExitInitializationMode</code>),
{calc} calculated parameters, {inputs} inputs (used when the matching mode is "input"),
{outputs} outputs.</li>
<li>Default experiment: {start} to {stop} s, step {step} s. Any positive communication step is accepted
and split into internal steps of <code>solver.dt</code>. The model's t = 0 (the reference of
<code>trolley.tStart</code> and <code>gantry.tStart</code>) is the experiment's start time.
Communication points are checked against the FMU's time with a tolerance of
1e-9 s + 1e-9 |t|.</li>
<li>The model is built at <code>fmi2ExitInitializationMode</code>; invalid parameters are an
<code>fmi2Error</code> whose log message names the variable, and the instance stays in
initialization mode. Getters work in initialization mode.</li>
<li>A refused call (wrong state, unknown value reference, a value a variable cannot take, a
parameter set after initialization, a non-finite input, a wrong communication point, a
non-positive step) returns <code>fmi2Error</code>, logs why and changes nothing.</li>
<li>A failed <code>fmi2DoStep</code> returns <code>fmi2Error</code> and leaves the instance at
its last good state (retry, or restore an FMU state). <code>fmi2Discard</code> is never
returned by <code>fmi2DoStep</code>.</li>
<li>FMU states can be got, set, serialized and deserialized (also into another instance of the
same build); serialized states carry a magic, a format version, the guid and a checksum.</li>
<li>Errors are always logged (category <code>logStatusError</code>); <code>logStatusWarning</code>,
<code>logEvents</code> and <code>logCalls</code> follow <code>loggingOn</code> and
<code>fmi2SetDebugLogging</code>.</li>
</ul>
"#,
        params = count(fmu, "parameter"),
        calc = count(fmu, "calculatedParameter"),
        inputs = count(fmu, "input"),
        outputs = count(fmu, "output"),
        start = experiment("startTime"),
        stop = experiment("stopTime"),
        step = experiment("stepSize"),
    )
}

/// CraneDriveController: the controller's equations and its behaviour as an FMU.
pub fn crane_drive_controller(_fmu: &Fmu, guid: &str) -> String {
    format!(
        r#"<p>FMI 2.0 Co-Simulation FMU of a gantry crane's trolley, gantry and hoist drives, for the
loop with GantryCrane.fmu (<code>trolley.mode = 3</code>, <code>gantry.mode = 3</code>,
<code>hoist.mode = 1</code>). guid <code>{guid}</code>.</p>
<h2>Per axis</h2>
<ul>
<li>Profile: a trapezoidal move of <code>distance</code> from rest at <code>tStart</code> with
<code>vmax</code>, <code>amax</code> (a triangle if vmax is not reached).</li>
<li>Input shaper for trolley and gantry (<code>shaper.type</code>: 0 none, 1 ZV, 2 ZVD) on
the pendulum frequency omega = sqrt(g / r), r = <code>hoist.length</code> at
fmi2ExitInitializationMode: v_r(t) = sum A_i v_p(t - t_i). With <code>shaper.tracking = 1</code>
and a hoist move, the impulses are placed in the pendulum's phase along the hoist's reference
length: u_i(t) = Phi^-1(Phi(t) - i pi), Phi = integral of omega_d(r(t)), s_r = sum A_i s_p(u_i).</li>
<li>PI speed control with feed-forward and load compensation:
F_dem = m (a_r + kp (v_r + kpos (s_r - s) - v) + ki z) + F_load, dz/dt = the speed error (held
while the limit pushes the same way). F_load: the cable's pull -F e_X (trolley), -F e_Y
(gantry); for the hoist -W, W = cable.tension + mass hoist.aMeasured (the payload's pull along
the cable), filtered with <code>hoist.tauLoad</code>. The hoist's forces are reported as rope
forces (positive holding the payload).</li>
<li>Drive: tau dF/dt = clamp(F_dem, ±forceMax) - F.</li>
<li>Output: accelerationCmd = (F - F_load) / m.</li>
</ul>
<h2>As an FMU</h2>
<ul>
<li>Parameters are fixed (set before fmi2ExitInitializationMode); a value outside a
variable's range is refused with fmi2Error naming the variable and the range.</li>
<li>Calls out of order, unknown value references, wrong types, NULL arrays, non-finite values,
a wrong communication point: fmi2Error with a logged reason; nothing changes.</li>
<li>Any positive communication step, split into internal steps of at most
<code>controller.dt</code>. Inputs are held over a step. FMU states are not provided.</li>
</ul>
"#
    )
}

/// CraneDriveTrain: the drive trains' equations and their behaviour as an FMU.
pub fn crane_drive_train(fmu: &Fmu, guid: &str) -> String {
    format!(
        r#"<p>FMI 2.0 Co-Simulation FMU of a gantry crane's trolley, gantry and hoist drive trains:
per axis an electric motor, a gearbox and a wheel (trolley, gantry) or drum (hoist), with a
holding brake. It turns the motor torque the controller demands (<code>torqueDemand</code>)
into a force on the crane (<code>force</code>), given the axis speed the crane reports
(<code>speed</code>; for the hoist the rope speed, positive hoisting up), and reports power,
energy, the thermal state and the inertia reflected to the axis. {params} parameters,
{calc} calculated parameters, {inputs} inputs, {outputs} outputs. guid <code>{guid}</code>.</p>
<h2>Per axis</h2>
<ul>
<li>Motor speed omega = speed gearRatio / radius (rigid gearbox).</li>
<li>Torque limit T_max(omega) = T_lim min(1, baseSpeed / |omega|), T_lim = peakTorque, or
ratedTorque while the I2t thermal state theta (tau dtheta/dt = (T / ratedTorque)^2 - theta,
tau = <code>thermalTimeConstant</code>) has reached 1 and not cooled below 0.95. No motoring
torque above <code>maxSpeed</code>. T = torqueDemand clamped to ±T_max.</li>
<li>Losses lumped between the motor shaft and the axis, electrical power P_el = T omega:
motoring (T omega &ge; 0) F = efficiencyMotoring T gearRatio / radius; regenerating
F = T gearRatio / (radius efficiencyRegenerating).</li>
<li>Brake (<code>brake</code> in [0, 1]; 1 engaged): the motor gives no torque and
F = -clamp(c speed, ±brake brakeForce), c = brakeForce / 1e-3 m/s (a load W below the
capacity creeps at W / c).</li>
<li><code>reflectedMass</code> = (rotorInertia + gearInertia) gearRatio^2 / radius^2 is
reported for the crane to carry in its mass; the FMU does not apply it (it would have to
differentiate the measured speed).</li>
<li>energyDrawn, energyRegenerated: the integrals of the positive and negative parts of P_el;
work: the integral of force speed.</li>
</ul>
<h2>As an FMU</h2>
<ul>
<li>Parameters are fixed (set before fmi2ExitInitializationMode); a value outside a
variable's range is refused with fmi2Error naming the variable and the range;
peakTorque &lt; ratedTorque and maxSpeed &lt; baseSpeed are refused at
fmi2ExitInitializationMode.</li>
<li>Calls out of order, unknown value references, wrong types, NULL arrays, non-finite values,
a wrong communication point: fmi2Error with a logged reason; nothing changes.</li>
<li>Any positive communication step, split into internal steps of at most
<code>drivetrain.dt</code>; inputs are held over a step, and over an internal step the
torque is constant, so the energies and the thermal state are integrated exactly. FMU states
are not provided.</li>
</ul>
"#,
        params = count(fmu, "parameter"),
        calc = count(fmu, "calculatedParameter"),
        inputs = count(fmu, "input"),
        outputs = count(fmu, "output"),
    )
}

/// The prose of the FMU `identifier`'s page.
pub fn of(identifier: &str) -> fn(&Fmu, &str) -> String {
    match identifier {
        "GantryCrane" => gantry_crane,
        "CraneDriveController" => crane_drive_controller,
        _ => crane_drive_train,
    }
}

/// Where every FMU's binaries run (the same for all three).
pub const SYSTEMS: &str = r#"<h2>Systems</h2>
<ul>
<li><code>binaries/linux64</code>: x86-64 Linux with glibc 2.17 or newer.</li>
<li><code>binaries/win64</code>: 64-bit Windows 10 or later (it imports only Windows' own DLLs
and the Universal C Runtime).</li>
<li><code>binaries/darwin64</code>: macOS 11 or later, one universal file for Intel (from 10.12)
and Apple Silicon.</li>
</ul>
"#;
