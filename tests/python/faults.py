"""Fault injection for the tests of the sweep driver's retries (test_sweep.py): a test helper,
not part of the package."""

from gantrycrane.sweep import runner


class InjectedFault(RuntimeError):
    pass


def flaky(spec, case_id, params, attempt=0, fail=None):
    """runner.run_case, except that the case `case_id` raises on its first `fail[case_id]`
    attempts (a transient error: the same case succeeds on a later attempt). Stateless, so it
    behaves the same in any worker process."""
    if attempt < (fail or {}).get(case_id, 0):
        raise InjectedFault(f"injected transient fault (attempt {attempt + 1})")
    return runner.run_case(spec, case_id, params, attempt)
