"""The Dask worker plugin that gives every worker the FMU once."""

from distributed import WorkerPlugin

from . import runner


class FMUPlugin(WorkerPlugin):
    """Carries the .fmu's bytes; on each worker (present and future) extracts them once into
    the worker's local directory and keeps the extraction for all the worker's cases."""

    def __init__(self, data, sha):
        self.data, self.sha = data, sha

    def setup(self, worker):
        runner.install(self.data, self.sha, worker.local_directory)
