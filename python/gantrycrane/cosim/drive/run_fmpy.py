#!/usr/bin/env python3
"""The crane drive system (OspSystemStructure.xml beside this file) stepped by a plain fmpy
master, for users without the Open Simulation Platform.

    python -m gantrycrane.cosim.drive.run_fmpy [--shaper 0|1|2] [--step 0.01] [--stop 30]
                                     [--algorithm jacobi|gauss-seidel] [--fmu-dir DIR]
                                     [--set drives.trolley.forceMax=150 ...] [--csv out.csv]

Jacobi (the default) is what libcosim's fixed-step algorithm does: both FMUs step from t_k
with the inputs they were given at t_k, then every output is passed on. It reproduces
libcosim's result bit for bit (same time points: integer nanoseconds). Gauss-Seidel steps the
crane first and passes its outputs to the drives before they step.
"""

from . import cli, system
from .cli import parse_set  # noqa: F401 (the overrides' parser, also used by the tests)


def main():
    cli.main(system.run_fmpy, __doc__, algorithms=True)


if __name__ == "__main__":
    main()
