//! documentation/index.html of CraneDriveController.fmu.

use crane_drive_controller::variables::VARIABLES;
use crane_drive_controller::GUID;

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// What the controller is, its equations, and every variable.
pub fn documentation() -> String {
    let mut rows = String::new();
    for v in &VARIABLES {
        let num = |x: Option<f64>| x.map_or(String::new(), |x| format!("{x}"));
        let range = format!("{} … {}", num(v.min), num(v.max));
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(v.name),
            v.vr,
            v.kind.name(),
            v.causality.name(),
            num(v.start),
            range,
            escape(v.unit.unwrap_or("")),
            escape(v.description)
        ));
    }
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>CraneDriveController FMU</title>
<style>body{{font-family:sans-serif;max-width:70em;margin:auto}}table{{border-collapse:collapse}}
td,th{{border:1px solid #ccc;padding:2px 6px;text-align:left}}</style></head><body>
<h1>CraneDriveController</h1>
<p>FMI 2.0 Co-Simulation FMU of a gantry crane's trolley, gantry and hoist drives, for the
loop with GantryCrane.fmu (<code>trolley.mode = 3</code>, <code>gantry.mode = 3</code>,
<code>hoist.mode = 1</code>). guid <code>{GUID}</code>.</p>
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
<h2>Variables</h2>
<table><tr><th>name</th><th>value reference</th><th>type</th><th>causality</th><th>start</th><th>range</th><th>unit</th><th>description</th></tr>
{rows}</table>
</body></html>
"#
    )
}
