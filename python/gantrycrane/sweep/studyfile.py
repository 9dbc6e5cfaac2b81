"""A study file (TOML or YAML) read and checked into a `Study`.

    name = "small"                     # optional; default: the file's stem
    stop_time = 4.0                    # [s], > 0
    step = 0.01                        # communication step [s]; default 0.01
    outputs = ["midspan.z"]            # FMU outputs recorded (time series kept if timeseries)
    summaries = ["peak_zC", "peak_swing", "residual_swing", "settle:midspan.z"]
    timeseries = false                 # also keep each case's recorded outputs (Parquet)
    settle_window = 2.0                # [s] window at the end for settle: summaries (default:
                                       #   2 s, or stop_time if shorter)

    [base]                             # FMU parameters for every case (names from the
    "payload.mass" = 400.0             #   model description)

    [design]
    kind = "grid"                      # "grid" (full factorial) or "lhs" (Latin hypercube)
    samples = 20                       # lhs only: number of cases
    seed = 1                           # lhs only: the sample's seed

    [vary]                             # the factors: one per key
    "payload.mass" = [100, 400, 1000]                      # a list of values
    "trolley.vmax" = { min = 0.5, max = 3.0, num = 6 }     # a range (num points; lhs: bounds)
    "hoist.length0" = { start = 3, stop = 6, step = 1 }    # a stepped range, stop included
    profile = { levels = { V1 = { "trolley.vmax" = 1.0, "trolley.accel" = 0.5 }, ... } }
                                       # a named factor whose levels set several parameters

Every parameter name is checked against the FMU's model description (unknown names are
rejected with the closest matches), its causality (only parameters can be set) and its type;
a key error names the key and the allowed values.
"""

import dataclasses
import difflib
import math
import pathlib

import numpy as np

from . import summaries as summaries_mod

TOP_KEYS = {"name", "description", "stop_time", "step", "outputs", "summaries", "timeseries",
            "settle_window", "base", "design", "vary"}
DESIGN_KINDS = ("grid", "lhs")
RANGE_KEYS = ({"min", "max", "num"}, {"min", "max"}, {"start", "stop", "step"})
SETTABLE = ("parameter", "input")


class StudyError(ValueError):
    """An invalid study file: the message names the key and what is allowed."""


@dataclasses.dataclass(frozen=True)
class Factor:
    """One varied factor.

    kind "values": `values` is the list of values of parameter `name`;
    kind "range": continuous bounds `lo`, `hi` (lhs samples them; a grid uses `values`);
    kind "levels": `levels` maps each level's label to the parameters it sets.
    """

    name: str
    kind: str
    values: tuple = ()
    lo: float = math.nan
    hi: float = math.nan
    levels: tuple = ()  # ((label, {param: value}), ...)

    @property
    def labels(self):
        return [label for label, _ in self.levels] if self.kind == "levels" else list(self.values)

    def parameters(self):
        """FMU parameters this factor sets."""
        if self.kind == "levels":
            names = []
            for _, params in self.levels:
                names += [n for n in params if n not in names]
            return names
        return [self.name]


@dataclasses.dataclass(frozen=True)
class Study:
    name: str
    stop_time: float
    step: float
    outputs: tuple
    summaries: tuple
    timeseries: bool
    settle_window: float
    base: dict
    design: str
    samples: int
    seed: int
    factors: tuple
    description: str = ""
    source: str = ""

    def settings(self):
        """What a result depends on besides the parameters (part of every case id)."""
        return {"stop_time": self.stop_time, "step": self.step,
                "summaries": list(self.summaries), "settle_window": self.settle_window}


def load(path, variables=None):
    """Reads a study file; `variables` ({name: fmpy ScalarVariable}, from the FMU's model
    description) checks the parameter names, causalities and types."""
    path = pathlib.Path(path)
    if not path.is_file():
        raise StudyError(f"{path}: no such study file")
    text = path.read_text()
    if path.suffix == ".toml":
        import tomllib

        try:
            raw = tomllib.loads(text)
        except tomllib.TOMLDecodeError as e:
            raise StudyError(f"{path}: not valid TOML: {e}") from None
    elif path.suffix in (".yaml", ".yml"):
        import yaml

        try:
            raw = yaml.safe_load(text)
        except yaml.YAMLError as e:
            raise StudyError(f"{path}: not valid YAML: {e}") from None
    else:
        raise StudyError(f"{path}: a study file ends in .toml, .yaml or .yml")
    return parse(raw, variables, name=path.stem, source=str(path))


def _number(key, value, positive=False):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise StudyError(f"{key}: expected a finite number, got {value!r}")
    if positive and value <= 0:
        raise StudyError(f"{key}: must be > 0, got {value!r}")
    return float(value)


def close_matches(name, names):
    return difflib.get_close_matches(name, names, n=5, cutoff=0.5)


def check_variable(key, name, variables, settable=True):
    """The fmpy variable `name`, or a StudyError naming the key and the closest names."""
    if variables is None:
        return None
    v = variables.get(name)
    if v is None:
        pool = [n for n, x in variables.items() if not settable or x.causality in SETTABLE]
        near = close_matches(name, pool)
        hint = f"; did you mean {', '.join(near)}?" if near else ""
        raise StudyError(f"{key}: {name!r} is not a variable of the FMU{hint}")
    if settable and v.causality not in SETTABLE:
        raise StudyError(f"{key}: {name!r} is a{'n' if v.causality[0] in 'aeiou' else ''} "
                         f"{v.causality} of the FMU and cannot be set; only parameters can")
    return v


def coerce(key, name, value, variables):
    """A parameter value converted to the variable's type (Real, Integer, Boolean)."""
    v = check_variable(key, name, variables)
    kind = v.type if v is not None else None
    if isinstance(value, (list, dict)) or value is None or isinstance(value, str):
        raise StudyError(f"{key}: expected a number or a boolean for {name!r}, got {value!r}")
    if kind == "Boolean":
        if isinstance(value, bool) or value in (0, 1):
            return bool(value)
        raise StudyError(f"{key}: {name!r} is a Boolean: true/false (or 0/1), got {value!r}")
    if kind == "Integer":
        if isinstance(value, bool) or float(value) != int(value):
            raise StudyError(f"{key}: {name!r} is an Integer, got {value!r}")
        return int(value)
    if kind is None:  # no model description to check against: the value as written
        return value
    if isinstance(value, bool):
        raise StudyError(f"{key}: {name!r} is a Real, got the boolean {value!r}")
    if not math.isfinite(float(value)):
        raise StudyError(f"{key}: {name!r} must be finite, got {value!r}")
    return float(value)


def _factor(key, spec, variables, design):
    if isinstance(spec, list):
        if not spec:
            raise StudyError(f"{key}: an empty list of values")
        values = tuple(coerce(key, key.split(".", 1)[1], x, variables) for x in spec)
        if len(set(values)) != len(values):
            raise StudyError(f"{key}: repeated values {list(spec)}")
        return Factor(key.split(".", 1)[1], "values", values=values)
    if not isinstance(spec, dict):
        raise StudyError(f"{key}: expected a list of values, a range table "
                         f"({{min, max, num}} or {{start, stop, step}}) or {{levels = ...}}, "
                         f"got {spec!r}")
    name = key.split(".", 1)[1]
    if set(spec) == {"levels"}:
        levels = spec["levels"]
        if not isinstance(levels, dict) or not levels:
            raise StudyError(f"{key}.levels: expected a table of named levels, each a table of "
                             f"parameters")
        out = []
        for label, params in levels.items():
            if not isinstance(params, dict):
                raise StudyError(f"{key}.levels.{label}: expected a table of parameters, got "
                                 f"{params!r}")
            out.append((str(label), {p: coerce(f"{key}.levels.{label}", p, x, variables)
                                     for p, x in params.items()}))
        return Factor(name, "levels", levels=tuple(out))
    keys = set(spec)
    if keys not in RANGE_KEYS:
        raise StudyError(f"{key}: a range is {{min, max, num}} (num points, ends included), "
                         f"{{min, max}} (lhs only) or {{start, stop, step}}; got the keys "
                         f"{sorted(keys)}")
    v = check_variable(key, name, variables)
    if v is not None and v.type == "Boolean":
        raise StudyError(f"{key}: {name!r} is a Boolean: give a list [false, true]")
    if "step" in keys:
        a, b = _number(f"{key}.start", spec["start"]), _number(f"{key}.stop", spec["stop"])
        h = _number(f"{key}.step", spec["step"], positive=True)
        if b < a:
            raise StudyError(f"{key}: stop ({b}) < start ({a})")
        n = int(math.floor((b - a) / h + 1e-9)) + 1
        grid = [a + i * h for i in range(n)]
        values = tuple(coerce(key, name, x, variables) for x in grid)
        return Factor(name, "values", values=values)
    lo, hi = _number(f"{key}.min", spec["min"]), _number(f"{key}.max", spec["max"])
    if not hi > lo:
        raise StudyError(f"{key}: max ({hi}) must be > min ({lo})")
    if "num" in keys:
        num = spec["num"]
        if isinstance(num, bool) or not isinstance(num, int) or num < 2:
            raise StudyError(f"{key}.num: an integer >= 2, got {num!r}")
        values = tuple(coerce(key, name, float(x), variables) for x in np.linspace(lo, hi, num))
        if len(set(values)) != len(values):
            raise StudyError(f"{key}: {num} points in [{lo}, {hi}] repeat for the Integer "
                             f"{name!r}")
        return Factor(name, "values", values=values, lo=lo, hi=hi)
    if design != "lhs":
        raise StudyError(f"{key}: a range without num needs design.kind = \"lhs\" (a grid "
                         f"needs {{min, max, num}} or a list)")
    return Factor(name, "range", lo=lo, hi=hi)


def parse(raw, variables=None, name="study", source=""):
    """A `Study` from the parsed file (a dict); raises StudyError."""
    if not isinstance(raw, dict):
        raise StudyError("a study file is a table of keys (stop_time, base, vary, ...)")
    unknown = sorted(set(raw) - TOP_KEYS)
    if unknown:
        raise StudyError(f"unknown key(s) {unknown}; allowed: {sorted(TOP_KEYS)}")
    if "stop_time" not in raw:
        raise StudyError("stop_time: missing (the simulated time [s] of every case)")
    stop = _number("stop_time", raw["stop_time"], positive=True)
    step = _number("step", raw.get("step", 0.01), positive=True)
    if step > stop:
        raise StudyError(f"step: {step} s is longer than stop_time ({stop} s)")
    n = stop / step
    if abs(n - round(n)) > 1e-9 * n:
        raise StudyError(f"stop_time: {stop} s is not a whole number of steps of {step} s")
    settle = _number("settle_window", raw.get("settle_window", min(2.0, stop)), positive=True)
    if settle > stop:
        raise StudyError(f"settle_window: {settle} s is longer than stop_time ({stop} s)")
    timeseries = raw.get("timeseries", False)
    if not isinstance(timeseries, bool):
        raise StudyError(f"timeseries: true or false, got {timeseries!r}")

    outputs = raw.get("outputs", [])
    if not isinstance(outputs, list) or not all(isinstance(o, str) for o in outputs):
        raise StudyError(f"outputs: a list of FMU variable names, got {outputs!r}")
    for o in outputs:
        check_variable("outputs", o, variables, settable=False)
    if len(set(outputs)) != len(outputs):
        raise StudyError(f"outputs: repeated names in {outputs}")

    sums = raw.get("summaries", list(summaries_mod.DEFAULT))
    if not isinstance(sums, list) or not sums or not all(isinstance(s, str) for s in sums):
        raise StudyError(f"summaries: a non-empty list of names; allowed: "
                         f"{summaries_mod.allowed()}")
    for s in sums:
        try:
            signal = summaries_mod.parse(s)
        except ValueError as e:
            raise StudyError(f"summaries: {e}") from None
        if signal is not None:
            check_variable("summaries", signal, variables, settable=False)
    if len(set(sums)) != len(sums):
        raise StudyError(f"summaries: repeated names in {sums}")

    base_raw = raw.get("base", {})
    if not isinstance(base_raw, dict):
        raise StudyError("base: a table of FMU parameters and their values")
    base = {k: coerce("base", k, v, variables) for k, v in base_raw.items()}

    design_raw = raw.get("design", {})
    if not isinstance(design_raw, dict):
        raise StudyError("design: a table with kind (grid or lhs), samples, seed")
    bad = sorted(set(design_raw) - {"kind", "samples", "seed"})
    if bad:
        raise StudyError(f"design: unknown key(s) {bad}; allowed: ['kind', 'samples', 'seed']")
    kind = design_raw.get("kind", "grid")
    if kind not in DESIGN_KINDS:
        raise StudyError(f"design.kind: {kind!r}; allowed: {list(DESIGN_KINDS)}")
    samples, seed = design_raw.get("samples", 0), design_raw.get("seed", 0)
    if kind == "lhs":
        if isinstance(samples, bool) or not isinstance(samples, int) or samples < 1:
            raise StudyError(f"design.samples: the number of cases of the Latin hypercube, an "
                             f"integer >= 1, got {samples!r}")
        if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
            raise StudyError(f"design.seed: an integer >= 0, got {seed!r}")
    elif "samples" in design_raw or "seed" in design_raw:
        raise StudyError("design.samples, design.seed: only for kind = \"lhs\"")

    vary = raw.get("vary", {})
    if not isinstance(vary, dict):
        raise StudyError("vary: a table of factors (parameter = [values] or a range, or "
                         "name = {levels = ...})")
    factors = tuple(_factor(f"vary.{k}", v, variables, kind) for k, v in vary.items())
    seen = {}
    for f in factors:
        for p in f.parameters():
            if p in seen:
                raise StudyError(f"vary.{f.name}: sets {p!r}, which vary.{seen[p]} sets too")
            seen[p] = f.name
    if kind == "lhs" and not factors:
        raise StudyError("vary: a Latin hypercube needs at least one factor")

    return Study(name=str(raw.get("name", name)), description=str(raw.get("description", "")),
                 stop_time=stop, step=step, outputs=tuple(outputs), summaries=tuple(sums),
                 timeseries=timeseries, settle_window=settle, base=base, design=kind,
                 samples=int(samples), seed=int(seed), factors=factors, source=source)
