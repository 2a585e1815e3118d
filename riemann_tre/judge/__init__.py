"""The independent checker of proof certificates (issue 19: a proof survives a bug in the
prover).

Its trusted base is this subpackage, python-flint (Arb) and the Python standard library: it
imports nothing else (an import-linter contract and ``tests/test_judge.py`` enforce it), and
in particular no module of :mod:`riemann_tre.certify`, whose enclosures are the search. Every
quantity is stated once, in :mod:`.omega`, from its definition in the paper, and enclosed by
Arb's rigorous ``acb.integral`` with ball parameters.

>>> from riemann_tre.judge import check_file  # doctest: +SKIP
"""

from riemann_tre.judge.verify import FAILS, MALFORMED, OK, Verdict, check, check_file

__all__ = ["FAILS", "MALFORMED", "OK", "Verdict", "check", "check_file"]
