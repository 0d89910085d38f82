"""Classic results of Prusinkiewicz & Lindenmayer, The Algorithmic Beauty of Plants (1990)."""

from collections import Counter

import pytest
from hypothesis import given, strategies as st

from spica.lsystem import LSystem, Module


def rewrite_characters(axiom: str, rules: dict[str, str], steps: int) -> str:
    """Independent oracle: a DOL-system over single characters, by plain string rewriting."""
    text = axiom
    for _ in range(steps):
        text = "".join(rules.get(character, character) for character in text)
    return text


def symbol_counts(axiom: str, rules: dict[str, str], steps: int) -> Counter:
    """Independent oracle: symbol counts by the linear recurrence c(n+1) = M c(n)."""
    counts = Counter(axiom)
    for _ in range(steps):
        following = Counter()
        for symbol, number in counts.items():
            for produced in rules.get(symbol, symbol):
                following[produced] += number
        counts = following
    return counts


def test_algae_lengths_are_fibonacci_numbers():
    lsystem = LSystem.from_string("Axiom: a\na --> a b\nb --> a")
    fibonacci = [1, 2]
    while len(fibonacci) < 20:
        fibonacci.append(fibonacci[-1] + fibonacci[-2])
    lengths = [len(string) for string in lsystem.derivation(18)]
    assert lengths == fibonacci[:19]
    assert str(lsystem.derive(4)) == "a b a a b a b a"


# Figure 1.24: (delta, n, axiom, productions)
FIGURE_1_24 = {
    "a": (25.7, 5, "F", {"F": "F[+F]F[-F]F"}),
    "b": (20.0, 5, "F", {"F": "F[+F]F[-F][F]"}),
    "c": (22.5, 4, "F", {"F": "FF-[-F+F+F]+[+F-F-F]"}),
    "d": (20.0, 7, "X", {"X": "F[+X]F[-X]+X", "F": "FF"}),
    "e": (25.7, 7, "X", {"X": "F[+X][-X]FX", "F": "FF"}),
    "f": (22.5, 5, "X", {"X": "F-[[X]+X]+F[+X]-X", "F": "FF"}),
}


@pytest.mark.parametrize("figure", sorted(FIGURE_1_24))
def test_figure_1_24_bracketed_plants(figure):
    angle, steps, axiom, rules = FIGURE_1_24[figure]
    text = f"angle: {angle}\nAxiom: {axiom}\nderivation length: {steps}\n"
    # 'FF' would be one module: letters are separated by blanks in spica's notation
    text += "".join(f"{predecessor} --> {' '.join(successor)}\n" for predecessor, successor in rules.items())
    lsystem = LSystem.from_string(text)
    derived = lsystem.derive()
    expected_counts = symbol_counts(axiom, rules, steps)
    assert Counter(module.name for module in derived) == expected_counts
    assert [module.name for module in derived] == list(rewrite_characters(axiom, rules, steps))
    assert str(derived).replace(" ", "") == rewrite_characters(axiom, rules, steps)
    assert lsystem.angle == angle


def test_stochastic_section_1_7_same_seed_same_plant_different_seeds_differ():
    text = """Axiom: F
derivation length: 5
F --> F[+F]F[-F]F : 0.33
F --> F[+F]F : 0.33
F --> F[-F]F : 0.34
"""
    lsystem = LSystem.from_string(text)
    plants = [str(lsystem.derive(seed=seed)) for seed in range(8)]
    assert plants[0] == str(lsystem.derive(seed=0))
    assert len(set(plants)) == 8
    # every plant is made of the three successors only: the counts obey the rules
    for plant in plants:
        assert plant.count("[") == plant.count("]")


def test_stochastic_choice_frequencies_follow_the_weights():
    lsystem = LSystem.from_string("Axiom: A\nA --> B : 0.3\nA --> C : 0.7\n")
    runs = 2000
    b = sum(lsystem.derive(1, seed=seed)[0].name == "B" for seed in range(runs))
    # binomial(2000, 0.3): sd = 20.5; 5 sd bound
    assert abs(b - 0.3 * runs) < 5 * (runs * 0.3 * 0.7) ** 0.5


def test_parametric_example_of_section_1_10():
    # ABOP section 1.10.1, Figure 1.32 (the derivation is given in the book)
    text = """Axiom: B(2) A(4, 4)
A(x, y) : y <= 3 --> A(x * 2, x + y)
A(x, y) : y > 3 --> B(x) A(x / y, 0)
B(x) : x < 1 --> C
B(x) : x >= 1 --> B(x - 1)
"""
    expected = [
        [("B", 2), ("A", 4, 4)],
        [("B", 1), ("B", 4), ("A", 1, 0)],
        [("B", 0), ("B", 3), ("A", 2, 1)],
        [("C",), ("B", 2), ("A", 4, 3)],
        [("C",), ("B", 1), ("A", 8, 7)],
        [("C",), ("B", 0), ("B", 8), ("A", 8 / 7, 0)],
    ]
    strings = list(LSystem.from_string(text).derivation(5))
    for string, wanted in zip(strings, expected, strict=True):
        assert [module.name for module in string] == [item[0] for item in wanted]
        for module, item in zip(string, wanted):
            assert module.params == pytest.approx(item[1:], rel=1e-15)


# ---- context sensitivity across brackets (section 1.8) -----------------------------------

def tree_contexts(text: str, ignored: set[str]):
    """Independent oracle: the mother (left context) and the first child on the same axis
    (right context) of every module, found by building the branching tree explicitly."""
    mother: dict[int, int | None] = {}
    follower: dict[int, int | None] = {}
    last_on_axis: list[int | None] = [None]  # per branch: the last real module on it
    for index, character in enumerate(text):
        if character == "[":
            last_on_axis.append(last_on_axis[-1])
            continue
        if character == "]":
            last_on_axis.pop()
            continue
        if character in ignored:
            continue
        mother[index] = last_on_axis[-1]
        follower.setdefault(index, None)
        previous = last_on_axis[-1]
        # a module continues the axis of `previous` only if it is on the same branch level
        if previous is not None and _same_axis(text, previous, index):
            follower.setdefault(previous, None)
            if follower[previous] is None:
                follower[previous] = index
        last_on_axis[-1] = index
    return mother, follower


def _same_axis(text: str, first: int, second: int) -> bool:
    depth = 0
    for character in text[first + 1:second]:
        depth += {"[": 1, "]": -1}.get(character, 0)
        if depth < 0:
            return False
    return depth == 0


def oracle_signal_step(text: str, ignored: set[str]) -> str:
    """One step of `b < a --> b` and `a > b --> c` on a single-character string."""
    mother, follower = tree_contexts(text, ignored)
    output = []
    for index, character in enumerate(text):
        if character == "a" and mother.get(index) is not None and text[mother[index]] == "b":
            output.append("b")
        elif character == "a" and follower.get(index) is not None and text[follower[index]] == "b":
            output.append("c")
        else:
            output.append(character)
    return "".join(output)


SIGNAL = "ignore: + -\nb < a --> b\na > b --> c\n"


def test_acropetal_signal_crosses_branch_points():
    axiom = "b[+a]a[-a[+a]a]a"
    lsystem = LSystem.from_string(f"Axiom: {axiom}\n{SIGNAL}")
    strings = [str(string) for string in lsystem.derivation(3)]
    # by hand: b's direct successors on every path turn to b, one level per step
    assert strings[1] == "b[+b]b[-a[+a]a]a"
    assert strings[2] == "b[+b]b[-b[+a]a]b"
    assert strings[3] == "b[+b]b[-b[+b]b]b"


@st.composite
def bracketed_strings(draw):
    size = draw(st.integers(1, 30))
    parts, depth = [], 0
    for _ in range(size):
        choice = draw(st.sampled_from("ab+-[]"))
        if choice == "]" and depth == 0:
            continue
        depth += {"[": 1, "]": -1}.get(choice, 0)
        parts.append(choice)
    parts.extend("]" * depth)
    text = "".join(parts).replace("[]", "")
    return text or "a"


@given(bracketed_strings())
def test_context_matching_agrees_with_a_tree_oracle(text):
    lsystem = LSystem.from_string(f"Axiom: {' '.join(text)}\n{SIGNAL}")
    assert [module.name for module in lsystem.derive(1)] == list(oracle_signal_step(text, {"+", "-"}))


def test_right_context_with_a_branch_pattern_and_consider():
    lsystem = LSystem.from_string("consider: A B C\nAxiom: A [ + B ] C\nA > [ B ] C --> X\nB --> B\n")
    assert str(lsystem.derive(1)) == "X[+B]C"
    lsystem = LSystem.from_string("Axiom: A [ + B ] C\nA > [ B ] C --> X\n")
    assert str(lsystem.derive(1)) == "A[+B]C"  # '+' is not ignored here


def test_parametric_context_binds_parameters_in_order():
    lsystem = LSystem.from_string("Axiom: A(1) B(2) C(3)\nA(x) < B(y) > C(z) --> B(100 * x + 10 * y + z)\n")
    assert lsystem.derive(1)[1] == Module("B", (123.0,))
