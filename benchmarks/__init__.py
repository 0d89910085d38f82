"""Benchmarks: ``python -m benchmarks [NAME ...]`` runs every ``bench_*.py`` module (or the named ones)."""
