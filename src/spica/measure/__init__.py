"""Measurements of a grown ear (pipeline stage 6): the trait table and the enclosed cross-section profile."""
