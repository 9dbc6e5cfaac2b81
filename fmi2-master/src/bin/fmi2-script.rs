//! `fmi2-script SCRIPT`: a small co-simulation master that runs one script against FMU
//! binaries and prints what it records as CSV on stdout. It is the same Rust on every system,
//! so the one script run on Linux against `binaries/linux64` and under wine against
//! `binaries/win64` compares the two binaries and nothing else (tests/python/test_windows.py).
//!
//! One command a line (`#` starts a comment); names are the script's own for each instance,
//! value references are numbers (the test reads them from the model description):
//!
//! ```text
//! load NAME FILE GUID        load a binary and instantiate it (Co-Simulation)
//! real NAME VR VALUE         fmi2SetReal (also integer, boolean: 0 or 1)
//! connect FROM VR TO VR [FACTOR OFFSET]
//!                            a Real output feeds a Real input (times FACTOR plus OFFSET)
//! init START STOP            every instance: fmi2SetupExperiment, enter initialization; the
//!                            connections' values passed on; every instance: exit
//! record NAME VR [VR ...]    columns of the CSV (its header before the first row), recorded
//!                            after every step from then on
//! step H N                   N communication steps of H from the master's time t0, at
//!                            t0 + k h (h in whole nanoseconds): every instance steps with the
//!                            inputs of t_k, then the row is recorded, then the outputs are
//!                            passed on (libcosim's fixed-step algorithm, Jacobi)
//! time T                     sets the master's time (after a restore)
//! save NAME FILE             fmi2GetFMUstate + fmi2SerializeFMUstate, the bytes to FILE
//! restore NAME FILE          the bytes of FILE, fmi2DeSerializeFMUstate + fmi2SetFMUstate
//! ```
//!
//! A call that does not return fmi2OK stops the run: the FMU's messages on stderr, exit 1.

use std::io::Write;
use std::process::ExitCode;

use fmi2_master::{Fmu, Instance, State, Status, Vr, OK};

struct Master {
    /// Instances in load order (the order they are initialized and stepped in).
    instances: Vec<(String, Instance<'static>)>,
    /// (from, output, to, input, factor, offset)
    connections: Vec<(usize, Vr, usize, Vr, f64, f64)>,
    columns: Vec<(usize, Vr)>,
    /// Whether the CSV's header line (written before the first row) is out.
    header: bool,
    time: f64,
    out: std::io::BufWriter<std::io::Stdout>,
}

fn main() -> ExitCode {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: fmi2-script SCRIPT (the commands are in this program's source)");
        return ExitCode::from(2);
    };
    let script = match std::fs::read_to_string(&path) {
        Ok(text) => text,
        Err(e) => {
            eprintln!("fmi2-script: {path}: {e}");
            return ExitCode::from(2);
        }
    };
    let mut master = Master {
        instances: Vec::new(),
        connections: Vec::new(),
        columns: Vec::new(),
        header: false,
        time: 0.0,
        out: std::io::BufWriter::new(std::io::stdout()),
    };
    for (number, line) in script.lines().enumerate() {
        let words: Vec<&str> = line
            .split('#')
            .next()
            .unwrap_or("")
            .split_whitespace()
            .collect();
        if words.is_empty() {
            continue;
        }
        if let Err(e) = master.command(&words) {
            eprintln!("fmi2-script: {path}:{}: {line}: {e}", number + 1);
            return ExitCode::FAILURE;
        }
    }
    master
        .out
        .flush()
        .map_or(ExitCode::FAILURE, |_| ExitCode::SUCCESS)
}

fn number<T: std::str::FromStr>(word: &str) -> Result<T, String> {
    word.parse()
        .map_err(|_| format!("{word:?} is not a number"))
}

impl Master {
    fn command(&mut self, words: &[&str]) -> Result<(), String> {
        match words {
            ["load", name, file, guid] => {
                // A leaked library: loaded once, for the life of this process.
                let fmu: &'static Fmu = Box::leak(Box::new(Fmu::load_from(file.as_ref(), guid)));
                let instance = fmu
                    .instantiate_with(name, guid, None, true)
                    .ok_or("fmi2Instantiate returned NULL")?;
                self.instances.push((name.to_string(), instance));
                Ok(())
            }
            ["real", name, vr, value] => {
                let i = self.instance(name)?;
                let status = i.set_real(&[number(vr)?], &[number(value)?]);
                checked(i, status, "fmi2SetReal")
            }
            ["integer", name, vr, value] => {
                let i = self.instance(name)?;
                let status = i.set_integer(&[number(vr)?], &[number(value)?]);
                checked(i, status, "fmi2SetInteger")
            }
            ["boolean", name, vr, value] => {
                let i = self.instance(name)?;
                let status = i.set_boolean(&[number(vr)?], &[number(value)?]);
                checked(i, status, "fmi2SetBoolean")
            }
            ["init", start, stop] => {
                let (start, stop): (f64, f64) = (number(start)?, number(stop)?);
                for (_, i) in &self.instances {
                    checked(i, i.setup(start, Some(stop)), "fmi2SetupExperiment")?;
                    checked(i, i.enter(), "fmi2EnterInitializationMode")?;
                }
                self.transfer()?;
                for (_, i) in &self.instances {
                    checked(i, i.exit(), "fmi2ExitInitializationMode")?;
                }
                self.time = start;
                Ok(())
            }
            ["connect", from, output, to, input, scale @ ..] => {
                let (factor, offset) = match scale {
                    [] => (1.0, 0.0),
                    [factor, offset] => (number(factor)?, number(offset)?),
                    _ => return Err("connect takes a FACTOR and an OFFSET, or neither".into()),
                };
                let (from, output) = (self.index(from)?, number(output)?);
                let (to, input) = (self.index(to)?, number(input)?);
                self.connections
                    .push((from, output, to, input, factor, offset));
                Ok(())
            }
            ["record", name, vrs @ ..] => {
                let index = self.index(name)?;
                for vr in vrs {
                    self.columns.push((index, number(vr)?));
                }
                Ok(())
            }
            ["step", h, n] => {
                let (h, n): (f64, u64) = (number(h)?, number(n)?);
                let (t0, h_ns) = (self.time, (h * 1e9).round() as u64);
                let at = |k: u64| t0 + (k * h_ns) as f64 / 1e9;
                (0..n).try_for_each(|k| self.step(at(k), at(k + 1)))
            }
            ["time", t] => {
                self.time = number(t)?;
                Ok(())
            }
            ["save", name, file] => {
                let i = self.instance(name)?;
                let mut state: State = std::ptr::null_mut();
                checked(i, i.get_state(&mut state), "fmi2GetFMUstate")?;
                let (status, bytes) = i.serialize(state);
                checked(i, status, "fmi2SerializeFMUstate")?;
                checked(i, i.free_state(&mut state), "fmi2FreeFMUstate")?;
                std::fs::write(file, bytes).map_err(|e| format!("{file}: {e}"))
            }
            ["restore", name, file] => {
                let i = self.instance(name)?;
                let bytes = std::fs::read(file).map_err(|e| format!("{file}: {e}"))?;
                let mut state: State = std::ptr::null_mut();
                checked(
                    i,
                    i.deserialize(&bytes, &mut state),
                    "fmi2DeSerializeFMUstate",
                )?;
                checked(i, i.set_state(state), "fmi2SetFMUstate")?;
                checked(i, i.free_state(&mut state), "fmi2FreeFMUstate")
            }
            _ => Err("unknown command or wrong number of words".to_string()),
        }
    }

    /// One communication step from `t` to `t_next`: every instance stepped, the row recorded,
    /// the outputs passed on.
    fn step(&mut self, t: f64, t_next: f64) -> Result<(), String> {
        for (_, i) in &self.instances {
            checked(i, i.do_step(t, t_next - t), "fmi2DoStep")?;
        }
        self.time = t_next;
        if self.columns.is_empty() {
            return self.transfer();
        }
        if !self.header {
            let names = self
                .columns
                .iter()
                .map(|(i, vr)| format!(",{}.{vr}", self.instances[*i].0));
            writeln!(self.out, "time{}", names.collect::<String>()).map_err(|e| e.to_string())?;
            self.header = true;
        }
        let mut row = format!("{t_next:?}");
        for &(index, vr) in &self.columns {
            row.push_str(&format!(",{:?}", self.get(index, vr)?));
        }
        writeln!(self.out, "{row}").map_err(|e| e.to_string())?;
        self.transfer()
    }

    /// Every connected output read, then written to its input (a Jacobi exchange).
    fn transfer(&self) -> Result<(), String> {
        let mut values = Vec::with_capacity(self.connections.len());
        for &(from, output, ..) in &self.connections {
            values.push(self.get(from, output)?);
        }
        for (&(_, _, to, input, factor, offset), x) in self.connections.iter().zip(values) {
            let i = &self.instances[to].1;
            checked(
                i,
                i.set_real(&[input], &[factor * x + offset]),
                "fmi2SetReal",
            )?;
        }
        Ok(())
    }

    fn get(&self, index: usize, vr: Vr) -> Result<f64, String> {
        let i = &self.instances[index].1;
        let (status, values) = i.get_real(&[vr]);
        checked(i, status, "fmi2GetReal")?;
        Ok(values[0])
    }

    fn index(&self, name: &str) -> Result<usize, String> {
        self.instances
            .iter()
            .position(|(n, _)| n == name)
            .ok_or_else(|| format!("no instance {name:?} loaded"))
    }

    fn instance(&self, name: &str) -> Result<&Instance<'static>, String> {
        Ok(&self.instances[self.index(name)?].1)
    }
}

/// fmi2OK, or an error with the FMU's logged messages.
fn checked(instance: &Instance, status: Status, call: &str) -> Result<(), String> {
    if status == OK {
        return Ok(());
    }
    let log: Vec<String> = instance.log.take().into_iter().map(|m| m.text).collect();
    Err(format!("{call} returned {status}: {}", log.join(" | ")))
}
