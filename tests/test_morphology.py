"""The ear's shape against the micro-CT spikes (issue 9): measured as the scanners measured them.

The default ear (the session's `spica grow` output), ``examples/lax.toml`` and ``examples/dense.toml`` are grown
whole (100 frames, collisions on) and measured with ``spica profile``'s definition; the CT table is the
independent yardstick. The figures docs/guide/varieties.md prints of these ears are asserted as printed, from
:data:`FIGURE_TABLE`.
"""

import csv
import json
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from spica.ccd.check import check_arrays
from spica.config import Config, config_from_mapping, load_config
from spica.data import reference_table_path
from spica.measure.awns import AWN_ANGLES_AT_HEADING, awn_angles
from spica.measure.profile import ear_profile, spike_axis
from spica.organs import derive_ear
from spica.pipeline.ear import grow
from spica.run import stage_frames_of

ROOT = Path(__file__).resolve().parents[1]
CT_TABLE = reference_table_path("watkins")  # the Watkins micro-CT spikes shipped with spica


def ct_rows(genotype=None):
    with CT_TABLE.open(newline="") as handle:
        rows = list(csv.DictReader(handle))
    return [row for row in rows if genotype is None or row["genotype"] == genotype]


def mean_profile(rows):
    return np.mean([[float(row[f"p{i:02d}"]) for i in range(20)] for row in rows], axis=0)


def mature_profile(run):
    last = run.n_frames - 1
    return ear_profile(run.vertices[last], run.faces, run.vertex_organ, run.organ_type, run.present[last])


#: The table of the mature ears in docs/guide/varieties.md ("Measured as the CT spikes were"), row by
#: row as printed: length mm, largest section mm², volume mm³, peak, profile r. When the ear changes,
#: this and the page change together (a test holds them equal). A figure is asserted to the precision
#: it is printed with: within half its last digit, and a figure with a thousands separator has 3
#: significant digits (5,150: within 5 mm³).
FIGURE_TABLE = {
    "default (`spica grow`)": ("107", "83.1", "5,340", "0.43", "0.93 (Watkins mean)"),
    "modern cultivar target": ("90-115", "80-120", "4,500-6,500", "0.25-0.45", ">= 0.9"),
    "`examples/lax.toml`": ("96", "42.0", "2,270", "0.43", "0.97 (its accession's mean)"),
    "WATDE0354 (7 CT ears)": ("94", "41.1", "2,070", "0.35", ""),
    "`examples/dense.toml`": ("50", "146", "3,740", "0.36", "0.94 (its accession's mean)"),
    "WATDE0323 (8 CT ears)": ("47", "148", "4,210", "0.49", ""),
}
#: docs/explanation/model.md on the thickening ear (traits.csv's per-frame largest section)
THICKENING = "its largest section about doubles from anthesis to maturity, in `traits.csv`"
FIGURE_PAGE = ROOT / "docs" / "guide" / "varieties.md"


def printed_table() -> dict[str, tuple[str, ...]]:
    """The rows of the page's table of mature ears: name -> cells."""
    lines = FIGURE_PAGE.read_text(encoding="utf-8").splitlines()
    start = lines.index("| ear | length mm | largest section mm² | volume mm³ | peak | profile r |")
    rows = {}
    for line in lines[start + 2:]:
        if not line.startswith("|"):
            break
        name, *cells = [cell.strip() for cell in line.strip("|").split("|")]
        rows[name] = tuple(cells)
    return rows


def printed(text: str) -> tuple[float, float]:
    """A figure as printed -> (value, half its last digit)."""
    number = text.split()[0]
    digits = number.replace(",", "")
    if "," in number:
        return float(digits), 0.5 * 10.0 ** (len(digits) - 3)
    decimals = len(digits.partition(".")[2])
    return float(digits), 0.5 * 10.0 ** -decimals


def assert_as_printed(measured: float, text: str, what: str) -> None:
    value, half = printed(text)
    assert abs(measured - value) <= half * (1 + 1e-9), f"{what}: {measured:.6g}, {FIGURE_PAGE.name} prints {text}"


def assert_row(figures, correlation, row: tuple[str, ...], name: str) -> None:
    for measured, text, what in zip((figures.length_mm, figures.max_section_mm2, figures.volume_mm3, figures.peak_pos),
                                    row, ("length", "largest section", "volume", "peak")):
        assert_as_printed(float(measured), text, f"{name} {what}")
    if correlation is not None:
        assert_as_printed(float(correlation), row[4], f"{name} profile r")


def run_of_files(folder: Path) -> SimpleNamespace:
    """What the tests below read of a run, from the files `spica grow` wrote."""
    with np.load(folder / "ear_frames.npz") as frames:
        arrays = {name: frames[name] for name in frames.files}
    with open(folder / "traits.csv", newline="") as handle:
        rows = list(csv.DictReader(handle))
    traits = {name: np.array([float(row[name]) if row[name] else np.nan for row in rows])
              for name in rows[0] if name != "stage"}
    metadata = json.loads((folder / "run.json").read_text())
    # the organs' extras (spikelet, fertility) are not in the files: the architecture is derived
    # again from the run's resolved configuration and seed, as the pipeline derived it
    ear = derive_ear(config_from_mapping(metadata["config"]), int(metadata["seed"]))
    assert np.array_equal(ear.names, arrays["organ_name"])
    return SimpleNamespace(**arrays, n_frames=len(arrays["thermal_time"]), traits=traits, metadata=metadata,
                           organ_extras=ear.extras)


@pytest.fixture(scope="module")
def default_run(default_grown_run):
    return run_of_files(default_grown_run)


@pytest.fixture(scope="module")
def lax_run():
    return grow(load_config(ROOT / "examples" / "lax.toml"))


@pytest.fixture(scope="module")
def dense_run():
    return grow(load_config(ROOT / "examples" / "dense.toml"))


def test_the_docs_print_this_table():
    assert printed_table() == FIGURE_TABLE
    text = " ".join((ROOT / "docs" / "explanation" / "model.md").read_text(encoding="utf-8").split())
    assert THICKENING in text


@pytest.mark.slow
def test_default_ear_is_as_the_docs_say(default_run):
    profile = mature_profile(default_run)
    correlation = np.corrcoef(profile.bins, mean_profile(ct_rows()))[0, 1]
    assert_row(profile, correlation, FIGURE_TABLE["default (`spica grow`)"], "default")
    # and within the modern cultivar target (issue 9 item 4) the table sets beside it
    target = FIGURE_TABLE["modern cultivar target"]
    for measured, text in zip((profile.length_mm, profile.max_section_mm2, profile.volume_mm3, profile.peak_pos),
                              target):
        low, high = (float(part.replace(",", "")) for part in text.split("-"))
        assert low <= measured <= high, (measured, text)
    assert correlation >= float(target[4].removeprefix(">="))  # basal low zone, rise, broad maximum, decline


@pytest.mark.slow
def test_pressing_keeps_the_default_ear_apart_and_fills_it():
    # florets and glumes of a spikelet press instead of turning apart: drawn overlapping, pressed
    # flat at every frame, and then free of intersections (the exact check, independent of it)
    pressed = grow(frames=6, quality="draft")
    counts = pressed.metadata["collisions"]
    assert counts["pressed"] > 0 and counts["press_unresolved"] == 0
    report = check_arrays(pressed.vertices, pressed.faces, pressed.vertex_organ, pressed.organ_name,
                          pressed.organ_parent, pressed.present)
    assert report.ok, report.format()
    # without pressing the same drawing is resolved by rigid turns alone: organs get held at
    # their contacts, and the ear, turned apart, encloses less
    loose = grow(Config().with_values(collisions__press=False), frames=6, quality="draft")
    assert counts["held"] == 0
    assert loose.metadata["collisions"]["held"] > 0
    assert mature_profile(loose).volume_mm3 < 0.85 * mature_profile(pressed).volume_mm3


@pytest.mark.slow
def test_the_ear_thickens_during_grain_filling(default_run):
    stages = stage_frames_of(default_run.zadoks)
    section = default_run.traits["max_section_mm2"]
    volume = default_run.traits["spike_volume_mm3"]
    anthesis, maturity = stages["anthesis"], stages["maturity"]
    assert section[maturity] > 1.3 * section[anthesis]
    assert volume[maturity] > 1.3 * volume[anthesis]
    # "about doubles": the ratio is 2 to one significant digit
    assert 1.5 <= section[maturity] / section[anthesis] < 2.5
    # ... because filling grains press their neighbours and resolution turns them outward
    assert default_run.metadata["collisions"]["resolved"] > 0


@pytest.mark.slow
@pytest.mark.parametrize("name, genotype", [("lax", "WATDE0354"), ("dense", "WATDE0323")])
def test_examples_are_as_the_docs_say_and_near_their_accessions(name, genotype, lax_run, dense_run):
    rows = ct_rows(genotype)
    profile = mature_profile({"lax": lax_run, "dense": dense_run}[name])
    correlation = np.corrcoef(profile.bins, mean_profile(rows))[0, 1]
    assert_row(profile, correlation, FIGURE_TABLE[f"`examples/{name}.toml`"], name)
    # the accession's row is the mean of its CT ears
    [(label, row)] = [(label, row) for label, row in FIGURE_TABLE.items() if label.startswith(genotype)]
    assert label == f"{genotype} ({len(rows)} CT ears)"
    accession = SimpleNamespace(**{key: np.mean([float(r[column]) for r in rows]) for key, column in (
        ("length_mm", "length_mm"), ("max_section_mm2", "max_value"), ("volume_mm3", "volume_mm3"),
        ("peak_pos", "peak_pos"))})
    assert_row(accession, None, row, genotype)
    # issue 9 item 5: length and largest section within 15 % of the accession's
    assert profile.length_mm == pytest.approx(accession.length_mm, rel=0.15)
    assert profile.max_section_mm2 == pytest.approx(accession.max_section_mm2, rel=0.15)
    assert profile.volume_mm3 == pytest.approx(accession.volume_mm3, rel=0.20)
    assert correlation >= 0.85


@pytest.mark.slow
@pytest.mark.parametrize("name", ["lax", "dense"])
def test_no_unattached_organs_intersect_at_any_frame(name, lax_run, dense_run):
    # the default ear's 100 frames are checked by `spica check` in test_grow_end_to_end.py
    run = {"lax": lax_run, "dense": dense_run}[name]
    report = check_arrays(run.vertices, run.faces, run.vertex_organ, run.organ_name, run.organ_parent, run.present)
    assert report.ok, report.format()


@pytest.mark.slow
@pytest.mark.parametrize("seed, parameters", [(seed, {}) for seed in range(1, 10)] + [(0, {"AWNED": 0})])
def test_no_intersections_for_other_seeds_and_the_awnless_preset(seed, parameters):
    # shorter runs (the same model, coarser in time and mesh) keep the suite within its budget
    base = Config()
    config = Config(base.values, base.development, parameters)
    run = grow(config, seed=seed, frames=24, quality="draft")
    report = check_arrays(run.vertices, run.faces, run.vertex_organ, run.organ_name, run.organ_parent, run.present)
    assert report.ok, report.format()


def _organ_points(run, frame, types=None, organs=None):
    """(n, 3) float64 vertices of the present organs of the given types (or indices) at a frame."""
    chosen = run.present[frame].copy()
    if types is not None:
        chosen &= np.isin(run.organ_type, types)
    if organs is not None:
        chosen &= np.isin(np.arange(len(run.organ_type)), organs)
    return run.vertices[frame, chosen[run.vertex_organ]].astype(np.float64)


@pytest.mark.slow
def test_the_profile_measures_the_whole_spike_and_traits_the_same_length(default_run):
    last = default_run.n_frames - 1
    profile = mature_profile(default_run)
    # the axis of the rachis alone (the nodded ear at maturity), independent of the profile's own axis
    rachis = _organ_points(default_run, last, ["rachis"])
    direction = np.linalg.svd(rachis - rachis.mean(axis=0))[2][0]
    spike = _organ_points(default_run, last, ["floret", "glume", "rachis"]) @ direction
    assert profile.length_mm == pytest.approx(np.ptp(spike), rel=0.01)
    assert not profile.clipped
    # up to the top of the terminal spikelet: it is the top of the spike, nothing is cut below it
    terminal = max(e["spikelet"] for e in default_run.organ_extras)
    organs = [i for i, e in enumerate(default_run.organ_extras) if e["spikelet"] == terminal]
    terminal_spikelet = _organ_points(default_run, last, ["floret", "glume"], organs) @ direction
    assert terminal_spikelet.max() == pytest.approx(spike.max(), abs=1e-3)
    # traits.csv: the same length, frame by frame
    assert default_run.traits["spike_length_mm"][last] == pytest.approx(profile.length_mm, rel=1e-6)


@pytest.mark.slow
@pytest.mark.parametrize("name", ["default", "lax", "dense"])
def test_no_section_falls_below_a_third_of_its_neighbours(name, default_run, lax_run, dense_run):
    """From the lowest fertile spikelet to the terminal spikelet's tip the enclosed section has no gap:
    no slice encloses less than a third of the mean of its neighbours within one mean internode, on
    either side (a gap is low against both sides; the rise at the base and the taper at the tip are not)."""
    run = {"default": default_run, "lax": lax_run, "dense": dense_run}[name]
    last = run.n_frames - 1
    profile = mature_profile(run)
    axis = spike_axis(run.vertices[last], run.faces, run.vertex_organ, run.organ_type, run.present[last])
    base = (_organ_points(run, last, ["floret", "glume", "rachis"]) @ axis).min()
    fertile = [e["spikelet"] for e, t in zip(run.organ_extras, run.organ_type) if t == "floret" and e.get("fertile")]
    lowest = [i for i, e in enumerate(run.organ_extras) if e["spikelet"] == min(fertile)]
    start = (_organ_points(run, last, organs=lowest) @ axis).min() - base
    spikelets = {e["spikelet"] for e in run.organ_extras if e["spikelet"] >= 0}
    window = np.ptp(_organ_points(run, last, ["rachis"]) @ axis) / (len(spikelets) - 1)
    z, area = profile.z_mm, profile.area_mm2
    checked = 0
    for k in np.flatnonzero(z >= start):
        below = area[(z >= z[k] - window) & (z < z[k])]
        above = area[(z > z[k]) & (z <= z[k] + window)]
        if len(below) and len(above):
            checked += 1
            assert area[k] >= min(below.mean(), above.mean()) / 3, (name, z[k], area[k], below.mean(), above.mean())
    assert checked > 0.8 * len(z)


@pytest.mark.slow
@pytest.mark.parametrize("name", ["default", "lax", "dense"])
def test_awns_rise_nearly_parallel_to_the_rachis_at_heading(name, default_run, lax_run, dense_run):
    """At heading the ear stands along +z with its plane of distichy y-z: each awned spikelet's awns (their
    median, since a floret that contact turns at heading turns its awn with it) keep the measured angle
    in the edge view (y-z) and the face view (x-z), on the lax ear and the club ear too (its spikelets stand 60
    degrees out)."""
    run = {"default": default_run, "lax": lax_run, "dense": dense_run}[name]
    by_spikelet = {}
    for organ, edge, face in zip(*awn_angles(run, 0)):
        by_spikelet.setdefault(run.organ_extras[organ]["spikelet"], []).append((edge, face))
    assert len(by_spikelet) >= 10
    (edge_low, edge_high), (face_low, face_high) = AWN_ANGLES_AT_HEADING["edge"], AWN_ANGLES_AT_HEADING["face"]
    for spikelet, angles in by_spikelet.items():
        edge, face = np.median(angles, axis=0)
        assert edge_low <= edge <= edge_high, (spikelet, angles)
        assert face_low <= face <= face_high, (spikelet, angles)
