"""The stand of a plot: counts against what the config asks, rows, noise, headings, determinism."""

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.distance import pdist

from spica.canopy.config import PlotConfig, plot_config_from_mapping
from spica.canopy.config import with_values
from spica.canopy.stand import build_stand, keep_apart, plants_per_row, stand_json, tillers_per_plant, write_stand
from spica.errors import InputError

SEEDS = range(300)
#: a mean over seeds must lie within this many standard errors (a normal tail of 7e-6)
Z = 4.5


def _config(**sections) -> PlotConfig:
    return plot_config_from_mapping(sections)


def _local(stand):
    """(P,) along and (P,) across coordinates in the plot's own frame."""
    direction = np.radians(stand.config["plot.sowing_direction"])
    along = stand.positions @ np.array([np.cos(direction), np.sin(direction)])
    across = stand.positions @ np.array([-np.sin(direction), np.cos(direction)])
    return along, across


def test_default_plot_is_one_square_metre_of_the_recommended_stand():
    stand = build_stand(PlotConfig())
    assert stand.n_plants == 250  # 250 plants/m2 on 1 m2, grid sowing: exactly
    assert stand.config.n_rows == 7  # round(1 m / 0.15 m)
    assert stand.config.tillers_mean == pytest.approx(0.8)  # 450 ears / 250 plants - 1
    assert stand.culm_counts.min() >= 1 and stand.culm_counts.max() <= 5


def test_ears_per_square_metre_mean_over_seeds_within_the_binomial_noise():
    config = PlotConfig()
    n, most, mean = 250, config["tillers.max"], config.tillers_mean
    variance = n * most * (mean / most) * (1 - mean / most)  # sum of n binomial tiller counts
    ears = np.array([build_stand(config, seed).n_culms for seed in SEEDS], dtype=float)
    assert abs(ears.mean() - 450.0) <= Z * math.sqrt(variance / len(ears))
    # the spread itself is the binomial one: chi-square bounds on the sample variance
    k = len(ears) - 1
    assert k * ears.var(ddof=1) / variance == pytest.approx(k, abs=Z * math.sqrt(2 * k))


def test_random_sowing_counts_mean_over_seeds_within_the_poisson_noise():
    config = _config(plants={"layout": "random", "density": 200.0}, tillers={"ears_density": 360.0},
                     plot={"width": 0.6, "length": 0.5})
    expected_plants = 200.0 * 0.3
    tiller_mean, most = 0.8, 4
    tiller_variance = most * (tiller_mean / most) * (1 - tiller_mean / most)
    plants = np.array([build_stand(config, s).n_plants for s in SEEDS], dtype=float)
    ears = np.array([build_stand(config, s).n_culms for s in SEEDS], dtype=float)
    assert abs(plants.mean() - expected_plants) <= Z * math.sqrt(expected_plants / len(SEEDS))
    # a compound Poisson sum: variance lambda (Var T + (E[1 + T])^2)
    ears_variance = expected_plants * (tiller_variance + (1 + tiller_mean) ** 2)
    assert abs(ears.mean() - expected_plants * (1 + tiller_mean)) <= Z * math.sqrt(ears_variance / len(SEEDS))


def test_grid_plot_without_noise_has_exact_counts_and_positions():
    config = _config(plot={"width": 0.6, "length": 0.5, "row_spacing": 0.15},
                     plants={"density": 200.0, "noise_along": 0.0, "noise_across": 0.0},
                     tillers={"ears_density": 600.0, "distribution": "fixed"})
    stand = build_stand(config, 3)
    assert config.n_rows == 4
    assert stand.n_plants == 60 and stand.n_culms == 180  # 2 fertile tillers each, no spread
    assert np.all(stand.culm_counts == 3)
    assert np.all(np.bincount(stand.row) == 15)
    along, across = _local(stand)
    np.testing.assert_allclose(np.sort(np.unique(np.round(across, 12))), [-0.225, -0.075, 0.075, 0.225], atol=1e-12)
    for r in range(4):
        np.testing.assert_allclose(np.sort(along[stand.row == r]), (np.arange(15) + 0.5) / 30 - 0.25, atol=1e-12)
    assert stand.culm_rank.tolist() == [0, 1, 2] * 60


def test_plants_per_row_are_as_even_as_whole_numbers_allow():
    for n in range(0, 60):
        for rows in range(1, 9):
            counts = plants_per_row(n, rows)
            assert counts.sum() == n and counts.max() - counts.min() <= 1


def test_fixed_tillers_have_the_mean_and_the_least_spread():
    rng = np.random.default_rng(0)
    counts = tillers_per_plant(rng, 20000, 1.3, 4, "fixed")
    assert set(np.unique(counts)) == {1, 2}
    assert abs(counts.mean() - 1.3) <= Z * math.sqrt(0.3 * 0.7 / 20000)


@settings(max_examples=40)
@given(direction=st.floats(-180, 180), along=st.floats(0.0, 0.05), across=st.floats(0.0, 0.05),
       spacing=st.floats(0.08, 0.3), width=st.floats(0.3, 1.5), length=st.floats(0.2, 1.5),
       density=st.floats(50, 400), layout=st.sampled_from(["grid", "random"]), seed=st.integers(0, 2**32))
def test_plants_lie_on_their_rows_within_the_noise(direction, along, across, spacing, width, length, density, layout, seed):
    least = min(0.01, 0.4 / (density * spacing))  # at most 0.4 of the mean in-row spacing: a stand can keep it
    config = _config(plot={"width": width, "length": length, "row_spacing": spacing, "sowing_direction": direction},
                     plants={"noise_along": along, "noise_across": across, "density": density, "layout": layout,
                             "least_distance": least},
                     tillers={"ears_density": 1.8 * density})
    stand = build_stand(config, seed)
    if stand.n_plants > 1:
        assert pdist(stand.positions).min() >= least
    along_plot, across_plot = _local(stand)
    line = (stand.row - 0.5 * (config.n_rows - 1)) * spacing
    assert np.all(np.abs(across_plot - line) <= across + 1e-9)
    assert np.all(np.abs(along_plot) <= 0.5 * length + along + 1e-9)
    if layout == "grid":
        assert stand.n_plants == round(density * width * length)
    # every culm belongs to its plant, grouped, the main stem first
    assert np.all(np.diff(stand.culm_plant) >= 0)
    assert np.array_equal(np.bincount(stand.culm_plant, minlength=stand.n_plants), stand.culm_counts)
    assert np.all(stand.culm_rank[np.searchsorted(stand.culm_plant, np.arange(stand.n_plants))] == 0)


@pytest.mark.parametrize("layout", ["grid", "random"])
def test_no_two_plant_bases_are_closer_than_the_least_distance_and_counts_are_unchanged(layout):
    config = _config(plants={"layout": layout})
    free = with_values(config, plants__least_distance=0.0)
    least = config["plants.least_distance"]
    assert least == pytest.approx(0.01)  # the documented default: two sheath diameters
    closer_without = 0
    for seed in range(100):
        stand, loose = build_stand(config, seed), build_stand(free, seed)
        assert pdist(stand.positions).min() >= least
        closer_without += pdist(loose.positions).min() < least
        # the same plants and culms: only places move (the redraws have their own generator)
        assert stand.n_plants == loose.n_plants
        if layout == "grid":
            assert np.array_equal(stand.culm_counts, loose.culm_counts)
            assert np.array_equal(stand.heading_offset, loose.heading_offset)
            assert np.array_equal(stand.row, loose.row)
            moved = np.any(stand.positions != loose.positions, axis=1)
            assert moved.sum() <= len(moved) // 4  # the few plants that were too close, not the stand
    assert closer_without > 50  # the setting matters: most stands had two plants closer than that


def test_a_stand_whose_plants_stand_apart_is_the_same_with_a_least_distance():
    free = _config(plants={"least_distance": 0.0})
    stand = build_stand(free, 4)
    closest = pdist(stand.positions).min()
    apart = build_stand(with_values(free, plants__least_distance=0.999 * closest), 4)
    document, same = json.loads(stand_json(stand)), json.loads(stand_json(apart))
    assert document["plants"] == same["plants"] and document["culms"] == same["culms"]
    closer = build_stand(with_values(free, plants__least_distance=1.001 * closest), 4)
    assert not np.array_equal(closer.positions, stand.positions)
    assert np.array_equal(closer.culm_counts, stand.culm_counts)


def test_keep_apart_redraws_only_what_is_too_close():
    points = np.array([[0.0, 0.0], [0.004, 0.0], [0.02, 0.0], [0.0205, 0.0]])
    redraws = iter([[0.003, 0.0], [0.0, 0.011], [0.031, 0.0]])
    out = keep_apart(points, 0.01, lambda i: np.array(next(redraws)))
    np.testing.assert_array_equal(out, [[0.0, 0.0], [0.0, 0.011], [0.02, 0.0], [0.031, 0.0]])
    assert pdist(out).min() >= 0.01


def test_a_least_distance_the_stand_cannot_keep_is_refused_naming_the_key():
    # 20 plants in a 10 cm row without noise: 5 mm apart, closer than 1 cm
    config = _config(plot={"width": 0.15, "length": 0.1}, tillers={"ears_density": 0.0},
                     plants={"density": 20 / 0.015, "noise_along": 0.0, "noise_across": 0.0})
    with pytest.raises(InputError, match="least distance") as error:
        build_stand(config, 0)
    assert error.value.parameter == "plants.least_distance"
    with pytest.raises(InputError) as error:  # with noise too small to part them, after the last draw
        build_stand(with_values(config, plants__noise_along=0.001), 0)
    assert error.value.parameter == "plants.least_distance"
    assert build_stand(with_values(config, plants__least_distance=0.004), 0).n_plants == 20


def test_tillers_lean_more_and_head_later_by_the_published_lag():
    config = PlotConfig()
    lag_1, tiller_leans, main_leans = [], [], []
    for seed in range(40):
        stand = build_stand(config, seed)
        main = stand.heading_offset[stand.culm_rank == 0]
        t1 = stand.culm_rank == 1
        lag_1.append(stand.heading_offset[t1] - main[stand.culm_plant[t1]])
        tiller_leans.append(stand.culm_lean[stand.culm_rank > 0])
        main_leans.append(stand.culm_lean[stand.culm_rank == 0])
    lag_1, tiller_leans, main_leans = (np.concatenate(x) for x in (lag_1, tiller_leans, main_leans))
    assert abs(lag_1.mean() - 100.0) <= Z * 20.0 / math.sqrt(len(lag_1))
    assert lag_1.std() == pytest.approx(20.0, rel=0.1)
    assert abs(tiller_leans.mean() - 60.0) <= Z * 2.5 / math.sqrt(len(tiller_leans))
    assert main_leans.max() < tiller_leans.min()


def test_main_stem_heading_spread_is_the_plant_spread():
    stands = [build_stand(PlotConfig(), seed) for seed in range(8)]
    offsets = np.concatenate([stand.heading_offset[stand.culm_rank == 0] for stand in stands])
    assert abs(offsets.mean()) <= Z * 30.0 / math.sqrt(len(offsets))
    assert offsets.std() == pytest.approx(30.0, rel=0.1)


def test_genotype_shares_mean_over_seeds_within_the_binomial_noise():
    config = _config(genotypes={"tall": {"config": "tall.toml", "share": 0.3}, "short": {"config": "", "share": 0.7}})
    tall = np.array([np.mean(build_stand(config, s).plant_genotype == 0) for s in range(100)])
    assert abs(tall.mean() - 0.3) <= Z * math.sqrt(0.3 * 0.7 / (250 * 100))
    stand = build_stand(config, 0)
    # all culms of a plant share its genotype
    assert np.array_equal(stand.culm_genotype, stand.plant_genotype[stand.culm_plant])


def test_ear_factors_have_mean_one_and_the_asked_spread():
    config = _config(culms={"ear_spread": {"N_SPIKELETS": 0.1, "GRAIN_SIZE": 0.02}})
    factors = np.concatenate([build_stand(config, s).ear_factors for s in range(10)])
    assert build_stand(config, 0).ear_parameters == ("GRAIN_SIZE", "N_SPIKELETS")
    assert np.all(factors > 0)
    np.testing.assert_allclose(factors.mean(axis=0), 1.0, atol=Z * 0.1 / math.sqrt(len(factors)))
    np.testing.assert_allclose(factors.std(axis=0) / factors.mean(axis=0), [0.02, 0.1], rtol=0.08)


def test_same_seed_same_bytes_and_another_seed_another_stand(tmp_path):
    config = PlotConfig()
    (tmp_path / "a").mkdir()
    first = write_stand(tmp_path / "a" / "plot.json", build_stand(config, 5))
    second = write_stand(tmp_path / "plot.json", build_stand(config, 5))
    assert first.read_bytes() == second.read_bytes()
    assert stand_json(build_stand(config, 6)) != second.read_bytes()
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []  # no temporary left


def test_plot_json_holds_every_plant_and_culm():
    stand = build_stand(PlotConfig(), 2)
    document = json.loads(stand_json(stand))
    assert document["counts"] == {"plants": stand.n_plants, "culms": stand.n_culms, "ears": stand.n_culms}
    assert len(document["plants"]) == stand.n_plants and len(document["culms"]) == stand.n_culms
    culm = document["culms"][7]
    assert culm["id"] == stand.culm_ids()[7] and culm["plant"] == stand.plant_ids()[stand.culm_plant[7]]
    assert culm["seed"] == int(stand.ear_seed[7]) and culm["heading_offset"] == float(stand.heading_offset[7])
    assert culm["position"] == stand.positions[stand.culm_plant[7]].tolist()
    assert sum(len(p["culms"]) for p in document["plants"]) == stand.n_culms
    assert plot_config_from_mapping(document["config"]).as_dict() == stand.config.as_dict()


def test_a_plot_with_no_plant_is_an_empty_stand():
    config = _config(plot={"width": 0.1, "length": 0.1}, plants={"density": 1.0, "layout": "random"},
                     tillers={"ears_density": 1.8})
    stand = next(s for s in (build_stand(config, seed) for seed in range(20)) if s.n_plants == 0)
    assert stand.n_culms == 0 and stand.positions.shape == (0, 2)
    assert json.loads(stand_json(stand))["counts"] == {"plants": 0, "culms": 0, "ears": 0}
