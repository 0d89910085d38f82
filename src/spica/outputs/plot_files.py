"""The files of ``spica plot`` (docs/plots.md): ``plot.json``, ``plot_frames.npz``, ``plot_traits.parquet``,
``stages/<stage>.obj``, ``plot.glb``, ``plot.usdc`` (with ``usd-core``) and ``run.json``, written into a fresh folder
swapped into place whole (:func:`write_plot_outputs`).

- ``plot.json``: the stand's document (:func:`spica.canopy.stand.stand_json`) with, per culm, where its
  base stands (m), its final azimuth and lean and the turn that keeps it clear, the distinct ear it
  instances and that ear's seed, and its organs (``<culm>.<organ>``); per blade turned or dropped, so.
- ``plot_frames.npz``: the plot's geometry at every frame (:mod:`spica.outputs.plot_frames`), what
  ``spica render`` draws a plot from.
- ``plot_traits.parquet``: one row per culm and plot frame: the ``traits.csv`` columns of the frame of its
  ear it shows (``frame`` and ``thermal_time`` are the plot's, ``ear_frame`` the ear's), plant and culm.
- ``stages/<stage>.obj``: the whole plot at each stage, metres, +z up, one group per organ named
  ``<plant>.<culm>.<organ>`` (``p012.c1.floret.16000``), a material per colour (``.mtl``).
- ``plot.glb``: :func:`build_plot_glb`.
- ``plot.usdc``: :mod:`spica.outputs.plot_usd` (USD, instanceable prims, metres, +z up).

Half the stage meshes are written by a forked child (:class:`spica.beside.StepsInChild`) while this
process writes the others, ``plot.glb`` and ``plot.usdc``; the same bytes as in line (``SPICA_BESIDE=0``,
or where forking is unsafe, as in a Dask worker).
"""

from __future__ import annotations

import io
import json
import shutil
import time
from os import PathLike
from pathlib import Path

import numpy as np
import pygltflib as gltf

from spica._version import __version__
from spica.atomic import swap_folder, write_atomic
from spica.beside import StepsInChild, can_fork
from spica.errors import SpicaError
from spica.outputs.folders import output_folder, staging_folder
from spica.outputs.gltf import UP_TURN, _Blob, glb_container, keyframe_indices, vertex_normals
from spica.outputs.manifest import GENERATOR
from spica.outputs.obj import face_lines, float_lines
from spica.outputs.plot_frames import write_plot_frames
from spica.run import STAGES, TRAIT_COLUMNS, PlotRun, organ_runs, stage_frames_of

__all__ = ["plot_json", "plot_traits_table", "write_plot_stage", "build_plot_glb", "write_plot_outputs",
           "PLOT_FILES"]

PLOT_FILES = ("plot.json", "plot_frames.npz", "plot_traits.parquet", "stages", "plot.glb", "plot.usdc", "renders",
              "run.json")
_UNITS_LINE = "# units: metres; up axis: +Z (spica's plot frame: origin at the plot's centre on the ground)"


def _organ_names(run: PlotRun, culm: int) -> list[str]:
    ear = run.ears[run.culm_ear[culm]]
    mesh = run.culm_meshes[run.culm_shape[culm]]
    kept = run.organ_kept[culm, :mesh.n_organs]
    ear_names = [str(n) for n, t in zip(ear.organ_name, ear.organ_type) if t != "leaf" or run.leaf_kept[culm]]
    return ear_names + [str(n) for n, k in zip(mesh.organ_name, kept) if k]


def plot_json(run: PlotRun) -> bytes:
    """``plot.json``: the stand, the distinct ears, and every culm as placed (UTF-8, keys sorted)."""
    from spica.canopy.stand import stand_json

    document = json.loads(stand_json(run.stand))
    ears = run.metadata.get("distinct_ears", [])
    for c, entry in enumerate(document["culms"]):
        mesh = run.culm_meshes[run.culm_shape[c]]
        transform = run.culm_transform[c]
        axis = transform[:3, :3] @ np.array([0.0, 0.0, 1.0])
        blades = {"leaf.1 (flag)": {"turn": float(run.leaf_turn[c])} if run.leaf_kept[c] else {"dropped": True}}
        for j in np.flatnonzero(mesh.organ_type == "blade"):
            blade = {"turn": float(run.organ_turn[c, j])} if run.organ_kept[c, j] else {"dropped": True}
            if run.organ_kept[c, j] and run.organ_shed[c, j] < run.n_frames:
                blade["shed_at_frame"] = int(run.organ_shed[c, j])
            blades[str(mesh.organ_name[j])] = blade
        entry.update({
            "base": (transform[:2, 3] / 1000.0).tolist(),
            "placed_azimuth": float(np.degrees(np.arctan2(transform[1, 0], transform[0, 0])) % 360.0),
            "placed_lean": float(np.degrees(np.arccos(np.clip(axis[2], -1.0, 1.0)))),
            "turn": {"about_vertical": float(run.turn[c, 0]), "lean": float(run.turn[c, 1])},
            "ear": int(run.culm_ear[c]),
            "ear_seed": int(ears[run.culm_ear[c]]["seed"]) if ears else None,
            "culm_shape": int(run.culm_shape[c]),
            "blades": blades,
            "organs": [f"{entry['id']}.{name}" for name in _organ_names(run, c)] if run.culm_kept[c] else [],
            "crowded_out": not bool(run.culm_kept[c]),
        })
    document["distinct_ears"] = ears
    document["units"]["base"] = "m"
    document["frames"] = {"thermal_time": run.thermal_time.tolist(), "zadoks": run.zadoks.tolist(),
                          "stage_frames": stage_frames_of(run.zadoks)}
    # the count of exact tests depends on how far each of the placement's two processes ran ahead (timing): it is
    # in run.json, with the timings
    document["placement"] = {k: v for k, v in run.metadata.get("placement", {}).items() if k != "tests"}
    return (json.dumps(document, indent=1, sort_keys=True, allow_nan=False) + "\n").encode()


def plot_traits_table(run: PlotRun):
    """A :class:`pyarrow.Table`: one row per culm and plot frame (see the module notes)."""
    import pyarrow as pa

    F = run.n_frames
    kept = np.flatnonzero(run.culm_kept)
    culm = np.repeat(kept, F)
    frame = np.tile(np.arange(F), len(kept))
    ear_frame = run.ear_frame[frame, culm]
    columns: dict = {"plant": [run.plant_ids[p] for p in run.culm_plant[culm]],
                     "culm": [run.culm_ids[c] for c in culm]}
    for name in TRAIT_COLUMNS:
        values = []
        for c, e in zip(culm.tolist(), ear_frame.tolist()):
            values.append(run.ears[run.culm_ear[c]].traits[name][e])
        columns[name] = values
    columns["frame"] = frame.astype(np.int64)
    columns["thermal_time"] = run.thermal_time[frame]
    columns["ear_frame"] = ear_frame.astype(np.int64)
    columns["ear"] = run.culm_ear[culm].astype(np.int64)
    arrays = {}
    for name, values in columns.items():
        array = np.asarray(values)
        arrays[name] = pa.array(array.tolist() if array.dtype.kind in "OU" else array)
    return pa.table(arrays)


def _parquet_bytes(table) -> bytes:
    import pyarrow.parquet as pq

    sink = io.BytesIO()
    pq.write_table(table, sink, compression="zstd")
    return sink.getvalue()


def write_plot_stage(run: PlotRun, frame: int, path: Path, stage: str) -> Path:
    """The whole plot at ``frame`` as an OBJ in metres (+ ``.mtl``), one group per organ."""
    obj = [(f"# spica {__version__}: wheat plot at {stage}\n# frame {frame}, thermal time "
            f"{run.thermal_time[frame]:.3f} degree-days after the reference heading\n{_UNITS_LINE}\n"
            f"mtllib {path.stem}.mtl\n").encode()]
    materials: dict[str, str] = {}
    written = 0
    for culm in range(run.n_culms):
        prefix = run.culm_ids[culm]
        points, faces, face_organ = run.culm_geometry(culm, frame, with_organs=True)
        if not len(faces):
            continue
        names, colours = run.culm_organs(culm, frame)
        # the vertices of the organs shown, in organ order (each organ's vertices are its own, and contiguous)
        used, local = np.unique(faces, return_inverse=True)
        local = local.reshape(-1, 3)
        metres = (points[used] * 0.001).astype(np.float32)
        normals = vertex_normals(points[used].astype(np.float32), local)
        vertex_text, vertex_ends = float_lines("v", metres, 6)
        normal_text, normal_ends = float_lines("vn", np.asarray(normals, dtype=np.float32), 5)
        face_text, face_ends = face_lines(local + written + 1)
        for organ, rows in organ_runs(face_organ):
            first, last = int(local[rows].min()), int(local[rows].max()) + 1
            key = "%.4f %.4f %.4f" % tuple(np.clip(colours[organ], 0.0, 1.0).tolist())
            material = materials.setdefault(key, f"colour.{len(materials)}")
            group = f"{prefix}.{names[organ]}"
            obj += [f"o {group}\ng {group}\nusemtl {material}\n".encode(),
                    vertex_text[vertex_ends[first]:vertex_ends[last]].tobytes(),
                    normal_text[normal_ends[first]:normal_ends[last]].tobytes(),
                    face_text[face_ends[rows.start]:face_ends[rows.stop]].tobytes()]
        written += len(used)
    mtl = [f"# spica {__version__}: materials of {path.name} (Kd in linear RGB)\n"]
    for colour, material in materials.items():
        mtl.append(f"\nnewmtl {material}\nKa 0.0000 0.0000 0.0000\nKd {colour}\nKs 0.0400 0.0400 0.0400\nNs 20\nd 1\n"
                   "illum 2\n")
    write_atomic(path, b"".join(obj))
    write_atomic(path.with_suffix(".mtl"), "".join(mtl).encode())
    return path


class _Buffer:
    """The GLB's binary chunk (the ear writer's ``_Blob``, one view per array) and its accessors."""

    def __init__(self) -> None:
        self.blob = _Blob()
        self.accessors: list = []

    def add(self, array: np.ndarray, kind: str, component: int, *, target=None, bounds: bool = False) -> int:
        view = self.blob.view(np.asarray(array), target=target)
        count = len(array)
        accessor = gltf.Accessor(bufferView=view, componentType=component, count=count, type=kind)
        if bounds:
            values = np.asarray(array, dtype=np.float64).reshape(count, -1)
            accessor.min = [float(x) for x in values.min(axis=0)]
            accessor.max = [float(x) for x in values.max(axis=0)]
        self.accessors.append(accessor)
        return len(self.accessors) - 1


def _mesh(buffer: _Buffer, name: str, positions: np.ndarray, faces: np.ndarray, colours: np.ndarray,
          targets: list[tuple[np.ndarray, np.ndarray]], material: int, organs: list[str],
          vertex_organ: np.ndarray) -> gltf.Mesh:
    """A mesh of one primitive: float positions and vertex colours, morph targets of both.

    Its organs: the primitive's ``extras.organs`` names them (``floret.16000``) and the application attribute ``_ORGAN``
    (float, one per vertex) gives each vertex's index in that list, so a viewer names the organ a ray hits.
    """
    attributes = gltf.Attributes(POSITION=buffer.add(positions.astype(np.float32), "VEC3", gltf.FLOAT,
                                                     target=gltf.ARRAY_BUFFER, bounds=True),
                                 COLOR_0=buffer.add(colours.astype(np.float32), "VEC3", gltf.FLOAT,
                                                    target=gltf.ARRAY_BUFFER))
    attributes._ORGAN = buffer.add(np.asarray(vertex_organ, dtype=np.float32), "SCALAR", gltf.FLOAT,
                                   target=gltf.ARRAY_BUFFER)
    indices = buffer.add(faces.astype(np.uint32).reshape(-1), "SCALAR", gltf.UNSIGNED_INT,
                         target=gltf.ELEMENT_ARRAY_BUFFER)
    morphs = [{"POSITION": buffer.add(d.astype(np.float32), "VEC3", gltf.FLOAT, target=gltf.ARRAY_BUFFER, bounds=True),
               "COLOR_0": buffer.add(c.astype(np.float32), "VEC3", gltf.FLOAT, target=gltf.ARRAY_BUFFER)}
              for d, c in targets]
    primitive = gltf.Primitive(attributes=attributes, indices=indices, material=material,
                               targets=[gltf.Attributes(**m) for m in morphs] or None,
                               extras={"organs": list(organs)})
    return gltf.Mesh(name=name, primitives=[primitive], weights=[0.0] * len(targets) or None)


def _matrix(transform: np.ndarray) -> list[float] | None:
    """glTF's column-major matrix; None for the identity (the default, left out)."""
    transform = np.asarray(transform, dtype=np.float64)
    if np.array_equal(transform, np.eye(4)):
        return None
    return [float(x) for x in transform.T.reshape(-1)]


def _frame_time(keys, frame: int, frames_per_second: float) -> float:
    """The time (s) of a plot frame on the animation's timeline: keyframe i (of plot frame ``keys[i]``) plays at
    i / fps, and a frame between two keyframes at its share of the way between their times, as the morph weights
    blend the two."""
    keys = np.asarray(keys)
    i = min(int(np.searchsorted(keys, frame, side="right")) - 1, len(keys) - 2)
    return float(i + (frame - keys[i]) / (keys[i + 1] - keys[i])) / frames_per_second


def build_plot_glb(run: PlotRun, *, n_keyframes: int = 11, frames_per_second: float = 24.0) -> bytes:
    """The bytes of ``plot.glb``: glTF in metres, +Y up, one mesh per distinct organ shape instanced by nodes.

    Meshes: each distinct ear (all its organs but its flag leaf, which is a mesh of its own, so that a culm
    can turn it; the base its heading frame, one morph target per further
    keyframe of its run: the frame minus the base, positions and colours, an organ not yet present
    collapsed onto its first vertex), each distinct culm shape's stem (internodes and sheaths; one colour
    target per rank and key pose after the green one) and each of its blades (one target per key pose after
    the green one: that pose and colour minus the green; at any keyframe the weights of the two poses either
    side of its green fraction, :meth:`spica.run.CulmMesh.pose_weights`).
    Nodes: the root ``plot`` turns spica's +z to +Y and scales millimetres to metres; one node per culm
    (``p012.c1``, its matrix the culm's place, azimuth, lean and turn) holds its ear (mounted on its flag
    collar), its flag leaf, its stem and its kept blades (each turned about its ligule). Animation: at each plot
    keyframe, every instance's weights show the frame of its ear it shows then (blended between the
    ear's two nearest keyframes) and its organs' green fractions. The same run gives the same bytes.
    """
    buffer = _Buffer()
    materials = [gltf.Material(name="vertex colour", doubleSided=True,
                               pbrMetallicRoughness=gltf.PbrMetallicRoughness(baseColorFactor=[1, 1, 1, 1],
                                                                            metallicFactor=0.0, roughnessFactor=0.7))]
    meshes: list = []
    ear_mesh, ear_keys = [], []
    for d, ear in enumerate(run.ears):
        keys = keyframe_indices(ear.n_frames, n_keyframes, stage_frames_of(ear.zadoks).values())
        frames = []
        for key in keys:
            points = ear.vertices[key].astype(np.float64).copy()
            absent = ~ear.present[key][ear.vertex_organ]
            if absent.any():
                first = np.full(ear.n_organs, -1)
                first[ear.vertex_organ[::-1]] = np.arange(len(ear.vertex_organ))[::-1]
                points[absent] = points[first[ear.vertex_organ[absent]]]
            frames.append((points, ear.organ_colour[key][ear.vertex_organ].astype(np.float64)))
        ear_keys.append(np.asarray(keys))
        is_leaf = ear.organ_type == "leaf"
        parts = {}
        for part, organs in (("ear", np.flatnonzero(~is_leaf)), ("leaf", np.flatnonzero(is_leaf))):
            used = np.flatnonzero(np.isin(ear.vertex_organ, organs))
            if not len(used):
                continue
            remap = np.full(len(ear.vertex_organ), -1)
            remap[used] = np.arange(len(used))
            faces = remap[ear.faces[np.isin(ear.vertex_organ[ear.faces[:, 0]], organs)]]
            base_points, base_colours = frames[0][0][used], frames[0][1][used]
            targets = [(p[used] - base_points, c[used] - base_colours) for p, c in frames[1:]]
            parts[part] = len(meshes)
            meshes.append(_mesh(buffer, f"{part}.{d}", base_points, faces, base_colours, targets, 0,
                                [str(n) for n in ear.organ_name[organs]],
                                np.searchsorted(organs, ear.vertex_organ[used])))
        ear_mesh.append(parts)
    stem_mesh, blade_mesh = [], []
    for s, mesh in enumerate(run.culm_meshes):
        is_blade = mesh.organ_type == "blade"
        face_organ = mesh.vertex_organ[mesh.faces[:, 0]]
        stem_organs = np.flatnonzero(~is_blade)
        used = np.flatnonzero(np.isin(mesh.vertex_organ, stem_organs))
        remap = np.full(len(mesh.vertex_organ), -1)
        remap[used] = np.arange(len(used))
        organ = mesh.vertex_organ[used]
        n_ranks = run.green.shape[2]
        n_poses = len(mesh.pose_green)
        # one colour target per rank and further key pose (the stems keep their shape)
        targets = [(np.zeros((len(used), 3)), np.where((mesh.organ_rank[organ] == r)[:, None],
                                                       mesh.pose_colour[p][organ] - mesh.green_colour[organ], 0.0))
                   for r in range(n_ranks) for p in range(1, n_poses)]
        stem_mesh.append(len(meshes))
        stem_faces = remap[mesh.faces[np.isin(face_organ, stem_organs)]]
        meshes.append(_mesh(buffer, f"culm.{s}.stem", mesh.green_vertices[used], stem_faces,
                            mesh.green_colour[organ], targets, 0, [str(n) for n in mesh.organ_name[stem_organs]],
                            np.searchsorted(stem_organs, organ)))
        blades = {}
        for j in np.flatnonzero(is_blade):
            used = np.flatnonzero(mesh.vertex_organ == j)
            remap = np.full(len(mesh.vertex_organ), -1)
            remap[used] = np.arange(len(used))
            colour = np.tile(mesh.green_colour[j], (len(used), 1))
            blades[int(j)] = len(meshes)
            targets = [(mesh.pose_vertices[p][used].astype(np.float64) - mesh.green_vertices[used],
                        np.tile(mesh.pose_colour[p][j] - mesh.green_colour[j], (len(used), 1)))
                       for p in range(1, len(mesh.pose_green))]
            meshes.append(_mesh(buffer, f"culm.{s}.{mesh.organ_name[j]}", mesh.green_vertices[used],
                                remap[mesh.faces[face_organ == j]], colour, targets, 0,
                                [str(mesh.organ_name[j])], np.zeros(len(used))))
        blade_mesh.append(blades)

    plot_keys = keyframe_indices(run.n_frames, n_keyframes, stage_frames_of(run.zadoks).values())
    times = buffer.add((np.arange(len(plot_keys)) / frames_per_second).astype(np.float32), "SCALAR", gltf.FLOAT,
                       bounds=True)
    nodes = [gltf.Node(name="plot", rotation=list(UP_TURN), scale=[0.001] * 3, children=[],
                       extras={"units": "mm below this node; the scene in metres, +Y up",
                               "frames": [int(k) for k in plot_keys],
                               "thermal_time": [float(run.thermal_time[k]) for k in plot_keys]})]
    samplers, channels = [], []

    def animate(node: int, weights: np.ndarray) -> None:
        if weights.shape[1] == 0 or not np.any(weights):
            return
        output = buffer.add(weights.astype(np.float32).reshape(-1), "SCALAR", gltf.FLOAT)
        samplers.append(gltf.AnimationSampler(input=times, output=output, interpolation="LINEAR"))
        channels.append(gltf.AnimationChannel(sampler=len(samplers) - 1,
                                              target=gltf.AnimationChannelTarget(node=node, path="weights")))

    for c in np.flatnonzero(run.culm_kept).tolist():
        d, s = int(run.culm_ear[c]), int(run.culm_shape[c])
        culm_node = len(nodes)
        nodes[0].children.append(culm_node)
        nodes.append(gltf.Node(name=run.culm_ids[c], matrix=_matrix(run.culm_transform[c]), children=[],
                               extras={"plant": run.plant_ids[run.culm_plant[c]], "culm": run.culm_ids[c], "ear": d}))
        # the ear: its frame at each keyframe as a blend of its two nearest keyframes
        keys = ear_keys[d]
        shown = run.ear_frame[plot_keys, c].astype(np.float64)
        position = np.interp(shown, keys, np.arange(len(keys)))
        weights = np.zeros((len(plot_keys), len(keys) - 1))
        for row, p in enumerate(position):
            low = int(np.floor(p))
            fraction = p - low
            if low >= 1:
                weights[row, low - 1] = 1.0 - fraction
            if fraction > 0:
                weights[row, low] = fraction
        for part, mesh_index in ear_mesh[d].items():
            if part == "leaf" and not run.leaf_kept[c]:
                continue
            mount = run.ear_mount[c] if part == "ear" else run.leaf_pivot_transform(c) @ run.ear_mount[c]
            nodes[culm_node].children.append(len(nodes))
            nodes.append(gltf.Node(name=f"{run.culm_ids[c]}.{'ear' if part == 'ear' else 'leaf.1'}", mesh=mesh_index,
                                   matrix=_matrix(mount)))
            animate(len(nodes) - 1, weights)
        mesh = run.culm_meshes[s]
        # (T, R, P - 1): the weights of the further key poses of each rank's organs at each keyframe
        poses = mesh.pose_weights(run.green[plot_keys, c].astype(np.float64))[..., 1:]
        nodes[culm_node].children.append(len(nodes))
        nodes.append(gltf.Node(name=f"{run.culm_ids[c]}.stem", mesh=stem_mesh[s]))
        animate(len(nodes) - 1, poses.reshape(len(plot_keys), -1))
        for j, mesh_index in blade_mesh[s].items():
            if not run.organ_kept[c, j]:
                continue
            pivot = mesh.organ_pivot[j]
            angle = np.radians(run.organ_turn[c, j])
            turn = np.eye(4)
            turn[:2, :2] = [[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]]
            turn[:3, 3] = pivot - turn[:3, :3] @ pivot
            nodes[culm_node].children.append(len(nodes))
            name = f"{run.culm_ids[c]}.{mesh.organ_name[j]}"
            shed = int(run.organ_shed[c, j])
            if shed < run.n_frames:  # an animated node takes its turn as TRS, and is scaled to nothing once shed
                nodes.append(gltf.Node(name=name, mesh=mesh_index, translation=[float(x) for x in turn[:3, 3]],
                                       rotation=[0.0, 0.0, float(np.sin(angle / 2)), float(np.cos(angle / 2))],
                                       extras={"shed_at_frame": shed}))
                # whole until the shed frame's own time on the keyframes' timeline, nothing from then on
                gone = np.array([0.0, _frame_time(plot_keys, shed, frames_per_second)], dtype=np.float32)
                scale = np.array([[1.0] * 3, [0.0] * 3], dtype=np.float32)
                samplers.append(gltf.AnimationSampler(input=buffer.add(gone, "SCALAR", gltf.FLOAT, bounds=True),
                                                      output=buffer.add(scale, "VEC3", gltf.FLOAT),
                                                      interpolation="STEP"))
                channels.append(gltf.AnimationChannel(sampler=len(samplers) - 1, target=gltf.AnimationChannelTarget(
                    node=len(nodes) - 1, path="scale")))
            else:
                nodes.append(gltf.Node(name=name, mesh=mesh_index, matrix=_matrix(turn)))
            animate(len(nodes) - 1, poses[:, int(mesh.organ_rank[j])])
    document = gltf.GLTF2(asset=gltf.Asset(version="2.0", generator=f"spica {__version__}"), scene=0,
                          scenes=[gltf.Scene(name="plot", nodes=[0])], nodes=nodes, meshes=meshes, materials=materials,
                          accessors=buffer.accessors, bufferViews=buffer.blob.views,
                          animations=[gltf.Animation(name="growth", channels=channels, samplers=samplers)]
                          if channels else [])
    binary = buffer.blob.bytes()
    document.buffers = [gltf.Buffer(byteLength=len(binary))]
    return glb_container(document, binary)


def write_plot_outputs(run: PlotRun, out_dir: str | PathLike, *, render: bool = True,
                       usd: bool | None = None) -> tuple[Path, tuple[str, ...]]:
    """Write every plot file into a fresh folder and swap it into place (``out_dir``); returns it and the files.

    ``usd``: write ``plot.usdc``; None (the default) writes it when ``usd-core`` is installed, True
    without it raises :class:`~spica.errors.MissingDependencyError` before anything is written.
    """
    from spica.outputs.usd import pxr_modules, usd_available

    if usd is None:
        usd = usd_available()
    elif usd:
        pxr_modules()
    target = output_folder(out_dir)
    temporary = staging_folder(target)
    timings: dict[str, float] = {}
    files: list[str] = []
    step = "plot.json"
    beside = StepsInChild([], temporary)  # no child until the stage meshes
    try:
        def timed(name, write):
            nonlocal step
            step = name
            start = time.perf_counter()
            write()
            timings[name] = time.perf_counter() - start
            files.append(name)

        timed("plot.json", lambda: write_atomic(temporary / "plot.json", plot_json(run)))
        timed("plot_frames.npz", lambda: write_plot_frames(run, temporary / "plot_frames.npz"))
        timed("plot_traits.parquet", lambda: write_atomic(temporary / "plot_traits.parquet",
                                                         _parquet_bytes(plot_traits_table(run))))

        # the stage meshes, half of them written by a forked child while this process writes the rest
        (temporary / "stages").mkdir()
        meshes = [(f"stages/{stage}.obj", lambda folder, stage=stage, frame=frame:
                   write_plot_stage(run, frame, folder / "stages" / f"{stage}.obj", stage))
                  for stage, frame in stage_frames_of(run.zadoks).items()]
        if can_fork() and len(meshes) > 1:
            beside = StepsInChild(meshes[:(len(meshes) + 1) // 2], temporary)
            meshes = meshes[(len(meshes) + 1) // 2:]
        timed("stages", lambda: [write(temporary) for _, write in meshes])
        timed("plot.glb", lambda: write_atomic(temporary / "plot.glb", build_plot_glb(run)))
        if usd:
            from spica.outputs.plot_usd import write_plot_usd

            timed("plot.usdc", lambda: write_plot_usd(run, temporary / "plot.usdc"))
        if render:
            from spica.outputs.plot_renders import render_plot

            timed("renders", lambda: render_plot(run, temporary / "renders"))
        if beside.names:
            step = " and ".join(beside.names)
            timings["stages beside"] = sum(beside.wait().values())
        step = "run.json"
        manifest = {"generator": GENERATOR, "kind": "plot", "version": __version__,
                    "seed": run.metadata.get("seed"), "frames": run.n_frames,
                    "counts": run.metadata.get("counts", {}), "placement": run.metadata.get("placement", {}),
                    "cluster": run.metadata.get("cluster", {}), "config": run.metadata.get("config", {}),
                    "stages": list(STAGES), "files": files + ["run.json"],
                    "timings": {"run": dict(run.metadata.get("timings", {})), "writing": timings}}
        if "batch" in run.metadata:  # a run of spica batch: the record that tells a later batch it is done
            manifest["batch"] = run.metadata["batch"]
        text = json.dumps(manifest, indent=1, sort_keys=True, default=str) + "\n"
        write_atomic(temporary / "run.json", text.encode())
        swap_folder(temporary, target)
    except OSError as error:
        beside.stop()  # before the folder goes: the child writes into it
        shutil.rmtree(temporary, ignore_errors=True)
        raise SpicaError(f"writing {step} for {target} failed: {error}; "
                         f"the output folder is unchanged") from error
    except BaseException:
        beside.stop()
        shutil.rmtree(temporary, ignore_errors=True)
        raise
    return target, tuple(files + ["run.json"])
