"""Bezier evaluation against geomdl on the same (u, v) points, and re-polygonization time."""

import time

import numpy as np

from spica.meshing.presets import mesh_surface_template
from spica.surfaces.bezier import BezierPatch, basis_matrix, evaluate_nets
from spica.surfaces.tables import table1_grain_hull
from spica.surfaces.templates import surface_template


def _best(function, repeats=5):
    best = np.inf
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        best = min(best, time.perf_counter() - start)
    return best


def main() -> None:
    from geomdl import BSpline

    hull = table1_grain_hull()
    uv = np.random.default_rng(0).random((10_000, 2))
    surfaces = []
    for net in hull:
        surface = BSpline.Surface()
        surface.degree_u, surface.degree_v = 3, 3
        surface.set_ctrlpts(net.reshape(-1, 3).tolist(), 4, 4)
        surface.knotvector_u = surface.knotvector_v = [0, 0, 0, 0, 1, 1, 1, 1]
        surfaces.append(surface)
    uv_list = uv.tolist()
    geomdl_time = _best(lambda: [s.evaluate_list(uv_list) for s in surfaces], repeats=1)
    patches = [BezierPatch(net) for net in hull]
    spica_time = _best(lambda: [p.evaluate(uv) for p in patches])
    reference = np.array(surfaces[0].evaluate_list(uv_list))
    assert np.allclose(patches[0].evaluate(uv), reference, atol=1e-9)
    points = 4 * len(uv)
    print(f"Table 1 hull, {points} points (4 patches x {len(uv)} (u, v)):")
    print(f"  geomdl 5.x evaluate_list   {geomdl_time * 1e3:9.2f} ms  {points / geomdl_time / 1e6:7.3f} Mpoints/s")
    print(f"  spica BezierPatch.evaluate {spica_time * 1e3:9.2f} ms  {points / spica_time / 1e6:7.3f} Mpoints/s")
    print(f"  ratio spica / geomdl throughput: {geomdl_time / spica_time:.0f}x")
    # the growth path: fixed weights, 100 frames of control nets at once
    weights = basis_matrix(uv[:500], (4, 4))
    frames = np.repeat(hull[None, 0], 100, axis=0) * np.linspace(0.5, 1, 100)[:, None, None, None]
    frame_time = _best(lambda: evaluate_nets(weights, frames))
    print(f"  fixed-weight evaluation, 100 frames x 500 vertices: {frame_time * 1e3:.2f} ms")

    print("re-polygonization, once per template:")
    for name in ("floret", "glume", "leaf"):
        local = surface_template(name).local_patches()
        for quality in ("draft", "normal", "fine"):
            seconds = _best(lambda: mesh_surface_template(local, name, quality), repeats=3)
            mesh = mesh_surface_template(local, name, quality)
            print(f"  {name:7s} {quality:7s} {mesh.n_faces:6d} triangles  {seconds * 1e3:8.1f} ms")
