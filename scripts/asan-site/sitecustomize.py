"""Imported at start-up by every Python process scripts/asan runs (it puts this folder on
PYTHONPATH): pytest, the fmpy command line, the libcosim runs of gantrycrane.cosim.drive, the Dask
workers. With the ASan runtime preloaded and ASAN_OPTIONS=...:leak_check_at_exit=0, runs
LeakSanitizer once at interpreter exit without ending the process: the report goes to
ASan's log_path, where scripts/asan keeps the leaks allocated by an FMU and fails on them
(the interpreter's own unfreed objects are the rest)."""

import atexit
import ctypes


def _leak_check():
    import gc

    gc.collect()
    try:
        check = ctypes.CDLL(None).__lsan_do_recoverable_leak_check
    except AttributeError:  # no ASan runtime in this process
        return
    check()


atexit.register(_leak_check)
