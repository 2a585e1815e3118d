"""Symbolic (sympy) mathematics: no paper statement lives here.

- :mod:`.prover`: a generic exact prover (identities, signs, limits; proven / not proven /
  undecided, numerics never upgrade);
- :mod:`.curve`: the curve :math:`y^2 = x(x-\\beta)(1-x)(x-\\alpha)` and the form
  :math:`\\omega` of Eq. (3) in sympy symbols;
- :mod:`.series`: the Laurent series of :math:`k(\\beta) = \\operatorname{Res}_{x=0}\\omega`.

The paper's symbolic claims, built on these, are in ``paper_checks.symbolic``.
"""
