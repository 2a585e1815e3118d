\\ PARI/GP peer for riemann_tre: F(u) by intnum and the periods of dx/y, x dx/y and omega on
\\ the Weierstrass model. Used by tests/test_known_pari.py (through cypari2); also runs in gp:
\\     gp -q tests/reference/tre_pari.gp
\\ then e.g.  \p 70   tre_F(6/100, -209, 1/60, 3/10, 0, 3/10 - 1/60)   tre_periods(6/100, -209, 1/60)
\\
\\ Paper, Eq. (3): omega = (1/b)(1 - b x) dx / y,  y^2 = P(x) = x (x - be) (1 - x) (x - al),
\\ al = -a/b, be = -c/b. Nothing here uses Carlson's functions.

\\ The density of omega on the real interval where P > 0.
tre_f(x, b, al, be) = (1 - b*x) / (b * sqrt(x*(x - be)*(1 - x)*(x - al)));

\\ int_u^1 g(x) dx for a density g with a square-root singularity at the branch point x = 1
\\ (marker [1, -1/2]) and, if sing != 0, at the lower end u too (marker [u, -1/2]). The
\\ nearest other singular point is d away from u, so the interval is cut at u + d 4^k (k >= 0)
\\ up to 1/2, which keeps every piece's length comparable to its distance from that point.
tre_int(g, u, sing, d) =
{
  my(lo = if(sing, [u, -1/2], u), t = u + d, s, t2);
  if(t >= 1/2, return(intnum(x = lo, [1, -1/2], g(x))));
  s = intnum(x = lo, t, g(x));
  while((t2 = u + 4*(t - u)) < 1/2,
    s += intnum(x = t, t2, g(x));
    t = t2);
  s + intnum(x = t, [1, -1/2], g(x));
}

\\ F(u) = int_u^1 omega (u = max(0, be) with sing = 1 is the complete integral).
tre_F(b, al, be, u, sing, d) = tre_int(x -> tre_f(x, b, al, be), u, sing, d);

\\ int x^k dx / sqrt(P) over the real cycle's interval [max(0, be), 1] (k = 0, 1).
tre_seg(al, be, k) =
  tre_int(x -> x^k / sqrt(x*(x - be)*(1 - x)*(x - al)), max(0, be), 1, abs(be));

\\ The gap integral of |P|^(-1/2) (k = 0) or x |P|^(-1/2) (k = 1) between the roots r1 < r2
\\ (both ends markers; the gap is tiny, so no grid is needed).
tre_gap(al, be, r1, r2, k) =
  intnum(x = [r1, -1/2], [r2, -1/2], x^k / sqrt(-x*(x - be)*(1 - x)*(x - al)));

\\ Weierstrass model. The root x = 0 goes to infinity:  m = al*be,
\\     x = m/T,  y = m H / T^2,   H^2 = (T - m)(T - al)(T - be)
\\ (the roots x = 1, be, al go to T = m, al, be), so that
\\     dx/y = -dT/H,   x dx/y = -m dT/(T H).
\\ E = ellinit([0, a2, 0, a4, a6]) is that cubic; PARI's lattice variable z has dz = dT/(2H),
\\ T = wp(z) - a2/3, H = wp'(z)/2. The pole T = 0 of x dx/y (the two points x = infinity) is
\\ the point (0, H0), H0 = i |m|, with elliptic logarithm z0. From
\\     1/(wp(z) - wp(z0)) = (zeta(z - z0) - zeta(z + z0) + 2 zeta(z0)) / wp'(z0)
\\ and zeta(z + W) = zeta(z) + eta(W) (Legendre), along a cycle of lattice period W:
\\     int dx/y   = -2 W,
\\     int x dx/y = -(2 m / H0) (zeta(z0) W - eta(W) z0)    (mod 2 pi, the residues at x = oo),
\\     int omega  = (1/b) int dx/y - int x dx/y.
\\ Returns [[int dx/y, int x dx/y, int omega] for W = E.omega[1], the same for E.omega[2]].
tre_periods(b, al, be) =
{
  my(m = al*be, E, w, eta, H0, z0, zt, res = vector(2));
  E = ellinit([0, -(m + al + be), 0, m*(al + be) + m, -m^2]);
  w = E.omega; eta = elleta(E);
  H0 = I*abs(m); z0 = ellpointtoz(E, [0, H0]); zt = ellzeta(E, z0);
  for(j = 1, 2,
    my(dxy = -2*w[j], xdxy = -(2*m/H0)*(zt*w[j] - eta[j]*z0));
    res[j] = [dxy, xdxy, dxy/b - xdxy]);
  res;
}

\\ ---------------------------------------------------------------------------------------
\\ h = h1 + h2 of Eq. (5) and Sup. Sec. III (used by generate_pari_reference.py):
\\     h(u) = sqrt(ab) F(u) + ln u,   g(x) = (1 - b x)/sqrt((1 - x)(1 + b x/a)),
\\     d(x) = 1/sqrt(x (x - be)) - 1/x,   h1(u) = int_u^1 d g dx,   h2(u) = int_u^1 (g - 1)/x dx.
\\ d is written without cancellation: d = (r/x)/(s (1 + s)), r = be/x, s = sqrt(1 - r).
\\ ---------------------------------------------------------------------------------------
tre_g(x, a, b) = (1 - b*x) / sqrt((1 - x)*(1 + b*x/a));
tre_d(x, be) = my(r = be/x, s = sqrt(1 - r)); r / (x*s*(1 + s));

\\ The lower end of the domain of h1 and h (u = max(0, be)); h2 is defined down to u = 0.
tre_lo(be) = max(0, be);

tre_h(a, b, c, u) =
{
  my(al = -a/b, be = -c/b, lo = tre_lo(be));
  sqrt(a*b) * tre_F(b, al, be, u, u == lo, if(u == lo, abs(be), u - lo)) + log(u);
}
tre_h1(a, b, c, u) =
{
  my(be = -c/b);
  if(c == 0, return(0));
  tre_int(x -> tre_d(x, be) * tre_g(x, a, b), u, u == be, if(u == be, be, abs(u - tre_lo(be)) + abs(be)));
}
tre_h2(a, b, u) = tre_int(x -> (tre_g(x, a, b) - 1)/x, u, 0, if(u == 0, 1/4, u));

\\ Their derivatives in closed form: h' = 1/u - sqrt(ab) times the density of omega,
\\ h1' = -d g, h2' = -(g - 1)/u.
tre_dh(w, a, b, c, u) =
{
  my(al = -a/b, be = -c/b);
  if(w == "h", 1/u - sqrt(a*b) * tre_f(u, b, al, be),
     w == "h1", -tre_d(u, be) * tre_g(u, a, b),
     -(tre_g(u, a, b) - 1)/u);
}
tre_val(w, a, b, c, u) =
{
  if(w == "h", if(c == 0 && u == 0, tre_h2(a, b, 0), tre_h(a, b, c, u)),
     w == "h1", tre_h1(a, b, c, u), tre_h2(a, b, u));
}

\\ sup |w| over the interval with ends lo = |be| (0 on c = 0) and u0, ends included as limits:
\\ the candidates are the two ends and the zeros of w' (closed form), found as sign changes on
\\ n points u = lo + (u0 - lo) t, t log-spaced in [1e-15, 1], then solve(). Returns
\\ [sup, signed value, location, kind] with kind 0 = lower end, 1 = interior, 2 = upper end.
tre_sup(w, a, b, c, u0, n) =
{
  my(be = -c/b, lo = abs(be), cand, ts, us, ds, best, v, r);
  cand = List([[lo, 0], [u0, 2]]);
  us = vector(n, i, lo + (u0 - lo) * 10^(-15 + 15*(i - 1)/(n - 1)));
  ds = vector(n, i, tre_dh(w, a, b, c, us[i]));
  for(i = 1, n - 1,
    if(sign(ds[i]) * sign(ds[i + 1]) < 0,
      r = solve(u = us[i], us[i + 1], tre_dh(w, a, b, c, u));
      listput(cand, [r, 1])));
  best = [-1, 0, 0, 0];
  for(j = 1, #cand,
    v = tre_val(w, a, b, c, cand[j][1]);
    if(abs(v) > best[1], best = [abs(v), v, cand[j][1], cand[j][2]]));
  best;
}

\\ max of f (signed) over [lo, hi]: the ends (lo only if lo_ok) and the zeros of f' (derivnum)
\\ found as sign changes on n points lo + (hi - lo) t, t log-spaced in [1e-15, 1], then solve().
\\ Returns [max, location, kind] with kind as in tre_sup.
tre_maxf(f, lo, hi, lo_ok, n) =
{
  my(us, ds, cand = List([[hi, 2]]), best = [-oo, 0, 0], v, r);
  if(lo_ok, listput(cand, [lo, 0]));
  us = vector(n, i, lo + (hi - lo) * 10^(-15 + 15*(i - 1)/(n - 1)));
  ds = vector(n, i, derivnum(x = us[i], f(x)));
  for(i = 1, n - 1,
    if(sign(ds[i]) > 0 && sign(ds[i + 1]) < 0,
      r = solve(u = us[i], us[i + 1], derivnum(x = u, f(x)));
      listput(cand, [r, 1])));
  for(j = 1, #cand, v = f(cand[j][1]); if(v > best[1], best = [v, cand[j][1], cand[j][2]]));
  best;
}
