"""Render docs/images/spikelet-masks.png: a close-up of the default ear at anthesis with its spikelet masks.

    PYTHONPATH=src python docs/images/make_spikelet_masks.py [--frames 20] [--out docs/images/spikelet-masks.png]

The ear is grown as ``spica grow`` grows it (seed 0, draft quality) and drawn by ``spica render
--camera closeup --labels``; the picture is its ``rgb.png`` beside the same image with every
spikelet's instance mask (``spikelet.png``) tinted in its own colour and outlined, as a lab
spikelet-counting image would be labelled by hand.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from PIL import Image
from scipy import ndimage

ROOT = Path(__file__).resolve().parents[2]


def overlay(rgb: np.ndarray, ids: np.ndarray, seed: int = 0) -> np.ndarray:
    """(h, w, 3) uint8: ``rgb`` with each nonzero id of ``ids`` (h, w) tinted half-way to its own colour and
    its border drawn in that colour."""
    rng = np.random.default_rng(seed)
    out = rgb.astype(np.float64)
    for value in np.unique(ids[ids > 0]).tolist():
        mask = ids == value
        colour = rng.uniform(60, 255, 3)
        out[mask] = 0.5 * out[mask] + 0.5 * colour
        border = mask & ~ndimage.binary_erosion(mask)
        out[border] = colour
    return np.clip(out, 0, 255).astype(np.uint8)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=20)
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "images" / "spikelet-masks.png")
    options = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        ear, images = Path(folder) / "ear", Path(folder) / "images"
        spica = [sys.executable, "-m", "spica"]
        subprocess.run(spica + ["grow", "--frames", str(options.frames), "--quality", "draft", "--no-render",
                                "--out", str(ear)], check=True)
        stage_frames = json.loads((ear / "run.json").read_text())["stage_frames"]
        frame = int(stage_frames["anthesis"])
        subprocess.run(spica + ["render", str(ear), "--out", str(images), "--camera", "closeup", "--labels",
                                "--frame", str(frame), "--size", "512x768"], check=True)
        shot = images / f"frame_{frame:03d}"
        rgb = np.asarray(Image.open(shot / "rgb.png").convert("RGB"))
        ids = np.asarray(Image.open(shot / "spikelet.png"))
    Image.fromarray(np.concatenate([rgb, overlay(rgb, ids)], axis=1)).save(options.out, optimize=True)
    print(f"wrote {options.out} (frame {frame}, {len(np.unique(ids[ids > 0]))} spikelets)")


if __name__ == "__main__":
    main()
