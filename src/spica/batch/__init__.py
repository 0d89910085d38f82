"""Many ears or plots: ``spica batch`` runs a design of experiments on Dask, on this machine or on a cluster.

- :mod:`spica.batch.design`  the runs: CSV rows or a TOML ``[sample]`` (sobol, lhs, grid).
- :mod:`spica.batch.runs`    checking a design before any run; the task a worker runs.
- :mod:`spica.batch.plots`   the same for a design that names a ``plot_config``: plot sweeps.
- :mod:`spica.batch.cluster` the Dask layer (shared with ``spica fit``): :func:`open_client`,
  :func:`map_completed`.
- :mod:`spica.batch.batch`   :func:`run_design`: resume, run, ``traits.parquet``,
  ``summary.csv``, ``batch.json``.
"""

__all__ = ["run_design", "read_design", "sample_design", "Design", "DesignRun", "BatchProgress",
           "open_client", "map_completed"]


def __getattr__(name):
    # dask and pyarrow load only when a batch is run
    if name in ("run_design", "BatchProgress"):
        from spica.batch import batch

        return getattr(batch, name)
    if name in ("read_design", "sample_design", "Design", "DesignRun"):
        from spica.batch import design

        return getattr(design, name)
    if name in ("open_client", "map_completed"):
        from spica.batch import cluster

        return getattr(cluster, name)
    raise AttributeError(f"module 'spica.batch' has no attribute {name!r}")
