"""Blender side of ``spica export --blend``: runs *inside* Blender's Python (bpy), stdlib only.

Usage: ``python blender_scene.py -- EAR.glb OUT.blend`` with a Python where ``import bpy`` works
(PyPI ``bpy`` 5.0, or ``blender --background --python blender_scene.py -- EAR.glb OUT.blend``).

It imports ``ear.glb`` with Blender's own glTF importer (shape keys, the growth action, and the
stage colours animated through KHR_animation_pointer), then does what the importer cannot: sets
the scene's frame range and frame rate to the run's (from the root node's extras), adds a camera
and a sun framing the mature ear, and saves the ``.blend``.
"""

import sys

import bpy
from mathutils import Vector


def _run_facts(root):
    frames = int(root.get("frames", 0))
    fps = float(root.get("frames_per_second", 24.0))
    return frames, fps


def build(glb_path: str, blend_path: str) -> None:
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=glb_path)
    scene = bpy.context.scene
    root = bpy.data.objects.get("ear")
    frames, fps = _run_facts(root) if root is not None else (0, 24.0)
    if frames < 1:  # no extras: fall back to the longest action
        frames = 1 + max((int(round(a.frame_range[1])) for a in bpy.data.actions), default=0)
    scene.frame_start = 0
    scene.frame_end = frames - 1
    scene.render.fps = max(1, int(round(fps)))
    scene.render.fps_base = scene.render.fps / fps
    scene.frame_set(frames - 1)
    # frame the mature ear: a camera in front of its bounding box, a sun from the upper front
    meshes = [o for o in scene.objects if o.type == "MESH"]
    corners = [o.matrix_world @ Vector(c) for o in meshes for c in o.bound_box]
    if corners:
        low = Vector((min(c.x for c in corners), min(c.y for c in corners), min(c.z for c in corners)))
        high = Vector((max(c.x for c in corners), max(c.y for c in corners), max(c.z for c in corners)))
        centre, size = (low + high) / 2, max((high - low).length, 1e-3)
        camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
        camera.data.clip_end = 100 * size
        camera.location = centre + Vector((size * 1.6, -size * 0.4, size * 0.2))
        camera.rotation_euler = (centre - camera.location).to_track_quat("-Z", "Y").to_euler()
        scene.collection.objects.link(camera)
        scene.camera = camera
        sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", type="SUN"))
        sun.rotation_euler = (0.8, 0.2, 0.6)
        scene.collection.objects.link(sun)
    scene.frame_set(0)
    bpy.ops.wm.save_as_mainfile(filepath=blend_path, compress=True)


if __name__ == "__main__":
    arguments = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else sys.argv[1:]
    if len(arguments) != 2:
        sys.stderr.write("usage: python blender_scene.py -- EAR.glb OUT.blend\n")
        raise SystemExit(2)
    build(*arguments)
