"""CCD against IPC Toolkit (ipctk) on identical queries and frames, all in one run.

Narrow phase, per shared query set (``shared/ccd-queries``: the wang2021 handcrafted sets and
the belgrod2023 query sets), every query answered by every method:

- ``spica``: one :func:`spica.ccd.narrow_phase.query_points` call per set (numba threads as
  configured; sets of ``PARALLEL_MIN`` queries or more run on all threads, smaller ones on one),
  wall time, best of 3 after a warm-up;
- ``1 thr``: the same with ``numba.set_num_threads(1)``, CPU time of the calling thread
  (``time.thread_time``: on a shared machine it does not count the time other processes
  hold the core), best of 3;
- ``before``: the interval search alone (the narrow phase before the filter), one thread, CPU
  time, one call;
- ``additive``: ``ipctk.AdditiveCCD().point_triangle_ccd`` / ``edge_edge_ccd``, one Python call
  per query (binding overhead included), CPU time of the calling thread (the calls run on it),
  best of 3, interleaved with spica's repeats. ipctk 1.6.1's Python API has no call that answers many
  queries at once: the ``NarrowPhaseCCD`` methods take one query, and the batched
  ``Candidates.compute_collision_free_stepsize`` returns only the earliest time of the whole set.
  Per-query calls are therefore ipctk's fastest path to per-query answers; the batched call is
  timed separately below against spica's equivalent;
- ``TI``: ``ipctk.tight_inclusion.point_triangle_ccd`` / ``edge_edge_ccd`` per query
  (tolerance 1e-6) with ``max_iterations`` capped at 10**5 so that the run ends (uncapped, a
  few queries of erleben-cube-cliff-edges and unit-tests take seconds each; at the cap TI
  answers a conservative hit).

``ratio`` = spica one-thread throughput / additive throughput, both CPU time of one thread
(> 1: spica faster); ``wall`` = spica with all its threads / additive, both wall time.
``overall`` is total queries / total time over all sets. FP = false hits, FN = misses (ground truth of
the sets).

Earliest toi of each set ("batched"): spica's ``segments_earliest_toi`` over the set's queries
(chunks of 1024, each search stopped once it cannot beat its chunk's best) against ipctk's
``Candidates.compute_collision_free_stepsize`` with AdditiveCCD on a mesh made of the same
queries (4 vertices each). ipctk rescales its result (conservative rescaling 0.9), so the two
times differ by that factor; the ratio is ipctk time / spica time.

Whole step on the two shared Belgrod frame pairs (18k and 80k triangles, one mesh in
self-contact), broad and narrow phase separately:

- spica broad: ``CollisionDetector.candidates`` (hash grid); ipctk broad: ``Candidates.build``
  with ``HashGrid`` (same candidate set, checked);
- spica narrow: every candidate answered (``pairs_ccd``, what ``detect`` / ``find_collisions``
  return) and the earliest toi only (``CollisionDetector.earliest_toi``); ipctk narrow:
  ``Candidates.compute_collision_free_stepsize`` with AdditiveCCD (earliest only);
- whole: ``CollisionDetector.detect`` and ``earliest_toi`` against
  ``ipctk.compute_collision_free_stepsize(HashGrid, AdditiveCCD)``.

ipctk runs its own TBB threads; spica its numba threads. On a shared machine the figures are
noisy: every ratio compares two timings taken back to back in this one process.
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np

SHARED = Path(__file__).resolve().parents[2] / "shared"
TI_MAX_ITERATIONS = 10**5


def _query_sets():
    """[(name, QuerySet)] for every shared query set, and the Belgrod scenes."""
    from spica.ccd.datasets import belgrod_scenes, read_queries

    root = SHARED / "ccd-queries"
    sets = []
    for record in json.loads((root / "index.json").read_text()):
        if record["set"] == "wang2021-sample-queries":
            sets.append((record["name"].replace("/data_0_", " ").replace(".csv", "").replace("erleben-", ""),
                         read_queries(root / record["set"] / record["name"])))
    scenes = belgrod_scenes(root / "belgrod2023-sample-scalable")
    for scene in scenes:
        for kind in ("vf", "ee"):
            sets.append((f"belgrod {scene['name']} {kind}", scene[f"{kind}_queries"]))
    return sets, scenes


def _best(function, repeat, clock=time.perf_counter):
    best = np.inf
    for _ in range(repeat):
        start = clock()
        out = function()
        best = min(best, clock() - start)
    return best, out


def _per_query(function, points, clock=time.perf_counter, **keywords):
    arguments = [tuple(points[k, i] for k in range(8)) for i in range(points.shape[1])]
    start = clock()
    hits = np.array([function(*a, **keywords)[0] for a in arguments], dtype=bool)
    return clock() - start, hits


def _query_mesh(kind, points):
    """ipctk mesh and candidates for queries stacked (8, N, 3): 4 vertices per query."""
    import ipctk

    n = points.shape[1]
    v0 = np.asfortranarray(points[:4].transpose(1, 0, 2).reshape(4 * n, 3))
    v1 = np.asfortranarray(points[4:].transpose(1, 0, 2).reshape(4 * n, 3))
    base = 4 * np.arange(n)
    candidates = ipctk.Candidates()
    if kind == "vf":
        faces = np.stack([base + 1, base + 2, base + 3], axis=1).astype(np.int32)
        edges = ipctk.edges(faces)
        candidates.fv_candidates = [ipctk.FaceVertexCandidate(int(i), int(4 * i)) for i in range(n)]
    else:
        faces = np.zeros((0, 3), dtype=np.int32)
        edges = np.stack([np.stack([base, base + 1], 1), np.stack([base + 2, base + 3], 1)], 1).reshape(-1, 2)
        edges = edges.astype(np.int32)
        candidates.ee_candidates = [ipctk.EdgeEdgeCandidate(int(2 * i), int(2 * i + 1)) for i in range(n)]
    mesh = ipctk.CollisionMesh(v0, np.asfortranarray(edges), np.asfortranarray(faces))
    return mesh, candidates, v0, v1


def _narrow_phase(sets):
    import ipctk
    import numba

    from spica.ccd.narrow_phase import query_points, segments_earliest_toi

    for kind in ("vf", "ee"):  # load the compiled kernels
        query_points(kind, sets[0][1].points[:, :1])
    additive = ipctk.AdditiveCCD()
    threads = numba.get_num_threads()
    print(f"narrow phase, queries/s (spica: {threads} numba threads; ipctk per-query calls)")
    print(f"{'set':34s} {'n':>5s} {'pos':>4s} {'spica':>10s} {'1 thr':>10s} {'before':>10s} {'additive':>10s} "
          f"{'TI':>10s} {'ratio':>6s} {'wall':>6s}  FP spica/before/add/TI  FN")
    totals = np.zeros(6)
    cpu = time.thread_time
    for name, q in sets:
        n = q.truth.size
        f_add = additive.point_triangle_ccd if q.kind == "vf" else additive.edge_edge_ccd
        t_spica = t_one = t_add = t_add_wall = np.inf
        for _ in range(3):  # interleaved, so that both see the same load
            t, (toi, _) = _best(lambda: query_points(q.kind, q.points), 1)
            t_spica = min(t_spica, t)
            numba.set_num_threads(1)
            try:
                t_one = min(t_one, _best(lambda: query_points(q.kind, q.points), 1, cpu)[0])
            finally:
                numba.set_num_threads(threads)
            start = time.perf_counter()
            t, hit_add = _per_query(f_add, q.points, cpu)
            t_add_wall = min(t_add_wall, time.perf_counter() - start)
            t_add = min(t_add, t)
        numba.set_num_threads(1)
        try:
            t_before, (toi_before, _) = _best(lambda: query_points(q.kind, q.points, method="interval only"), 1,
                                              cpu)
        finally:
            numba.set_num_threads(threads)
        f_ti = (ipctk.tight_inclusion.point_triangle_ccd if q.kind == "vf"
                else ipctk.tight_inclusion.edge_edge_ccd)
        t_ti, hit_ti = _per_query(f_ti, q.points, cpu, tolerance=1e-6, max_iterations=TI_MAX_ITERATIONS)
        totals += [t_spica, t_one, t_before, t_add, t_ti, t_add_wall]
        hits = [np.isfinite(toi), np.isfinite(toi_before), hit_add, hit_ti]
        fp = "/".join(str(int((~q.truth & h).sum())) for h in hits)
        fn = "/".join(str(int((q.truth & ~h).sum())) for h in hits)
        print(f"{name:34s} {n:5d} {int(q.truth.sum()):4d} " + " ".join(
            f"{n / t:10,.0f}" for t in (t_spica, t_one, t_before, t_add, t_ti))
            + f" {t_add / t_one:6.2f} {t_add_wall / t_spica:6.2f}  {fp:>22s}  {fn}", flush=True)
    n_all = sum(q.truth.size for _, q in sets)
    print(f"{'overall':34s} {n_all:5d} {'':4s} " + " ".join(f"{n_all / t:10,.0f}" for t in totals[:5])
          + f" {totals[3] / totals[1]:6.2f} {totals[5] / totals[0]:6.2f}")

    print("earliest toi of each set (batched): spica segments_earliest_toi vs ipctk "
          "Candidates.compute_collision_free_stepsize (AdditiveCCD)")
    ipc_total = spica_total = 0.0
    for name, q in sets:
        n = q.truth.size
        vertices = np.ascontiguousarray(q.points.reshape(2, 4, n, 3).transpose(0, 2, 1, 3)).reshape(2, 4 * n, 3)
        rows = np.arange(4 * n, dtype=np.int64).reshape(n, 4)
        kinds = np.full(n, 0 if q.kind == "vf" else 1, dtype=np.int64)
        starts = np.r_[np.arange(0, n, 1024), n].astype(np.int64)
        t_spica, earliest = _best(lambda: segments_earliest_toi(vertices[0], vertices[1], rows, kinds, starts), 3)
        mesh, candidates, v0, v1 = _query_mesh(q.kind, q.points)
        t_ipc, step = _best(lambda: candidates.compute_collision_free_stepsize(mesh, v0, v1,
                                                                               narrow_phase_ccd=additive), 3)
        spica_total += t_spica
        ipc_total += t_ipc
        print(f"  {name:34s} spica {1e3 * t_spica:8.3f} ms (toi {earliest.min():.4g})  ipctk {1e3 * t_ipc:8.3f} ms "
              f"(step {step:.4g})  ratio {t_ipc / t_spica:6.2f}")
    print(f"  {'all sets':34s} spica {1e3 * spica_total:8.3f} ms  ipctk {1e3 * ipc_total:8.3f} ms  "
          f"ratio {ipc_total / spica_total:6.2f}")


def _whole_step(scenes):
    import ipctk

    from spica.ccd import CollisionDetector
    from spica.ccd.narrow_phase import pairs_ccd

    additive = ipctk.AdditiveCCD()
    print("whole step on the Belgrod frames (ms; best of 3; ratio = ipctk / spica)")
    for scene in scenes:
        v0, v1, faces = scene["vertices_t0"], scene["vertices_t1"], scene["faces"]
        detector = CollisionDetector(faces, len(v0))
        detector.detect(v0, v1)  # warm
        t_broad, (vf, ee) = _best(lambda: detector.candidates(v0, v1), 3)
        vf_rows = np.concatenate([vf[:, :1], faces[vf[:, 1]]], axis=1)
        ee_rows = np.concatenate([detector.edges[ee[:, 0]], detector.edges[ee[:, 1]]], axis=1)
        t_all, _ = _best(lambda: (pairs_ccd("vf", v0, v1, vf_rows), pairs_ccd("ee", v0, v1, ee_rows)), 3)
        t_detect, result = _best(lambda: detector.detect(v0, v1), 3)
        t_earliest, toi = _best(lambda: detector.earliest_toi(v0, v1), 3)

        faces32 = faces.astype(np.int32)
        mesh = ipctk.CollisionMesh(np.asfortranarray(v0), np.asfortranarray(ipctk.edges(faces32)),
                                   np.asfortranarray(faces32))
        f0, f1 = np.asfortranarray(v0), np.asfortranarray(v1)

        def build():
            candidates = ipctk.Candidates()
            candidates.build(mesh, f0, f1, broad_phase=ipctk.HashGrid())
            return candidates

        t_ipc_broad, candidates = _best(build, 3)
        t_ipc_narrow, step = _best(lambda: candidates.compute_collision_free_stepsize(
            mesh, f0, f1, narrow_phase_ccd=additive), 3)
        t_ipc_step, _ = _best(lambda: ipctk.compute_collision_free_stepsize(
            mesh, f0, f1, broad_phase=ipctk.HashGrid(), narrow_phase_ccd=additive), 3)
        same = (len(candidates.fv_candidates) == len(vf) and len(candidates.ee_candidates) == len(ee))
        print(f"  {scene['name']} ({len(v0)} vertices, {len(faces)} faces; {len(vf) + len(ee)} candidates, "
              f"same count as ipctk: {same}; contacts vf {len(result.vertex_face)} ee {len(result.edge_edge)}; "
              f"toi {toi:.4g}, ipctk step {step:.4g})")
        print(f"    broad   spica {1e3 * t_broad:9.1f}   ipctk HashGrid {1e3 * t_ipc_broad:9.1f}   "
              f"ratio {t_ipc_broad / t_broad:5.2f}")
        print(f"    narrow  spica all {1e3 * t_all:9.1f}, earliest {1e3 * (t_earliest - t_broad):9.1f} (earliest_toi "
              f"minus broad)   ipctk AdditiveCCD stepsize {1e3 * t_ipc_narrow:9.1f}   ratio (all) "
              f"{t_ipc_narrow / t_all:5.2f}")
        print(f"    whole   spica detect {1e3 * t_detect:9.1f}, earliest_toi {1e3 * t_earliest:9.1f}   "
              f"ipctk compute_collision_free_stepsize {1e3 * t_ipc_step:9.1f}   ratio (detect) "
              f"{t_ipc_step / t_detect:5.2f}, (earliest) {t_ipc_step / t_earliest:5.2f}", flush=True)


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


def _fixed_cost():
    """Cost of one call on a single query (the fixed part of every call)."""
    from spica.ccd import vertex_face_ccd
    from spica.ccd.narrow_phase import pairs_ccd

    zero, x, y = np.zeros(3), np.array([1.0, 0, 0]), np.array([0, 1.0, 0])
    p0, p1 = np.array([0.2, 0.2, 1.0]), np.array([0.2, 0.2, 2.0])
    vertices_t0, vertices_t1 = np.stack([p0, zero, x, y]), np.stack([p1, zero, x, y])
    rows = np.array([[0, 1, 2, 3]])
    for label, call in (("vertex_face_ccd", lambda: vertex_face_ccd(p0, zero, x, y, p1, zero, x, y)),
                        ("pairs_ccd", lambda: pairs_ccd("vf", vertices_t0, vertices_t1, rows))):
        call()
        seconds, _ = _best(lambda: [call() for _ in range(1000)], 3)
        print(f"fixed cost of a call ({label}, 1 query): {1e3 * seconds:.1f} us")


def main() -> None:
    import ipctk

    ipctk.set_logger_level(ipctk.LoggerLevel.off)  # its per-query warnings (toi 0 at contact)
    sets, scenes = _query_sets()
    _fixed_cost()
    _narrow_phase(sets)
    _whole_step(scenes)
    _check_speed()


if __name__ == "__main__":
    main()
