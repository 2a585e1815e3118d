"""The public surface of ``riemann_tre``: what ``__init__`` exports, the signatures of the front
door, and what importing it costs (no sympy, matplotlib, scipy or paper_checks)."""

from __future__ import annotations

import inspect
import json
import subprocess
import sys
from pathlib import Path

import pytest

import riemann_tre
from riemann_tre import api

ROOT = Path(__file__).resolve().parent.parent

EXPORTS = [
    "Body",
    "BranchPointError",
    "ConvergenceError",
    "DomainError",
    "NoSolutionError",
    "ParameterError",
    "Parameters",
    "PrecisionError",
    "Result",
    "RiemannTREError",
    "Surface",
    "__version__",
    "open_sweep",
]

# A change here is a change of the public API: update the docs and the notebooks with it.
SIGNATURES = {
    "Surface": "(a: 'Any', b: 'Any' = None, c: 'Any' = 0) -> 'None'",
    "Surface.F": "(self, u: 'Any', *, dps: 'int | None' = None) -> 'Result'",
    "Surface.delta_phi": "(self, eps: 'Any', *, dps: 'int | None' = None) -> 'Result'",
    "Surface.integrate": "(self, path: 'Path | Piece | Chain', sheet: 'int' = 1, *, "
                         "form: 'str | Form' = 'omega', dps: 'int | None' = None) -> 'Result'",
    "Surface.cycle": "(self, name: 'CycleName' = 'delta', u: 'Any' = None) -> 'Cycle'",
    "Surface.period": "(self, cycle: 'CycleName | Cycle' = 'delta', *, dps: 'int | None' = "
                      "None, method: 'PeriodMethod | None' = None, u: 'Any' = None) -> 'Result'",
    "Surface.checked_period": "(self, cycle: \"Literal['delta', 'delta-tilde', 'sigma']\" = "
                              "'delta', *, radius: 'Any' = None, dps: 'int | None' = None) -> "
                              "'Period'",
    "Surface.basis": "(self, *, dps: 'int | None' = None) -> 'PeriodBasis'",
    "Surface.residue": "(self, at: \"Literal['0', 'inf']\" = '0', *, dps: 'int | None' = None)"
                       " -> 'Residue'",
    "Surface.continuation": "(self, radius: 'Any' = None, turns: 'int' = 1, *, dps: 'int | None'"
                            " = None) -> 'Continuation'",
    "Surface.hbound": "(self, u0: 'Any' = '0.5', *, grid: 'int' = 33, dps: 'int | None' = None)"
                      " -> 'HBound'",
    "Surface.k": "(self, *, dps: 'int | None' = None) -> 'Result'",
    "Surface.residues": "(self, *, dps: 'int | None' = None) -> 'ResidueSum'",
    "Surface.u_loop": "(self, radius: 'Any' = None, turns: 'int' = 1, *, dps: 'int | None' = "
                      "None) -> 'ULoop'",
    "Surface.c_loop": "(self, steps: 'int' = 12, *, radius: 'Any' = None, dps: 'int | None' = "
                      "None) -> 'CLoop'",
    "Surface.h": "(self, u: 'Any', *, dps: 'int | None' = None) -> 'Result'",
    "Surface.twist": "(self, *, dps: 'int | None' = None) -> 'Twist'",
    "Surface.krawczyk": "(self, problem: 'str', *, dps: 'int' = 30, **params: 'Any') -> 'Any'",
    "Surface.flip": "(self, *, dps: 'int | None' = None) -> 'Flip'",
    "Surface.monster": "(self, *, dps: 'int | None' = None) -> 'MonsterFlip'",
    "Surface.plot": "(self, u: 'Any' = None, ax: 'Axes | None' = None, *, orientation: "
                    "\"Literal['vertical', 'horizontal']\" = 'horizontal', **kw: 'Any') -> 'Axes'",
    "Surface.with_c": "(self, c: 'Any') -> 'Surface'",
    "Surface.default_u": "(self) -> 'str'",
    "Surface.h1": "(self, u: 'Any', *, dps: 'int | None' = None) -> 'Result'",
    "Surface.h2": "(self, u: 'Any', *, dps: 'int | None' = None) -> 'Result'",
    "Surface.scan_h": "(self, u0: 'Any' = '0.5', *, grid: 'int' = 33, dps: 'int | None' = None)"
                      " -> 'BoundScan'",
    "Surface.prove": "(self, claim: 'str', *, u: 'tuple[Any, Any] | None' = None, "
                     "whole_c_range: 'bool' = False, max_leaves: 'int' = 20000, **region: 'Any')"
                     " -> 'Certificate'",
    "Surface.picture": "(self, u: 'Any' = None, dpi: 'int' = 80) -> 'Picture'",
    "Surface.plot_png": "(self, u: 'Any' = None, dpi: 'int' = 80) -> 'bytes'",
    "Surface.plot_sheets": "(self, n: 'int' = 61) -> 'Any'",
    "Surface.plot_domain": "(self, n: 'int' = 300) -> 'Any'",
    "Surface.default_radius": "(self, cycle: 'CycleName' = 'delta') -> 'str'",
    "Body": "(inertia: 'Sequence[Any] | mechanics.Body', momentum: 'Sequence[Any] | None' = "
            "None, *, omega: 'Sequence[Any] | None' = None, name: 'str | None' = None) -> 'None'",
    "Body.surface": "(self, c: 'Any' = None) -> 'Surface'",
    "Body.period": "(self, *, dps: 'int | None' = None) -> 'PeriodResult'",
    "Body.from_cuboid": "(h: 'Any', l: 'Any', L: 'Any', mass: 'Any' = 1, *, momentum: "
                        "'Sequence[Any] | None' = None, omega: 'Sequence[Any] | None' = None, "
                        "name: 'str | None' = None) -> 'Body'",
    "Body.named": "(name: 'str', *, momentum: 'Sequence[Any] | None' = None, omega: "
                  "'Sequence[Any] | None' = None) -> 'Body'",
    "Body.from_ab": "(a: 'Any', b: 'Any', *, name: 'str | None' = None) -> 'Body'",
    "Body.with_state": "(self, momentum: 'Sequence[Any] | None' = None, *, omega: "
                       "'Sequence[Any] | None' = None) -> 'Body'",
    "Body.angular_momentum": "(self) -> 'tuple[Fraction, Fraction, Fraction]'",
    "Parameters": "(a_in: 'Any', b_in: 'Any', c_in: 'Any' = 0) -> None",
    # extra=None is a new empty dict, as the dataclass's default factory made it (issue 23:
    # Result is built straight into its dict)
    "Result": "(value: 'Any', error: 'Any', dps: 'int', method: 'str', rigorous: 'bool' = "
              "False, extra: 'dict[str, Any] | None' = None) -> 'None'",
}

PROPERTIES = {
    "Surface": ["a", "ab", "alpha", "b", "beta", "branch_points", "c", "cuts", "regime"],
    "Body": ["a", "ab", "axes", "b", "c", "moments", "name", "physical", "regime"],
}


def test_all_is_pinned():
    assert sorted(riemann_tre.__all__) == EXPORTS
    for name in EXPORTS:
        assert getattr(riemann_tre, name) is not None
    assert set(EXPORTS) <= set(dir(riemann_tre))


def test_dir_shows_the_public_names_only():
    """Issue 21: ``dir(riemann_tre)`` listed ``TYPE_CHECKING``, ``annotations`` and ``Any``. It
    lists ``__all__`` and the subpackages already imported, nothing else (checked in a fresh
    interpreter, where only the core is loaded)."""
    probe = ("import json, riemann_tre; d = dir(riemann_tre); riemann_tre.Surface; "
             "print(json.dumps([d, dir(riemann_tre)]))")
    r = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, cwd=ROOT,
                       timeout=120, stdin=subprocess.DEVNULL)
    assert r.returncode == 0, r.stderr[-2000:]
    before, after = json.loads(r.stdout.strip().splitlines()[-1])
    subpackages = {p.name for p in (ROOT / "riemann_tre").iterdir()
                   if (p / "__init__.py").exists() or p.suffix == ".py"} - {"__init__.py"}
    subpackages = {n.removesuffix(".py") for n in subpackages}
    for names in (before, after):
        extra = set(names) - set(EXPORTS)
        assert extra <= subpackages, extra  # no helper such as Any, TYPE_CHECKING, annotations
        assert set(EXPORTS) <= set(names)
    assert "api" in after  # Surface loaded the front door, which dir() now shows


def test_front_door_objects_are_the_api_ones():
    assert riemann_tre.Surface is api.Surface and riemann_tre.Body is api.Body
    with pytest.raises(AttributeError, match="no attribute 'Nope'"):
        riemann_tre.Nope  # noqa: B018


def test_errors_share_the_base_class():
    for name in EXPORTS:
        obj = getattr(riemann_tre, name)
        if name.endswith("Error"):
            assert issubclass(obj, riemann_tre.RiemannTREError)


@pytest.mark.parametrize("qualname", sorted(SIGNATURES))
def test_public_signature(qualname):
    owner, _, attr = qualname.partition(".")
    obj = getattr(riemann_tre, owner)
    if attr:
        obj = inspect.getattr_static(obj, attr)
        if isinstance(obj, classmethod):
            obj = obj.__func__
            sig = inspect.signature(obj)
            sig = sig.replace(parameters=list(sig.parameters.values())[1:])
            assert str(sig) == SIGNATURES[qualname]
            return
    assert str(inspect.signature(obj)) == SIGNATURES[qualname]


@pytest.mark.parametrize("owner", sorted(PROPERTIES))
def test_every_public_method_is_pinned(owner):
    cls = getattr(riemann_tre, owner)
    methods = {f"{owner}.{n}" for n, v in vars(cls).items()
               if not n.startswith("_") and isinstance(v, classmethod | staticmethod)
               or (not n.startswith("_") and inspect.isfunction(v))}
    assert methods == {k for k in SIGNATURES if k.startswith(owner + ".")}


@pytest.mark.parametrize("owner", sorted(PROPERTIES))
def test_public_properties(owner):
    cls = getattr(riemann_tre, owner)
    props = sorted(n for n, v in vars(cls).items() if isinstance(v, property))
    assert props == PROPERTIES[owner]


_PROBE = """
import json, sys, time
t = time.perf_counter()
import riemann_tre
t_import = time.perf_counter() - t
bare = sorted(m for m in sys.modules if m.split(".")[0] in ("paper_checks", "sympy", "matplotlib",
                                                          "scipy"))
from riemann_tre import Body, Surface
s = Surface("12.54", "0.06", "-1e-3")
s.F("0.3", dps=20), s.period("delta", dps=20), s.cycle("sigma"), s._repr_html_()
Body((3, 2, 1), momentum=(1, "0.2", "0.1")).surface()
used = sorted(m for m in sys.modules if m.split(".")[0] in ("paper_checks", "sympy", "matplotlib",
                                                          "scipy"))
print(json.dumps({"bare": bare, "used": used, "seconds": t_import}))
"""


def test_import_is_light():
    """``import riemann_tre`` (and a first computation through Surface) loads neither the paper
    (paper_checks) nor sympy, matplotlib or scipy. Run in a fresh interpreter, so that the
    modules this test session already holds do not count. (The start-up time is printed by
    ``pytest -s`` for the record; it is not asserted: the machine's load decides it.)"""
    r = subprocess.run([sys.executable, "-c", _PROBE], capture_output=True, text=True,
                       cwd=ROOT, timeout=120, stdin=subprocess.DEVNULL)
    assert r.returncode == 0, r.stderr[-2000:]
    out = json.loads(r.stdout.strip().splitlines()[-1])
    assert out["bare"] == []
    assert out["used"] == []
    print(f"import riemann_tre: {out['seconds']:.3f} s")


def test_package_docstring_example():
    """The example of ``riemann_tre.__doc__`` (tests/test_doctests.py walks the submodules)."""
    import doctest

    res = doctest.testmod(riemann_tre, optionflags=doctest.ELLIPSIS)
    assert res.attempted > 0 and res.failed == 0
