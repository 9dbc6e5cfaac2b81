#!/usr/bin/env python3
"""The crane drive system (OspSystemStructure.xml beside this file) run by libcosim through
libcosimpy, as the Open Simulation Platform runs it. Same options as run_fmpy (no
--algorithm: libcosim's fixed-step algorithm is Jacobi). libcosimpy ends the Python process
on an fmi2Error during initialization: call this in a subprocess when that matters.
"""

from . import cli, system


def main():
    cli.main(system.run_libcosim, __doc__)


if __name__ == "__main__":
    main()
