"""Certified verdicts: interval enclosures on boxes, branch and bound, certificates.

Layers (each imports only the ones above it):

* :mod:`~riemann_tre.certify.boxes` -- exact rational boxes and Arb enclosures of
  :math:`F`, :math:`h`, :math:`h'`, :math:`g`, :math:`M(u_0)` valid over a whole box;
* :mod:`~riemann_tre.certify.inequalities` -- the paper's inequalities as charts
  (normalised coordinates) with an enclosure of the quantity that must be negative;
* :mod:`~riemann_tre.certify.bnb` -- :func:`~riemann_tre.certify.bnb.prove` (branch and bound)
  and :func:`~riemann_tre.certify.bnb.newton_u_s` (interval Newton for :math:`u_S`);
* :mod:`~riemann_tre.certify.certificate` -- the JSON certificate and :class:`Certificate`;
* :mod:`~riemann_tre.certify.checker` -- the small independent re-checker (exit 0 / 3 / 2);
* :mod:`~riemann_tre.certify.cli` -- ``prove`` and ``verify`` command functions.
"""
