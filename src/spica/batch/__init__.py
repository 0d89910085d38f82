"""Many ears: ``spica batch`` runs a design of experiments on Dask (see :mod:`spica.batch.cluster`)."""
