"""A mesh target: a spike mesh that spica wrote gives the same fit target as its ear_frames.npz."""

from __future__ import annotations

import numpy as np
import pytest

from spica.commands import write_mesh
from spica.config import Config
from spica.fit.target import read_target
from spica.measure.profile import spike_mesh
from spica.outputs.npz import read_ear_frames, write_ear_frames
from spica.pipeline import grow_mature


def test_mesh_written_by_spica_gives_the_target_of_its_npz(tmp_path):
    run = grow_mature(Config(), quality="draft")
    npz = write_ear_frames(run, tmp_path / "ear_frames.npz")
    stored = read_ear_frames(npz)
    vertices, faces = spike_mesh(stored.vertices[-1], stored.faces, stored.vertex_organ, stored.organ_type,
                                 stored.present[-1])
    ply = tmp_path / "spike.ply"
    write_mesh(ply, vertices, faces)
    from_npz, from_mesh = read_target(npz), read_target(ply, spikelets=21)
    assert from_mesh.kind == from_npz.kind == "mesh" and from_mesh.spikelets == 21
    # the same measurement: an indexed mesh's vertices are taken as they are, as the npz's are (the
    # rachis internodes' coincident end rings included), so both paths slice the same points
    for name in ("length_mm", "max_section_mm2", "volume_mm3", "bin_max_mm2", "peak_pos"):
        assert getattr(from_mesh, name) == pytest.approx(getattr(from_npz, name), rel=1e-9), name
    np.testing.assert_allclose(from_mesh.bins, from_npz.bins, atol=1e-9)
    # the target is the spike that was grown (awns, peduncle and leaf left out by both paths)
    assert 0.5 * run.traits["spike_length_mm"][-1] < from_npz.length_mm < 1.5 * run.traits["spike_length_mm"][-1]
