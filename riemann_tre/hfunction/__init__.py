"""The h-function of Sup. Sec. III and its bounds.

- :mod:`.h`: :math:`h = \\sqrt{ab}F + \\ln u` by Carlson (rigorous), :math:`h_1`, :math:`h_2` by
  quadrature, :math:`h'`, the kernel integral :math:`\\int_u^1 d`;
- :mod:`.bounds`: the bounds :math:`M(u_0)`, :math:`m`, the bounds on :math:`h_1`, :math:`h_2`
  (Arb), a proven replacement of the :math:`h_1` bound, the pointwise :math:`h_2` majorant;
- :mod:`.scan`: located suprema over :math:`]|\\beta|, u_0[`, scans against the bounds, thresholds
  in :math:`ab`.

The package imports none of them (``scan`` needs scipy); import the module you use.
"""
