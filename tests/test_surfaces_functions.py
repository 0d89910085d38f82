import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.interpolate import BSpline

from spica.errors import InputError
from spica.surfaces.functions import GraphFunction, format_function, read_functions


def test_four_points_is_a_cubic_bezier_graph():
    # x control values 0, 1/3, 2/3, 1 make x(s) = s, so y(x) is the Bezier of the y values:
    # y = 3x(1 - x)^2 + 3x^2(1 - x) = 3x(1 - x) for y = 0, 1, 1, 0
    f = GraphFunction(np.array([[0, 0], [1 / 3, 1], [2 / 3, 1], [1, 0]]))
    x = np.linspace(0, 1, 21)
    assert np.allclose(f(x), 3 * x * (1 - x), atol=1e-12)
    assert f(0.5) == pytest.approx(0.75, abs=1e-12)


def test_interior_knot_value_by_hand():
    # 5 points, knots 0 0 0 0 1 2 2 2 2: at the interior knot u = 1 (s = 1/2) the nonzero cubic
    # basis functions are N1 = 1/4, N2 = 1/2, N3 = 1/4 (Cox-de Boor by hand:
    # N_{3,1} = 1; N_{2,2} = N_{3,2} = 1/2; N_{1,3} = 1/4, N_{2,3} = 1/4 + 1/4, N_{3,3} = 1/4)
    points = np.array([[0, 0.0], [0.25, 12.0], [0.5, 0.0], [0.75, 0.0], [1, 0.0]])
    f = GraphFunction(points)
    assert f.curve([0.5])[0] == pytest.approx([0.25 * 0.25 + 0.5 * 0.5 + 0.25 * 0.75, 12 * 0.25], abs=1e-15)


@given(st.integers(4, 12), st.integers(0, 2**31 - 1))
def test_curve_matches_scipy_bspline(n_points, seed):
    rng = np.random.default_rng(seed)
    x = np.concatenate([[0.0], np.sort(rng.random(n_points - 2)), [1.0]])
    y = rng.normal(size=n_points)
    n = n_points - 1
    knots = np.concatenate([np.zeros(4), np.arange(1, n - 2), np.full(4, n - 2.0)])
    reference = BSpline(knots, np.c_[x, y], 3)
    s = rng.random(25)
    f = GraphFunction(np.c_[x, y])
    assert np.allclose(f.curve(s), reference(s * (n - 2)), atol=1e-12)
    # f(x(s)) = y(s): the graph is the curve
    assert np.allclose(f(reference(s * (n - 2))[:, 0]), reference(s * (n - 2))[:, 1], atol=1e-9)


def test_multiplicity_equals_repeating_the_point():
    points = np.array([[0, 0.0], [0.4, 2.0], [0.6, -1.0], [1, 0.5]])
    with_multiplicity = GraphFunction(points, np.array([1, 3, 1, 2]))
    repeated = GraphFunction(np.repeat(points, [1, 3, 1, 2], axis=0))
    x = np.linspace(0, 1, 33)
    assert np.array_equal(with_multiplicity(x), repeated(x))
    assert not np.allclose(with_multiplicity(x), GraphFunction(points)(x))


def test_end_points_and_clamping():
    f = GraphFunction(np.array([[0, 0.2], [0.3, 0.9], [0.7, 0.1], [1, 0.8]]))
    assert f(1.0) == pytest.approx(0.8, abs=1e-15)  # s = 1 is the last control point, not 0
    assert f(0.0) == pytest.approx(0.2, abs=1e-15)
    assert f(5.0) == f(1.0) and f(-3.0) == f(0.0)


def test_samples_interpolate_linearly_between_tabulated_values():
    points = np.array([[0, 0.0], [0.2, 1.0], [0.5, -0.5], [0.8, 2.0], [1, 1.0]])
    exact = GraphFunction(points)
    sampled = GraphFunction(points, samples=11)
    nodes = np.linspace(0, 1, 11)
    assert np.allclose(sampled(nodes), exact(nodes), atol=1e-12)
    middle = 0.5 * (nodes[3] + nodes[4])
    assert sampled(middle) == pytest.approx(0.5 * (exact(nodes[3]) + exact(nodes[4])), abs=1e-12)
    assert abs(sampled(middle) - exact(middle)) > 1e-6  # it really is tabulated


FUNC = """fver 1 1
name: LAMBDA
samples: 100
flip: off
points: 5
0.00 0.020
0.30 0.030
0.60 0.050 2
0.85 0.030
1.00 0.010
"""


def test_read_func_fset_and_legacy(tmp_path):
    path = tmp_path / "lambda.func"
    path.write_text(FUNC)
    (f,) = read_functions(path).values()
    assert f.name == "LAMBDA" and f.samples == 100 and list(f.multiplicity) == [1, 1, 2, 1, 1]
    fset = tmp_path / "set.fset"
    fset.write_text("funcgalleryver 1 1\nitems: 2\n" + FUNC + FUNC.replace("LAMBDA", "ETA"))
    assert sorted(read_functions(fset)) == ["ETA", "LAMBDA"]
    legacy = tmp_path / "old.func"
    legacy.write_text("range: 0.0 1.0\npoints: 4\n0 0\n0.3 1\n0.6 1\n1 0\n")
    (g,) = read_functions(legacy).values()
    assert g(0.5) == pytest.approx(GraphFunction(np.array([[0, 0], [0.3, 1], [0.6, 1], [1, 0]]))(0.5))


def test_write_then_read_gives_the_same_function(tmp_path):
    f = GraphFunction(np.array([[0, 0.123456789], [0.25, 1e-7], [0.5, 3.5], [1, -2.0]]), np.array([1, 2, 1, 1]),
                      samples=50, name="GROWTH")
    path = tmp_path / "g.func"
    path.write_text(format_function(f))
    (g,) = read_functions(path).values()
    assert np.array_equal(g.points, f.points) and np.array_equal(g.multiplicity, f.multiplicity)
    assert g.samples == 50 and g.name == "GROWTH"


@pytest.mark.parametrize("text, line, message", [
    ("", 1, "no function"),
    ("fver 1 1\nname: A\nsamples: x\n", 3, "samples"),
    ("fver 1 1\nname: A\nsamples: 10\nflip: off\npoints: 4\n0 0\n0.5 1\n0.4 2\n1 0\n", 6, "must not decrease"),
    ("fver 1 1\nname: A\nsamples: 10\nflip: off\npoints: 4\n0.1 0\n0.5 1\n0.6 2\n1 0\n", 6, "start at 0"),
    ("fver 1 1\nname: A\nsamples: 10\nflip: off\npoints: 3\n0 0\n0.5 1\n1 0\n", 6, "at least 4"),
    ("fver 1 1\nname: A\nsamples: 10\nflip: off\npoints: 4\n0 0\n0.5 one\n0.6 2\n1 0\n", 7, "x y"),
    ("fver 1 1\nname: A\nsamples: 10\nflip: off\npoints: 4\n0 0\n0.5 1\n", 7, "end of file"),
    ("funcgalleryver 1 1\nitems: 3\n" + FUNC, 12, "3 declared"),
    ("hello\n", 1, "fver"),
])
def test_malformed_files_name_file_and_line(tmp_path, text, line, message):
    path = tmp_path / "bad.func"
    path.write_text(text)
    with pytest.raises(InputError, match=message) as error:
        read_functions(path)
    assert error.value.path == str(path) and error.value.line == line
    assert f"bad.func:{line}:" in str(error.value)
