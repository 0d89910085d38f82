"""Stage 2, architecture: derive the ear's L-system and read its organ instances.

:func:`derive_ear` runs the model (the built-in default ear or the user's file) and returns an
:class:`EarArchitecture`: the turtle's organ instances plus the per-organ arrays that the later
stages share (type, attachment, the floret that carries an awn, rank in its spikelet, fertility).
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from spica.config import Config
from spica.errors import InputError, did_you_mean

__all__ = ["SURFACE_ORGANS", "CYLINDER_ORGANS", "EarArchitecture", "default_lsystem_path", "derive_ear"]

SURFACE_ORGANS = ("floret", "glume", "leaf")
CYLINDER_ORGANS = ("awn", "rachis", "peduncle")


def default_lsystem_path() -> Path:
    """The built-in default ear model (an L-system file shipped with the package)."""
    return Path(str(resources.files("spica.data.models").joinpath("default_ear.lsys")))


@dataclass(frozen=True, eq=False)
class EarArchitecture:
    """The organs of one ear, as the L-system drew them.

    Attributes
    ----------
    organs : tuple of OrganInstance, length k
    types : (k,) str
    parent : (k,) int64
        Index of the organ each one is attached to, -1 for none.
    carrier : (k,) int64
        For an awn, the floret it tips (the nearest floret among its ancestors); -1 otherwise.
    spikelets : (k,) int64
        Spikelet index (-1 for organs off the spike).
    position : (k,) float64
        Relative position of the organ's spikelet along the spike, 0 at the base, 1 at the top
        (0.5 off the spike).
    rank : (k,) int64
        Floret rank in its spikelet from 1 at the base (an awn takes its floret's).
    grain : (k,) bool
        Sets a grain (an awn takes its floret's).
    fertile : (k,) bool
        Flowers (an awn takes its floret's).
    lsystem_path : str
    lsystem_sha256 : str
    """

    organs: tuple
    types: NDArray[np.str_]
    parent: NDArray[np.int64]
    carrier: NDArray[np.int64]
    spikelets: NDArray[np.int64]
    position: NDArray[np.float64]
    rank: NDArray[np.int64]
    grain: NDArray[np.bool_]
    fertile: NDArray[np.bool_]
    lsystem_path: str
    lsystem_sha256: str

    @property
    def n_organs(self) -> int:
        return len(self.organs)

    @property
    def n_spikelets(self) -> int:
        return max(int(self.spikelets.max()) + 1, 1) if len(self.spikelets) else 0

    @property
    def names(self) -> NDArray[np.str_]:
        return np.array([f"{o.organ_type}.{o.organ_id}" for o in self.organs])

    @property
    def extras(self) -> tuple[dict, ...]:
        """Per-organ JSON-able attributes (glTF extras, the viewer's organ panel)."""
        return tuple({"organ_id": o.organ_id, "spikelet": o.spikelet, "floret": o.floret,
                      **{key: float(value) for key, value in sorted(o.attributes.items())}}
                     for o in self.organs)

    @property
    def counts(self) -> dict[str, int]:
        return {name: int(np.sum(self.types == name)) for name in SURFACE_ORGANS + CYLINDER_ORGANS
                if np.any(self.types == name)}


def derive_ear(config: Config, seed: int) -> EarArchitecture:
    """Derive the configured L-system with ``seed`` and read its organs.

    Raises
    ------
    InputError
        The file cannot be read, draws no organ, or draws organs of an unknown type.
    """
    from spica.lsystem import LSystem

    path = config.resolve_path(config["lsystem.file"]) if config["lsystem.file"] else default_lsystem_path()
    try:
        data = path.read_bytes()
    except OSError as error:
        raise InputError(f"cannot read L-system file ({error.strerror})", path=path, parameter="lsystem") from None
    model = LSystem.from_file(path, parameters=dict(config.lsystem_parameters))
    organs = tuple(model.architecture(seed=seed).organs)
    known = SURFACE_ORGANS + CYLINDER_ORGANS
    unknown = sorted({o.organ_type for o in organs} - set(known))
    if unknown:
        raise InputError(f"draws organs of unknown type {', '.join(repr(u) for u in unknown)}"
                         f"{did_you_mean(unknown[0], known)} (spica grows "
                         f"{', '.join('~' + t for t in SURFACE_ORGANS)} and "
                         f"{', '.join('@Gs_' + t for t in CYLINDER_ORGANS)})", path=path, parameter="lsystem")
    if not organs:
        raise InputError("the L-system draws no organ (expected ~floret, ~glume, ~leaf or "
                         "@Gs_awn / @Gs_rachis / @Gs_peduncle)", path=path, parameter="lsystem")
    k = len(organs)
    index_of = {o.organ_id: i for i, o in enumerate(organs)}
    types = np.array([o.organ_type for o in organs])
    spikelets = np.array([o.spikelet for o in organs], dtype=np.int64)
    n_spikelets = max(int(spikelets.max()) + 1, 1)
    position = np.where(spikelets >= 0, spikelets / max(n_spikelets - 1, 1), 0.5)
    parent = np.array([index_of.get(o.parent, -1) for o in organs], dtype=np.int64)
    carrier = np.full(k, -1, dtype=np.int64)
    for i in np.flatnonzero(types == "awn"):
        j = parent[i]
        while j >= 0 and types[j] != "floret":
            j = parent[j]
        carrier[i] = j
    own = np.where(carrier >= 0, carrier, np.arange(k))
    rank = np.array([int(o.attributes.get("rank", o.floret + 1 if o.floret >= 0 else 1)) for o in organs])
    grain = np.array([bool(o.attributes.get("grain", 1.0)) for o in organs])
    fertile = np.array([bool(o.attributes.get("fertile", 1.0)) for o in organs])
    return EarArchitecture(organs=organs, types=types, parent=parent, carrier=carrier, spikelets=spikelets,
                           position=position, rank=rank[own], grain=grain[own], fertile=fertile[own],
                           lsystem_path=str(path), lsystem_sha256=hashlib.sha256(data).hexdigest())
