"""Integrals of omega: quadrature, Carlson/AGM closed forms, periods, residues, monodromy, roots."""
