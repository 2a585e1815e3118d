"""The two-sheet Riemann surface of omega: parameters, curve, paths, sheets, cycles."""
