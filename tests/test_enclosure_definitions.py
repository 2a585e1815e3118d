"""Every prover enclosure contains its definition (issue 19, part 3).

For each function registered in :data:`enclosure_definitions.DEFINITIONS` and each of its
adaptors, hypothesis draws boxes (the edges eta = 0 and eta tiny, b = 1e-6 and 1 - 1e-6,
x -> 0 and x -> 1, u -> |beta| with u - beta passed as ``u_minus_beta``, rho -> 1, point
boxes and wide ones), evaluates the enclosure over the box at
``working_dps(ENCLOSURE_DPS)``, draws an exact point of the box, evaluates the definition
there with mpmath (independent code: quadrature of the paper's integrals, closed forms,
numerical derivatives) and asserts that the value lies in the enclosure, up to the
definition's own error bound (``tol``, far below the enclosures' radii except on point
boxes, where it is ~1e-25 relative). One-sided bounds check their one side. The boxes are
counted; :func:`test_box_count` asserts at least 10^4 per run.

A completeness test asserts that every public function of the enclosure modules is
registered or exempt (with its reason).
"""

from __future__ import annotations

import importlib
import inspect
from collections import Counter

import flint
import mpmath
import pytest
from enclosure_definitions import DEFINITIONS, DPS, ENCLOSURE_DPS, EXEMPT, Definition, Draw
from hypothesis import HealthCheck, Phase, assume, given, settings
from hypothesis import strategies as st

from riemann_tre.core.precision import working_dps

MODULES = ("riemann_tre.certify.boxes", "riemann_tre.certify.tail", "riemann_tre.certify.um",
           "riemann_tre.certify.flip")
#: Known misses, each marked xfail(strict=True) until fixed. The two that the property test
#: found (issue 19) are fixed: rf/rj_enclosure clamp a ball's lower end at 0 (Arb's 30-bit
#: radius put the ball of [0, 1e-5] at -8.7e-15, where R_F is complex), and dzh_h takes
#: X = 2^-40 at c = 0 exactly (it took the log of 0).
XFAIL: dict[tuple[str, str], str] = {}

BOXES: Counter[str] = Counter()
FINITE: Counter[str] = Counter()
DONE: set[tuple[str, str]] = set()

CASES = [(q, i) for q, d in sorted(DEFINITIONS.items()) for i in range(len(d.adaptors))]


def _arb_of(v: mpmath.mpf, tol: mpmath.mpf) -> flint.arb:
    """A ball around the definition's value with its error bound as radius."""
    return flint.arb(mpmath.nstr(v, DPS + 8, strip_zeros=False)) + \
        flint.arb(0, mpmath.nstr(tol * (1 + mpmath.mpf(10) ** -3), 5))


def _check(defn: Definition, label: str, box: dict, point: dict, enc: object,
           value: list) -> bool:
    """Assert that every component of ``enc`` contains (or bounds) its value; returns whether
    all components were finite."""
    parts = defn.outputs(enc)
    assert len(parts) == len(value), (defn.qualname, len(parts), len(value))
    finite = True
    with working_dps(DPS):
        for k, (e, (v, tol)) in enumerate(zip(parts, value, strict=True)):
            V = _arb_of(v, tol)
            if not e.is_finite():
                finite = False
                continue
            if defn.side == "both":
                ok = e.overlaps(V)
            elif defn.side == "upper":
                ok = flint.arb(e.upper()) >= flint.arb(V.lower())
            else:
                ok = flint.arb(e.lower()) <= flint.arb(V.upper())
            assert ok, (f"{defn.qualname} [{label}] component {k} misses its definition "
                        f"({defn.meaning}; side {defn.side}):\n  box   = {box}\n  point = "
                        f"{point}\n  enclosure = {e.str(30)}\n  definition = "
                        f"{mpmath.nstr(v, 30)} +/- {mpmath.nstr(tol, 3)}")
    return finite


def _run(qualname: str, index: int) -> None:
    defn = DEFINITIONS[qualname]
    ad = defn.adaptors[index]

    known = (qualname, ad.label) in XFAIL  # a known miss: fail fast, do not shrink
    phases = [Phase.explicit, Phase.generate] if known else list(Phase)

    @settings(max_examples=ad.examples, deadline=None, derandomize=True, database=None,
              phases=phases,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much,
                                     HealthCheck.data_too_large])
    @given(seed=st.integers(0, 2**64 - 1))
    def prop(seed: int) -> None:
        d = Draw(seed)
        box = ad.box(d)
        point = ad.point(d, box)
        assume(point is not None)
        with working_dps(ENCLOSURE_DPS):
            enc = ad.call(box)
        with mpmath.workdps(DPS):
            value = defn.evaluate(point)
        finite = _check(defn, ad.label, box, point, enc, value)
        BOXES[qualname] += 1
        FINITE[qualname] += finite

    prop()
    DONE.add((qualname, ad.label))


def _param(q: str, i: int) -> object:
    label = DEFINITIONS[q].adaptors[i].label
    marks = [pytest.mark.xfail(strict=True, reason=XFAIL[q, label])] if (q, label) in XFAIL else []
    return pytest.param(q, i, marks=marks,
                        id=f"{q.rsplit('.', 2)[-2]}.{q.rsplit('.', 1)[-1]}-{label}")


@pytest.mark.parametrize(("qualname", "index"), [_param(q, i) for q, i in CASES])
def test_enclosure_contains_definition(qualname: str, index: int) -> None:
    _run(qualname, index)


def _public_functions(modname: str) -> set[str]:
    """Names in ``__all__`` and the functions defined in the module without a leading
    underscore."""
    mod = importlib.import_module(modname)
    names = set(getattr(mod, "__all__", ()))
    for n, obj in vars(mod).items():
        if n.startswith("_") or not (inspect.isfunction(obj) or inspect.isclass(obj)):
            continue
        if getattr(obj, "__module__", None) == modname:
            names.add(n)
    return {n for n in names
            if inspect.isfunction(getattr(mod, n)) or inspect.isclass(getattr(mod, n))}


def test_every_enclosure_has_a_definition() -> None:
    missing = []
    for modname in MODULES:
        for n in sorted(_public_functions(modname)):
            q = f"{modname}.{n}"
            if q not in DEFINITIONS and q not in EXEMPT:
                missing.append(q)
    assert not missing, f"enclosure functions without a registered definition: {missing}"
    for q in list(DEFINITIONS) + list(EXEMPT):
        mod, _, name = q.rpartition(".")
        assert callable(getattr(importlib.import_module(mod), name)), q
    assert not set(DEFINITIONS) & set(EXEMPT)
    assert all(len(r) < 100 for r in EXEMPT.values())


def test_completeness_catches_a_missing_definition(monkeypatch: pytest.MonkeyPatch) -> None:
    """The completeness test fails for a new public enclosure without a definition."""
    boxes = importlib.import_module("riemann_tre.certify.boxes")

    def new_bound(x: flint.arb) -> flint.arb:
        return x

    new_bound.__module__ = boxes.__name__
    monkeypatch.setattr(boxes, "new_bound", new_bound, raising=False)
    with pytest.raises(AssertionError, match="new_bound"):
        test_every_enclosure_has_a_definition()


def test_box_count() -> None:
    """At least 10^4 boxes per run (when every property test ran), and every function got
    finite enclosures on a third of its boxes at least (an infinite ball proves nothing)."""
    expected = {(q, DEFINITIONS[q].adaptors[i].label) for q, i in CASES}
    expected -= set(XFAIL)
    if not expected <= DONE:
        pytest.skip("not every property test ran in this session")
    total = sum(BOXES.values())
    print(f"\nboxes checked: {total} ({dict(sorted(BOXES.items()))})")
    assert total >= 10**4, total
    # Boxes that reach a branch point or span decades of a and b have infinite enclosures by
    # design (boxes.h: about half of its abcu boxes, 93 to 99 of 190 depending on hypothesis's
    # sample); the guard asks for a finite enclosure, so a real comparison, on a third of them.
    for q, n in BOXES.items():
        assert 3 * FINITE[q] >= n, (q, FINITE[q], n)
