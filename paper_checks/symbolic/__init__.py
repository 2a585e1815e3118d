"""The paper's closed-form identities and inequalities, decided exactly by sympy.

:data:`~paper_checks.symbolic.SYMBOLIC_CLAIMS` maps each name to its check (``name -> check()``, a
:class:`~riemann_tre.claims.Verdict`), in the order of the paper; several registered claims of
``riemann-tre check`` are built on them. :func:`run_all` runs them all.
"""

from __future__ import annotations

from collections.abc import Callable

from riemann_tre.claims import Verdict

from ._common import brief, conclude
from .main_text import (
    check_antiderivative,
    check_change_of_variables,
    check_dzhanibekov_g,
    check_k_series_leading_coefficient,
    check_monster_change_of_variables,
    check_monster_flip_integral,
    check_residues_c0,
    check_two_branch_identity,
)
from .sup2 import check_euler_reduction, check_reduced_phase_space_saddles
from .sup3 import (
    check_delta_tilde_zero,
    check_h1_intermediate_bound,
    check_h2_majorant_integral,
    check_h_prime_formula,
    check_h_prime_t_bound,
    check_lemma_k_holomorphic,
    check_r_sign_equivalence,
    check_t_limit_and_monotone,
    check_theorem1_upper_bound,
)

#: name -> check (a :class:`~riemann_tre.claims.Verdict`), in the order of the paper.
SYMBOLIC_CLAIMS: dict[str, Callable[[], Verdict]] = {
    "antiderivative": check_antiderivative,
    "two_branch_identity": check_two_branch_identity,
    "h2_majorant_integral": check_h2_majorant_integral,
    "h_prime_formula": check_h_prime_formula,
    "t_limit_and_monotone": check_t_limit_and_monotone,
    "r_sign_equivalence": check_r_sign_equivalence,
    "change_of_variables": check_change_of_variables,
    "dzhanibekov_g": check_dzhanibekov_g,
    "monster_change_of_variables": check_monster_change_of_variables,
    "monster_flip_integral": check_monster_flip_integral,
    "residues_c0": check_residues_c0,
    "k_series_leading_coefficient": check_k_series_leading_coefficient,
    "delta_tilde_zero": check_delta_tilde_zero,
    "euler_reduction": check_euler_reduction,
    "reduced_phase_space_saddles": check_reduced_phase_space_saddles,
    # statements found to be wrong in the paper
    "h_prime_t_bound": check_h_prime_t_bound,
    "theorem1_upper_bound": check_theorem1_upper_bound,
    "h1_intermediate_bound": check_h1_intermediate_bound,
    # the Lemma of Sup. Sec. III holds for 0 < c <= b only (the disc contains v = 1 beyond)
    "lemma_k_holomorphic": check_lemma_k_holomorphic,
}


def run_all() -> list[Verdict]:
    """Run every check of :data:`~paper_checks.symbolic.SYMBOLIC_CLAIMS` in order."""
    return [func() for func in SYMBOLIC_CLAIMS.values()]


__all__ = [
    "SYMBOLIC_CLAIMS",
    "brief",
    "conclude",
    "run_all",
    "check_antiderivative",
    "check_delta_tilde_zero",
    "check_change_of_variables",
    "check_dzhanibekov_g",
    "check_euler_reduction",
    "check_monster_change_of_variables",
    "check_reduced_phase_space_saddles",
    "check_h1_intermediate_bound",
    "check_lemma_k_holomorphic",
    "check_h2_majorant_integral",
    "check_h_prime_formula",
    "check_h_prime_t_bound",
    "check_k_series_leading_coefficient",
    "check_monster_flip_integral",
    "check_r_sign_equivalence",
    "check_residues_c0",
    "check_t_limit_and_monotone",
    "check_theorem1_upper_bound",
    "check_two_branch_identity",
]
