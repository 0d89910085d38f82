"""The model language: parsing, expressions, errors, parameters, functions, derivation rules."""

import math

import pytest
from hypothesis import given, strategies as st

from spica.errors import InputError
from spica.lsystem import LSystem, LSystemError, Module
from spica.lsystem.modules import turtle_arity
import spica.lsystem.parser as parser_module

ISSUE_EXAMPLE = """# comment
Axiom: B(2) A(4, 4)
derivation length: 5
A(x, y) : y <= 3 --> A(x * 2, x + y)
A(x, y) : y > 3 --> B(x) A(x / y, 0)
B(x) : x < 1 --> C
B(x) : x >= 1 --> B(x - 1)
b < a --> b
F --> F[+F]F[-F]F : 0.33
"""


def test_issue_example_parses_as_written():
    lsystem = LSystem.from_string(ISSUE_EXAMPLE)
    model = lsystem.model
    assert lsystem.derivation_length == 5
    assert [rule.predecessor for rule in model.productions] == ["A", "A", "B", "B", "a", "F"]
    assert [module.name for module in model.productions[5].successor] == list("F[+F]F[-F]F")
    assert model.productions[4].left[0].name == "b"
    final = lsystem.derive()
    assert [module.name for module in final] == ["C", "B", "B", "A"]
    assert final[3].params == pytest.approx((8 / 7, 0.0))


def test_module_names_and_separators():
    derived = LSystem.from_string("Axiom: F F FF F[+F]F ~floret(2) @Gs_awn X_1(3)").derive(0)
    assert [module.name for module in derived] == ["F", "F", "FF", "F", "[", "+", "F", "]", "F",
                                                   "~floret", "@Gs_awn", "X_1"]
    assert derived[9].params == (2.0,)
    assert derived[0].params == ()
    assert str(derived) == "F F FF F[+F]F~floret(2)@Gs_awn X_1(3)"


names = st.sampled_from(["A", "B", "F", "f", "FF", "x1", "+", "-", "&", "^", "/", "\\", "|", "~leaf",
                         "@Gc", ";"])
numbers = st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False)


def parameters_for(name):
    """Parameter lists (0 or 1 number) that the module ``name`` accepts."""
    accepted = turtle_arity(name)
    counts = [count for count in (0, 1) if accepted is None or count in accepted]
    return st.sampled_from(counts).flatmap(lambda count: st.lists(numbers, min_size=count, max_size=count))


@st.composite
def module_strings(draw):
    modules = []
    for _ in range(draw(st.integers(0, 12))):
        if draw(st.booleans()):
            inner = draw(st.lists(names.flatmap(lambda name: st.tuples(st.just(name), parameters_for(name))),
                                  max_size=3))
            modules.append(Module("["))
            modules.extend(Module(name, tuple(params)) for name, params in inner)
            modules.append(Module("]"))
        else:
            name = draw(names)
            modules.append(Module(name, tuple(draw(parameters_for(name)))))
    return modules


@given(module_strings())
def test_printed_strings_parse_back_to_the_same_modules(modules):
    from spica.lsystem.modules import format_modules
    text = format_modules(modules)
    derived = LSystem.from_string(f"Axiom: {text}\n" if text else "Axiom: *\n").derive(0)
    assert list(derived) == modules


def test_expressions_follow_precedence_and_degrees():
    cases = {
        "1 + 2 * 3": 7, "(1 + 2) * 3": 9, "2 ^ 3 ^ 2": 512, "-2 ^ 2": -4, "7 % 3": 1, "-7 % 3": -1,
        "sin(30)": 0.5, "cos(60)": 0.5, "atan2(1, 1)": 45, "1 < 2 && 2 < 3": 1, "1 > 2 || 0": 0,
        "!0": 1, "not 1": 0, "if(1, 5, 1 / 0)": 5, "min(3, 1, 2)": 1, "clamp(5, 0, 2)": 2,
        "pi": math.pi, "2 ** 10": 1024, "1e3 + .5": 1000.5, "round(2.5)": 3, "sign(-3)": -1,
    }
    for expression, value in cases.items():
        derived = LSystem.from_string(f"Axiom: A({expression})").derive(0)
        assert derived[0].params[0] == pytest.approx(value), expression


def test_model_functions_constants_and_parameters():
    text = """define TWO = 2
extern N = 3
define square(x) = x * x
define grow(x, rate) = x * rate + TWO
Axiom: A(square(N)) B(grow(1, 10))
"""
    assert LSystem.from_string(text).derive(0) == [Module("A", (9.0,)), Module("B", (12.0,))]
    overridden = LSystem.from_string(text, parameters={"N": 5})
    assert overridden.derive(0)[0] == Module("A", (25.0,))
    assert overridden.parameters == {"N": 5.0}


def test_unknown_parameter_is_refused_with_a_suggestion():
    with pytest.raises(LSystemError, match=r"unknown parameter; did you mean 'SPIKELETS'\?") as caught:
        LSystem.from_string("extern SPIKELETS = 20\nAxiom: A", parameters={"SPIKLETS": 3})
    assert caught.value.parameter == "SPIKLETS"
    with pytest.raises(LSystemError, match="expected a real number"):
        LSystem.from_string("extern N = 2\nAxiom: A", parameters={"N": "many"})


def test_graphically_defined_functions_from_python():
    text = "Axiom: A(func(GROWTH, 0.5)) B(1)\nB(x) --> B(func(GROWTH, x / 4))\n"
    lsystem = LSystem.from_string(text, functions={"GROWTH": lambda x: 3 * x})
    assert lsystem.derive(1) == [Module("A", (1.5,)), Module("B", (0.75,))]
    with pytest.raises(LSystemError, match="unknown graphically defined function 'GROWHT'; did you mean"):
        LSystem.from_string("Axiom: A(func(GROWHT, 1))", functions={"GROWTH": abs})


def test_functions_directive_loads_a_file_beside_the_model(tmp_path, monkeypatch):
    loaded = []

    def fake_loader(path):
        loaded.append(path)
        return {"LAMBDA": lambda x: x + 100}

    monkeypatch.setattr(parser_module, "load_function_file", fake_loader)
    (tmp_path / "shape.fset").write_text("funcgalleryver 1 1\n")
    model = tmp_path / "model.lsys"
    model.write_text("functions: shape.fset\nAxiom: A(func(LAMBDA, 1))\n")
    assert LSystem.from_file(model).derive(0) == [Module("A", (101.0,))]
    assert loaded == [tmp_path / "shape.fset"]
    model.write_text("functions: missing.fset\nAxiom: A\n")
    with pytest.raises(LSystemError, match="function file not found") as caught:
        LSystem.from_file(model)
    assert (caught.value.line, caught.value.column) == (1, 12)


@pytest.mark.parametrize("text, line, column, message", [
    ("Axiom: A(1\n", 1, 11, "expected ',' or '\\)'"),
    ("Axiom: A\nA --> B(1 / 0)\n", 2, 11, "division by zero"),
    ("Axiom: A(2)\nA(x) --> A(y)\n", 2, 12, "unknown name 'y'"),
    ("Axiom: A(sine(1))\n", 1, 10, "unknown function 'sine'; did you mean 'sin'"),
    ("Axiom: A(sin(1, 2))\n", 1, 10, r"sin\(\) takes 1 argument"),
    ("Axiom: A\nA(x) --> A(x)\n", 1, 8, "A has 0 parameter"),
    ("Axiom: F(1, 2)\n", 1, 8, "turtle module 'F' takes 0 or 1"),
    ("Axiom: @Gx\n", 1, 8, "unknown turtle module '@Gx'"),
    ("Axiom: A\nA B --> C\n", 2, 1, "expected one predecessor module"),
    ("Axiom: A\nA --> B : 1.5\n", 2, 11, r"expected a probability in \(0, 1\]"),
    ("Axiom: A\nderivation length: 2.5\n", 2, 20, "expected a whole number"),
    ("Axiom: A\nA --> B --> C\n", 2, 9, "a second '-->'"),
    ("Axiom: A\nwhat is this\n", 2, 1, "expected a production"),
    ("Axiom: A\nA : __import__ --> B\n", 2, 5, "expected a number, a name or '\\('"),
    ("Axiom: A(os.system)\n", 1, 10, "unknown name 'os'"),
    ("Axiom: A(x)\n", 1, 10, "unknown name 'x'"),
    ("define N = ran(1)\nAxiom: A\n", 1, 12, "random draws"),
])
def test_errors_point_at_the_spot(text, line, column, message):
    with pytest.raises(LSystemError, match=message) as caught:
        LSystem.from_string(text, path="model.lsys").derive(1)
    error = caught.value
    assert isinstance(error, InputError) and isinstance(error, ValueError)
    assert (error.line, error.column) == (line, column)
    text_lines = str(error).splitlines()
    assert text_lines[0].startswith(f"model.lsys:{line}:{column}: ")
    # the source line, then a caret under the column
    assert text_lines[2].index("^") - 4 == column - 1


def test_division_by_zero_during_derivation_names_the_rule():
    lsystem = LSystem.from_string("Axiom: A(3)\nA(x) --> A(x - 1) B(1 / x)\n")
    lsystem.derive(2)
    with pytest.raises(LSystemError, match="division by zero") as caught:
        lsystem.derive(4)
    assert (caught.value.line, caught.value.column) == (2, 23)


def test_runaway_growth_is_reported():
    lsystem = LSystem.from_string("Axiom: A\nA --> A A\n", max_length=1000)
    assert len(lsystem.derive(9)) == 512
    with pytest.raises(LSystemError, match="runaway growth"):
        lsystem.derive(10)


def test_decomposition_depth_and_homomorphism():
    text = """Axiom: A(0)
A(n) --> A(n + 1)
decomposition:
maximum depth: 3
A(n) : n >= 1 --> X B(n) A(n - 1)
B(n) --> C
homomorphism:
C --> F F
"""
    lsystem = LSystem.from_string(text)
    # step 1: A(1) -> X B(1) A(0) (depth 1); B(1) -> C (depth 2); A(0) has no decomposition
    derived = lsystem.derive(1)
    assert str(derived) == "X C A(0)"
    interpreted = lsystem.interpret(derived)
    assert str(interpreted) == "X F F A(0)"
    assert str(lsystem.derive(1)) == "X C A(0)"  # interpretation never changes the derived string
    # the F's carry the id of the C they came from
    assert interpreted.ids[1] == interpreted.ids[2] == derived.ids[1]


def test_cut_removes_the_rest_of_the_branch():
    lsystem = LSystem.from_string("Axiom: A [ B C [ D ] E ] G\nB --> %\n")
    assert str(lsystem.derive(1)) == "A[]G"


def test_module_ids_survive_rewriting_into_themselves():
    lsystem = LSystem.from_string("Axiom: A(0)\nA(n) --> B A(n + 1)\n")
    strings = list(lsystem.derivation(3))
    a_ids = [string.ids[[module.name for module in string].index("A")] for string in strings]
    assert a_ids == [0, 0, 0, 0]
    final = strings[-1]
    assert len(set(final.ids)) == len(final)
    # each B keeps the id it got when it appeared
    assert final.ids[:2] == strings[2].ids[:2]


def test_random_draws_are_reproducible_and_follow_the_seed():
    lsystem = LSystem.from_string("Axiom: A\nA --> B(ran(10)) C(nran(5, 0)) D(biran(4, 1))\n")
    first = lsystem.derive(1, seed=3)
    assert first == lsystem.derive(1, seed=3)
    assert first != lsystem.derive(1, seed=4)
    assert 0 <= first[0].params[0] < 10
    assert first[1].params == (5.0,) and first[2].params == (4.0,)
    with pytest.raises(LSystemError, match="nran"):
        LSystem.from_string("Axiom: A(nran(0, -1 + ran(0)))\n").derive(0)


def test_indented_lines_continue_a_statement():
    text = "Axiom: A\nA --> B\n      C\n  # comment\n    D\nproduction:\n  B --> E\n  C --> F\n"
    assert str(LSystem.from_string(text).derive(2)) == "E F D"


MUTATIONS = st.sampled_from(["(", ")", ",", ":", "-->", "<", ">", "[", "]", "*", "/", "0", "1e400",
                             "x", "~", "@", "%", "\n", " ", "#", "!", "if(", "func(", "ran(", "-", "."])


@given(st.data())
def test_fuzz_engine_derives_or_raises_its_own_error(data):
    text = ISSUE_EXAMPLE + "extern N = 2\nderivation length: 4\n"
    for _ in range(data.draw(st.integers(1, 6))):
        position = data.draw(st.integers(0, len(text)))
        if data.draw(st.booleans()):
            text = text[:position] + data.draw(MUTATIONS) + text[position:]
        else:
            text = text[:position] + text[position + data.draw(st.integers(1, 4)):]
    try:
        lsystem = LSystem.from_string(text, max_length=20_000)
        derived = lsystem.derive(min(lsystem.derivation_length, 6), seed=1)
        str(derived)
    except LSystemError as error:
        assert str(error)
        if error.line is not None:
            assert error.column is not None and error.column >= 1


@given(st.text(max_size=80))
def test_fuzz_random_text(text):
    try:
        LSystem.from_string(text, max_length=20_000).derive(3)
    except LSystemError:
        pass


def test_functions_directive_with_the_real_function_loader(tmp_path):
    # control points on the line y = x: the B-spline graph is that line, so f(x) = x
    (tmp_path / "growth.func").write_text("fver 1 1\nname: GROWTH\nsamples: 100\nflip: off\npoints: 4\n"
                                          "0 0\n0.3 0.3\n0.7 0.7\n1 1\n")
    model = tmp_path / "model.lsys"
    model.write_text("functions: growth.func\nAxiom: A(func(GROWTH, 0.25)) B(func(GROWTH, 0.5))\n")
    derived = LSystem.from_file(model).derive(0)
    assert derived[0].params[0] == pytest.approx(0.25, abs=1e-9)
    assert derived[1].params[0] == pytest.approx(0.5, abs=1e-9)
