"""Key-pose interpolation of every organ of a default ear over 100 frames.

Organs: 20 spikelets x (4 florets + 4 awns + 2 glumes) + 20 rachis internodes + peduncle + leaf
= 222 organs. Each organ has its own clock (spikelet position, floret rank), so every organ is
interpolated at its own pose times; the pipeline batches all organs of one template into a
single call. Printed: preparation time, batched time, per-organ calls, and the linear
control-point blend (L-Studio's dynamic surfaces) as the cost floor.
"""

import time

import numpy as np

from spica.growth import builtin_key_poses
from spica.phenology import frame_schedule, organ_development


def _ear_organs(n_spikelets=20):
    types, position, rank = [], [], []
    for s in range(n_spikelets):
        x = s / (n_spikelets - 1)
        for r in range(1, 5):
            types += ["floret", "awn"]
            position += [x, x]
            rank += [r, r]
        types += ["glume", "glume"]
        position += [x, x]
        rank += [1, 1]
        types.append("rachis")
        position.append(x)
        rank.append(1)
    types += ["peduncle", "leaf"]
    position += [0.0, 0.0]
    rank += [1, 1]
    return np.array(types), np.array(position), np.array(rank)


def _best(function, repeats=3):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> None:
    n_frames = 100
    types, position, rank = _ear_organs()
    start = time.perf_counter()
    poses = {name: builtin_key_poses(name) for name in sorted(set(types))}
    prepare = time.perf_counter() - start
    state = organ_development(frame_schedule(n_frames), types, position, rank)
    groups = {name: np.flatnonzero(types == name) for name in poses}
    print(f"organs {len(types)}, frames {n_frames}, templates {len(poses)}; key poses prepared in {prepare * 1e3:.1f} ms")

    def batched():
        return {name: poses[name].at(state.pose_time[:, index].reshape(-1)) for name, index in groups.items()}

    def per_organ():
        for name, index in groups.items():
            for organ in index:
                poses[name].at(state.pose_time[:, organ])

    def linear_blend():
        for name, index in groups.items():
            key = poses[name]
            t = np.clip(state.pose_time[:, index].reshape(-1), key.key_times[0], key.key_times[-1])
            k = np.clip(np.searchsorted(key.key_times, t, side="right") - 1, 0, key.n_poses - 2)
            s = (t - key.key_times[k]) / (key.key_times[k + 1] - key.key_times[k])
            _ = (1 - s)[:, None, None, None, None] * key.nets[k] + s[:, None, None, None, None] * key.nets[k + 1]

    evaluations = len(types) * n_frames
    t_batched, t_per_organ, t_linear = _best(batched), _best(per_organ), _best(linear_blend)
    print(f"batched RMF interpolation : {t_batched * 1e3:8.1f} ms  ({t_batched / evaluations * 1e6:.2f} us per organ-frame)")
    print(f"one call per organ        : {t_per_organ * 1e3:8.1f} ms  ({t_per_organ / t_batched:.1f} x batched)")
    print(f"linear control-point blend: {t_linear * 1e3:8.1f} ms  (batched RMF = {t_batched / t_linear:.1f} x blend)")
