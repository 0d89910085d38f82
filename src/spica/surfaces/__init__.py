"""Organ geometry: Bezier patches, L-Studio files, generalized cylinders, built-in templates."""
