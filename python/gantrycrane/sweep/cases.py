"""The cases of a study: a full grid over the factors, or a Latin-hypercube sample of a given
size with a seed, each with a stable id.

A case's id is the first 16 hex digits of the SHA-256 of its canonical JSON: every parameter it
sets (base and factors, sorted by name, values in their FMU type) and the study settings the
result depends on (stop time, step, summaries, settling window). The same parameters give the
same id in every process, on every machine and in every later run, which is what resuming relies
on; changing anything a result depends on gives a new id.
"""

import dataclasses
import hashlib
import itertools
import json
import math

import numpy as np


@dataclasses.dataclass(frozen=True)
class Case:
    index: int    # position in the study's order
    id: str       # stable hash of params and settings
    labels: dict  # factor -> its value (a level's label for a levels factor)
    params: dict  # every FMU parameter the case sets (base, then factors)


def canonical(params, settings):
    body = {"params": {k: params[k] for k in sorted(params)}, "settings": settings}
    return json.dumps(body, sort_keys=True, separators=(",", ":"), allow_nan=False)


def case_id(params, settings):
    return hashlib.sha256(canonical(params, settings).encode()).hexdigest()[:16]


def _apply(factor, choice, params):
    """Sets the parameters of `factor` at `choice` (a value, or a level's label); returns the
    label recorded for the factor."""
    if factor.kind == "levels":
        params.update(dict(factor.levels)[choice])
        return choice
    params[factor.name] = choice
    return choice


def _make(study, index, choices):
    params = dict(study.base)
    labels = {}
    for f, c in zip(study.factors, choices):
        labels[f.name] = _apply(f, c, params)
    return Case(index=index, id=case_id(params, study.settings()), labels=labels, params=params)


def grid(study):
    """Every combination of the factors' values (the first factor varies slowest)."""
    choices = itertools.product(*[f.labels for f in study.factors])
    return [_make(study, i, c) for i, c in enumerate(choices)]


def lhs_unit(n, d, seed):
    """A Latin hypercube of n points in [0, 1)^d: in each dimension every one of the n strata
    [i/n, (i+1)/n) holds exactly one point, placed uniformly at random within it."""
    rng = np.random.default_rng(seed)
    u = np.empty((n, d))
    for j in range(d):
        u[:, j] = (rng.permutation(n) + rng.random(n)) / n
    return u


def lhs(study, variables=None):
    """A Latin-hypercube sample of study.samples cases: a range factor is sampled uniformly in
    [min, max] (rounded for an Integer parameter); a list or levels factor picks its value by
    the stratum, so each value appears as evenly as the sample size allows."""
    n = study.samples
    u = lhs_unit(n, len(study.factors), study.seed)
    cases = []
    for i in range(n):
        choices = []
        for j, f in enumerate(study.factors):
            if f.kind == "range":
                x = f.lo + u[i, j] * (f.hi - f.lo)
                v = variables.get(f.name) if variables else None
                choices.append(int(round(x)) if v is not None and v.type == "Integer" else float(x))
            else:
                labels = f.labels
                choices.append(labels[min(int(math.floor(u[i, j] * len(labels))), len(labels) - 1)])
        cases.append(_make(study, i, choices))
    return cases


def generate(study, variables=None):
    """The study's cases; duplicates (an lhs drawing the same discrete values twice) are kept
    once, at their first position."""
    cases = grid(study) if study.design == "grid" else lhs(study, variables)
    seen, out = set(), []
    for c in cases:
        if c.id not in seen:
            seen.add(c.id)
            out.append(c)
    return out
