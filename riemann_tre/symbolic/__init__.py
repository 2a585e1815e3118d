"""Symbolic (sympy) reductions and series."""
