#!/usr/bin/env python3
"""Independent values of L^-1[s^d / (m s^2 + c s^alpha + k)](t) for 1 < alpha < 2.

Computed with mpmath only (no code of this project): Talbot inversion
(mpmath.invertlaplace, method='talbot'). The default contour shrinks like 1/t and misses
the complex poles at large t, so the degree M is chosen to let the contour reach beyond
every zero (|s| <= s+, the positive root of m s^2 = c s^alpha + k): M >= 3 s+ t, with
mp.dps = 40 + M/5 for the growth of e^{st} along it (points with M > 600 are left out:
too slow here). Each value is computed twice, with
(M, dps) and (1.3 M, dps + 15), and kept only where the two agree to 32 significant digits.
d = -1 (IntegralG), 0 (G), 1 (DG), alpha - 1 (CaputoH).

Run: python3 gen_alpha_1_2.py > alpha_1_2.json   (mpmath 1.3)
"""
import json
import sys
import math
import mpmath as mp

CASES = [
    # m, c, k, alpha (as exact decimal strings)
    ("1", "1", "1", "1.5"),       # Bagley-Torvik
    ("1", "20", "400", "1.25"),
    ("1", "0.5", "4", "1.75"),
    ("2", "3", "0.5", "1.1"),
    ("1", "1", "100", "1.9"),
    ("0.5", "10", "1", "1.5"),   # s+ = 400: only t <= 0.4 fit the degree cap
    ("1", "2", "0", "1.5"),       # k = 0
    ("1", "1", "1", "1.99"),
    ("1", "1", "1", "1.01"),
    ("1", "0.1", "1", "1.333"),
]
TIMES = ["0.1", "0.5", "1", "2.5", "5", "10", "20", "50"]
KERNELS = [("IntegralG", -1), ("G", 0), ("DG", 1), ("CaputoH", None)]


def s_plus(m, c, k, a):
    """Bisection for m x^2 = c x^a + k (increasing past its root)."""
    with mp.workdps(30):
        m, c, k, a = (mp.mpf(x) for x in (m, c, k, a))
        g = lambda x: m * x * x - c * x ** a - k
        lo, hi = mp.mpf("1e-30"), mp.mpf(1)
        while g(hi) < 0:
            hi *= 2
        for _ in range(200):
            mid = (lo + hi) / 2
            if g(mid) > 0:
                hi = mid
            else:
                lo = mid
        return float(hi)


def value(m, c, k, a, d, t, degree, dps):
    with mp.workdps(dps):
        m, c, k, a, t = (mp.mpf(x) for x in (m, c, k, a, t))
        dd = a - 1 if d is None else mp.mpf(d)
        f = lambda s: s ** dd / (m * s * s + c * s ** a + k)
        return mp.invertlaplace(f, t, method="talbot", degree=degree)


out = []
for (m, c, k, a) in CASES:
    sp = s_plus(m, c, k, a)
    for name, d in KERNELS:
        for t in TIMES:
            deg = max(60, math.ceil(3 * sp * float(t)))
            if deg > 600:
                continue
            dps = 40 + deg // 5
            v1 = value(m, c, k, a, d, t, deg, dps)
            v2 = value(m, c, k, a, d, t, math.ceil(1.3 * deg), dps + 15)
            with mp.workdps(60):
                if v2 == 0 or abs(v1 - v2) > mp.mpf(10) ** -32 * abs(v2):
                    continue
            out.append({"m": m, "c": c, "k": k, "alpha": a, "kernel": name, "t": t,
                        "value": mp.nstr(v2, 32)})
            print(json.dumps(out[-1]), file=sys.stderr, flush=True)
print(json.dumps({"generator": "gen_alpha_1_2.py (mpmath %s, Talbot with a contour beyond the zeros, two degrees)" % mp.__version__,
                  "values": out}, indent=1))
