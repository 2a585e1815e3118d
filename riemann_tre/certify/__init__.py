"""Certified verdicts: interval enclosures on boxes, branch and bound, certificates.

Layers (each imports only the ones above it):

* :mod:`~riemann_tre.certify.boxes` -- exact rational boxes and Arb enclosures of
  :math:`F`, :math:`h`, :math:`h'`, :math:`g`, :math:`M(u_0)` valid over a whole box;
* :mod:`~riemann_tre.certify.inequalities` -- the paper's inequalities as charts
  (normalised coordinates) with an enclosure of the quantity that must be negative;
* :mod:`~riemann_tre.certify.bnb` -- :func:`~riemann_tre.certify.bnb.prove` (branch and bound)
  and :func:`~riemann_tre.certify.newton.newton_u_s` (interval Newton for :math:`u_S`);
* :mod:`~riemann_tre.certify.certificate` -- the JSON certificate and
  :class:`~riemann_tre.certify.certificate.Certificate`;
* :mod:`~riemann_tre.certify.checker` -- the small independent re-checker (exit 0 / 3 / 2);
* :mod:`~riemann_tre.certify.cli` -- ``prove`` and ``verify`` command functions;
* :mod:`~riemann_tre.certify.api` -- :func:`~riemann_tre.certify.api.prove_claim`, one call
  from ``(a, b, c)`` to a :class:`~riemann_tre.certify.certificate.Certificate`.

Nothing here imports :mod:`paper_checks`; the claims of the paper that use these proofs live in
``paper_checks/claims_certified.py``.
"""
