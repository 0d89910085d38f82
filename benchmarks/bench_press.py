"""The pressing stage's intersection question on the default ear: old path (face pairs) vs new.

At every frame :func:`spica.collisions.contact.press_contacts` asks, once per round (twice a frame on the
default ear: the frame as resolved, then after pressing), which pressing organ pairs intersect.
This benchmark grows the default ear (100 frames, normal quality, ``SPICA_BENCH_PRESS_FRAMES``
to change), records the arguments of those questions on every ``SPICA_BENCH_PRESS_EVERY``-th
frame (default 4), and answers each recorded question both ways, on one thread, in one run:

- ``old``: :func:`spica.ccd.intersecting_triangle_pairs` (every intersecting face pair, through
  the group-box sweep and the exact kernel), mapped to organ pairs and kept where the question asks
  (:func:`spica.collisions.contact.presses` of the press groups in a frame's first round; in later
  rounds also the pairs an organ pressed so far reaches, ``contact._reached``): what
  ``contact._intersecting_pressing`` computes;
- ``new``: :func:`spica.ccd.intersecting_groups` with ``allowed=`` the same (only the asked organ
  pairs examined, a proven separating plane or the first sure hit settles a pair).

Both must give identical organ pairs on every question (checked). ``ratio`` is old time / new time
over the same questions: how many times faster the new path answers the pressing stage's
question (above 1: faster). The per-run figures scale the recorded questions' times to all frames.

The same run also records every ``SPICA_BENCH_PRESS_EVERY``-th CCD step of the rigid resolution
(``CollisionDetector.group_collisions``, which reports pressing pairs that the resolution then
drops) and replays it with and without ``group_skip`` = the pressing pairs: ``ratio`` there is
time without / time with the skip, for the broad phase (``candidates``) and the whole
``group_collisions``; the answers with the skip must equal those without, less the skipped pairs.
"""

from __future__ import annotations

import os
import time

import numpy as np


def _old(vertices, faces, face_organ, allowed, parent):
    from spica.ccd import intersecting_triangle_pairs
    from spica.collisions.contact import presses

    pairs = intersecting_triangle_pairs(vertices, faces, face_organ, parent)
    if len(pairs) == 0:
        return np.zeros((0, 2), dtype=np.int64)
    organs = np.sort(face_organ[pairs], axis=1)
    asked = (allowed[organs[:, 0], organs[:, 1]] if allowed.ndim == 2 else
             presses(allowed, organs[:, 0], organs[:, 1]))
    organs = organs[asked]
    return np.unique(organs, axis=0) if len(organs) else np.zeros((0, 2), dtype=np.int64)


def _new(vertices, faces, face_organ, allowed, parent):
    from spica.ccd import intersecting_groups
    from spica.collisions.contact import ANVIL

    return intersecting_groups(vertices, faces, face_organ, parent, allowed=allowed, anvil=ANVIL)


def _record(frames: int, every: int):
    """Questions (vertices, faces, face_organ, allowed, parent, round) of every ``every``-th frame, and the CCD
    steps (detector, vertices_t0, vertices_t1, among) of the rigid resolution."""
    import spica.collisions.contact as contact
    import spica.pipeline.ear as pipeline
    from spica.collisions.contact import ANVIL

    questions = []
    state = {"frame": -1, "round": 0}
    press_contacts = pipeline.press_contacts

    def recording_press(vertices, faces, vertex_organ, groups, gap, **options):
        state["frame"] += 1
        state["round"] = 0
        if state["frame"] % every == 0 and not hasattr(contact, "_intersecting_pressing"):
            # the pressing stage no longer has its own function: its first question, rebuilt
            face_organ = vertex_organ[faces[:, 0]]
            chosen = (groups >= 0) | (groups == ANVIL)
            if options.get("present") is not None:
                chosen = chosen & options["present"]
            chosen = chosen[face_organ]
            parent = options.get("parent")
            parent = np.full(len(groups), -1, dtype=np.int64) if parent is None else parent
            questions.append((np.array(vertices, dtype=np.float64), faces[chosen], face_organ[chosen], groups,
                              np.asarray(parent, dtype=np.int64), 0))
        return press_contacts(vertices, faces, vertex_organ, groups, gap, **options)

    asked = getattr(contact, "_intersecting_pressing", None)
    from spica.ccd import CollisionDetector

    steps = []
    group_collisions = CollisionDetector.group_collisions
    counter = [0]

    def recording_step(detector, vertices_t0, vertices_t1, *, among=None):
        if counter[0] % every == 0:
            steps.append((detector, np.array(vertices_t0, dtype=np.float64), np.array(vertices_t1, dtype=np.float64),
                          None if among is None else np.array(among)))
        counter[0] += 1
        return group_collisions(detector, vertices_t0, vertices_t1, among=among)

    CollisionDetector.group_collisions = recording_step

    def recording_question(vertices, faces, face_organ, groups, parent, hints=None, directions=None, moved=None,
                           fixed=None):
        if state["frame"] % every == 0:  # what it asks: the press groups' labels, or the pairs pressing reached
            allowed = groups if moved is None or not moved.any() else contact._reached(groups, moved, fixed)
            questions.append((vertices.copy(), faces, face_organ, allowed, parent, state["round"]))
        state["round"] += 1
        return asked(vertices, faces, face_organ, groups, parent, hints, directions, moved, fixed)

    pipeline.press_contacts = recording_press
    if asked is not None:
        contact._intersecting_pressing = recording_question
    try:
        start = time.perf_counter()
        run = pipeline.grow(frames=frames)
        grown = time.perf_counter() - start
    finally:
        CollisionDetector.group_collisions = group_collisions
        pipeline.press_contacts = press_contacts
        if asked is not None:
            contact._intersecting_pressing = asked
    return questions, steps, run, grown


def _timed(function, questions):
    answers, seconds = [], []
    for vertices, faces, face_organ, allowed, parent, _ in questions:
        start = time.perf_counter()
        answers.append(function(vertices, faces, face_organ, allowed, parent))
        seconds.append(time.perf_counter() - start)
    return answers, np.array(seconds)


def main() -> None:
    import numba

    numba.set_num_threads(1)
    frames = int(os.environ.get("SPICA_BENCH_PRESS_FRAMES", "100"))
    every = int(os.environ.get("SPICA_BENCH_PRESS_EVERY", "4"))
    questions, steps, run, grown = _record(frames, every)
    _timed(_old, questions[:1])  # load the compiled kernels
    _timed(_new, questions[:1])
    old_answers, old_s = _timed(_old, questions)
    new_answers, new_s = _timed(_new, questions)
    assert all(np.array_equal(a, b) for a, b in zip(old_answers, new_answers)), "old and new paths differ"
    rounds = np.array([q[5] for q in questions])
    hits = np.array([len(a) for a in new_answers])
    n_pressed_frames = (frames + every - 1) // every
    print(f"default ear, {frames} frames, normal quality: grown in {grown:.1f} s "
          f"(collision stage {run.metadata['timings']['collisions']:.1f} s); "
          f"{len(questions)} pressing questions recorded on {n_pressed_frames} frames, "
          f"{len(questions[0][1])} faces, {len(questions[0][3])} organs")
    print(f"{'questions':24s} {'n':>4s} {'pairs/q':>8s} {'old ms/q':>9s} {'new ms/q':>9s} {'ratio':>7s}")
    for name, chosen in (("first round (resolved)", rounds == 0), ("later rounds (pressed)", rounds > 0),
                         ("all", rounds >= 0)):
        if not chosen.any():
            continue
        old_ms, new_ms = 1e3 * old_s[chosen].mean(), 1e3 * new_s[chosen].mean()
        print(f"{name:24s} {chosen.sum():4d} {hits[chosen].mean():8.1f} {old_ms:9.2f} {new_ms:9.2f} "
              f"{old_ms / new_ms:7.1f}")
    scale = frames / n_pressed_frames
    print(f"per run (scaled to {frames} frames): old {old_s.sum() * scale:.2f} s, new {new_s.sum() * scale:.2f} s, "
          f"ratio {old_s.sum() / new_s.sum():.1f} (old / new, one thread, identical answers)")
    _skip_steps(steps, run)


def _skip_steps(steps, run) -> None:
    from spica.ccd import CollisionDetector
    from spica.collisions.contact import press_groups, presses

    if not steps:
        return
    spikelets = np.array([e.get("spikelet", -1) for e in run.organ_extras], dtype=np.int64)
    labels = press_groups(run.organ_type, spikelets)
    k = len(labels)
    first, second = np.meshgrid(np.arange(k), np.arange(k), indexing="ij")
    skip = presses(labels, first.ravel(), second.ravel()).reshape(k, k)
    detector = steps[0][0]
    plain = CollisionDetector(detector.faces, detector.n_vertices, groups=detector.groups,
                              group_parent=detector._group_parent, min_distance=detector.min_distance)
    skipping = CollisionDetector(detector.faces, detector.n_vertices, groups=detector.groups,
                                 group_parent=detector._group_parent, min_distance=detector.min_distance,
                                 group_skip=skip)
    chosen = [(v0, v1, among) for d, v0, v1, among in steps if d is detector]

    def ask(det, method, v0, v1, among):  # the broad phase alone takes no ``among``
        return det.candidates(v0, v1) if method == "candidates" else det.group_collisions(v0, v1, among=among)

    for method in ("candidates", "group_collisions"):  # load the compiled kernels
        ask(plain, method, *chosen[0])
        ask(skipping, method, *chosen[0])
    times = {}
    for method in ("candidates", "group_collisions"):
        for name, det in (("plain", plain), ("skip", skipping)):
            start = time.perf_counter()
            answers = [ask(det, method, *step) for step in chosen]
            times[method, name] = (1e3 * (time.perf_counter() - start) / len(chosen), answers)
    for want, got in zip(times["group_collisions", "plain"][1], times["group_collisions", "skip"][1]):
        keep = ~skip[want.pairs[:, 0], want.pairs[:, 1]]
        assert np.array_equal(got.pairs, want.pairs[keep]) and np.array_equal(got.toi, want.toi[keep])
    n_vf = np.mean([len(c[0]) + len(c[1]) for c in times["candidates", "plain"][1]])
    n_skip = np.mean([len(c[0]) + len(c[1]) for c in times["candidates", "skip"][1]])
    print(f"rigid resolution: {len(chosen)} CCD steps recorded; candidates a step {n_vf:.0f} without the skip, "
          f"{n_skip:.0f} with the pressing pairs skipped")
    print(f"{'ms a step':24s} {'plain':>9s} {'skip':>9s} {'ratio':>7s}")
    for method in ("candidates", "group_collisions"):
        a, b = times[method, "plain"][0], times[method, "skip"][0]
        print(f"{method:24s} {a:9.2f} {b:9.2f} {a / b:7.1f}")
