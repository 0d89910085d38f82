"""CCD: narrow-phase throughput and misses against ipctk, whole-step time on the Belgrod frames, check speed.

Prints, in one run:
- narrow phase on the shared queries (wang2021 handcrafted + belgrod2023): queries a second,
  false negatives and false positives, for spica (vectorised) and ipctk's Tight Inclusion
  called once per query (tolerance 1e-6, as in the ccd-queries README);
- whole step (broad + narrow phase, earliest toi) on the belgrod frame pairs: spica's
  CollisionDetector against ``ipctk.compute_collision_free_stepsize`` with its HashGrid;
- ``spica check`` cost per frame on a synthetic ear of about 50k triangles.
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np

SHARED = Path(__file__).resolve().parents[2] / "shared"


def _query_sets():
    from spica.ccd.datasets import belgrod_scenes, read_queries

    root = SHARED / "ccd-queries"
    sets = []
    for record in json.loads((root / "index.json").read_text()):
        if record["set"] == "wang2021-sample-queries":
            sets.append(("wang2021", read_queries(root / record["set"] / record["name"])))
    scenes = belgrod_scenes(root / "belgrod2023-sample-scalable")
    for scene in scenes:
        for kind in ("vf", "ee"):
            sets.append(("belgrod2023", scene[f"{kind}_queries"]))
    return sets, scenes


def _counts(truth, hit):
    return int((truth & ~hit).sum()), int((~truth & hit).sum())


def _narrow_phase(sets):
    import ipctk

    from spica.ccd.narrow_phase import query_points

    query_points("vf", sets[0][1].points[:, :1])  # load the compiled kernel
    for group in ("wang2021", "belgrod2023"):
        chosen = [q for name, q in sets if name == group]
        n = sum(q.truth.size for q in chosen)
        positives = sum(int(q.truth.sum()) for q in chosen)
        start = time.perf_counter()
        results = [query_points(q.kind, q.points) for q in chosen]
        spica_time = time.perf_counter() - start
        fn = sum(_counts(q.truth, np.isfinite(r[0]))[0] for q, r in zip(chosen, results))
        fp = sum(_counts(q.truth, np.isfinite(r[0]))[1] for q, r in zip(chosen, results))
        evaluations = np.concatenate([r[1] for r in results])
        start = time.perf_counter()
        ipc_fn = ipc_fp = 0
        for q in chosen:
            function = (ipctk.tight_inclusion.point_triangle_ccd if q.kind == "vf"
                        else ipctk.tight_inclusion.edge_edge_ccd)
            hits = np.array([function(*(q.points[k, i] for k in range(8)), tolerance=1e-6)[0]
                             for i in range(q.truth.size)])
            a, b = _counts(q.truth, hits)
            ipc_fn += a
            ipc_fp += b
        ipc_time = time.perf_counter() - start
        print(f"narrow phase {group}: {n} queries ({positives} positive)")
        print(f"  spica   {n / spica_time:12,.0f} queries/s  FN {fn:4d}  FP {fp:4d}  "
              f"(mean {evaluations.mean():.1f} interval evaluations a query)")
        print(f"  ipctk TI{n / ipc_time:12,.0f} queries/s  FN {ipc_fn:4d}  FP {ipc_fp:4d}  (per-query calls)")
        print(f"  throughput ratio spica / ipctk: {ipc_time / spica_time:.1f}x")


def _whole_step(scenes):
    import ipctk

    from spica.ccd import CollisionDetector

    for scene in scenes:
        v0, v1, faces = scene["vertices_t0"], scene["vertices_t1"], scene["faces"]
        detector = CollisionDetector(faces, len(v0))
        start = time.perf_counter()
        result = detector.detect(v0, v1)
        first = time.perf_counter() - start
        start = time.perf_counter()
        result = detector.detect(v0, v1)
        warm = time.perf_counter() - start
        start = time.perf_counter()
        vf, ee = detector.candidates(v0, v1)
        broad = time.perf_counter() - start
        mesh = ipctk.CollisionMesh(np.asfortranarray(v0), np.asfortranarray(ipctk.edges(faces.astype(np.int32))),
                                   np.asfortranarray(faces.astype(np.int32)))
        start = time.perf_counter()
        candidates = ipctk.Candidates()
        candidates.build(mesh, np.asfortranarray(v0), np.asfortranarray(v1), broad_phase=ipctk.HashGrid())
        ipc_broad = time.perf_counter() - start
        start = time.perf_counter()
        step = ipctk.compute_collision_free_stepsize(mesh, np.asfortranarray(v0), np.asfortranarray(v1),
                                                      broad_phase=ipctk.HashGrid())
        ipc_step = time.perf_counter() - start
        truth_vf = int(scene["vf_truth"].sum())
        truth_ee = int(scene["ee_truth"].sum())
        print(f"whole step {scene['name']} ({len(v0)} vertices, {len(faces)} faces):")
        print(f"  spica   {warm:7.3f} s (first call {first:.3f} s; broad phase {broad:.3f} s, "
              f"{len(vf) + len(ee)} candidates), toi {result.toi:.6g}, contacts vf {len(result.vertex_face)} "
              f"(truth {truth_vf}), ee {len(result.edge_edge)} (truth {truth_ee})")
        print(f"  ipctk   {ipc_step:7.3f} s (compute_collision_free_stepsize, HashGrid; candidates alone "
              f"{ipc_broad:.3f} s, {len(candidates)}), step {step:.6g}")
        print(f"  time ratio ipctk / spica: {ipc_step / warm:.2f}x")


def _synthetic_ear(n_organs=100, rings=16, segments=16, n_frames=5, seed=0):
    """Ellipsoid organs along a spiral (about 480 triangles each), swelling over the frames."""
    rng = np.random.default_rng(seed)
    theta, phi = np.meshgrid(np.linspace(0, np.pi, rings), np.linspace(0, 2 * np.pi, segments, endpoint=False),
                             indexing="ij")
    unit = np.stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)], -1).reshape(-1, 3)
    index = np.arange(rings * segments).reshape(rings, segments)
    quads = np.stack([index[:-1], np.roll(index[:-1], -1, 1), np.roll(index[1:], -1, 1), index[1:]], -1).reshape(-1, 4)
    faces_one = np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]])
    faces_one = faces_one[np.ptp(faces_one, axis=1) > 0]
    centres = np.stack([2.2 * np.cos(np.arange(n_organs) * 2.4), 2.2 * np.sin(np.arange(n_organs) * 2.4),
                        np.arange(n_organs) * 0.9], -1)
    frames = []
    for t in range(n_frames):
        scale = np.array([1.0, 0.6, 1.8]) * (0.5 + 0.1 * t)
        frames.append(np.concatenate([c + unit * scale * (1 + 0.02 * rng.standard_normal(3)) for c in centres]))
    faces = np.concatenate([faces_one + i * len(unit) for i in range(n_organs)])
    organ = np.repeat(np.arange(n_organs), len(unit))
    return np.stack(frames).astype(np.float32), faces.astype(np.int32), organ.astype(np.int32)


def _check_speed():
    from spica.ccd.check import check_arrays

    vertices, faces, organ = _synthetic_ear()
    k = organ.max() + 1
    arguments = dict(vertices=vertices, faces=faces, vertex_organ=organ,
                     organ_name=np.array([f"floret.{i}" for i in range(k)]),
                     organ_parent=np.full(k, -1, np.int32), present=np.ones((len(vertices), k), bool))
    check_arrays(**{**arguments, "vertices": vertices[:1], "present": arguments["present"][:1]})
    start = time.perf_counter()
    report = check_arrays(**arguments)
    elapsed = time.perf_counter() - start
    print(f"check: {len(vertices)} frames of {len(faces)} triangles, {elapsed / len(vertices):.3f} s a frame "
          f"({100 * elapsed / len(vertices):.1f} s for 100 frames); "
          f"{sum(len(f.organ_pairs) for f in report.frames)} intersecting organ pairs found")


def main() -> None:
    sets, scenes = _query_sets()
    _narrow_phase(sets)
    _whole_step(scenes)
    _check_speed()


if __name__ == "__main__":
    main()
