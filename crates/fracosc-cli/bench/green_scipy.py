#!/usr/bin/env python3
"""The scipy baseline of `fracosc green`: G(t) of m y'' + c D^alpha y + k y by poles + branch
cut, written the way a scipy user would: the zero s1 of P(s) = m s^2 + c s^alpha + k by
scipy.optimize.root from the undamped estimate, G = 2 Re[e^{s1 t}/P'(s1)] plus
(1/pi) int_0^inf e^{-r t} K(r) dr with K = c r^alpha sin(alpha pi)/|m r^2 + c r^alpha
e^{i alpha pi} + k|^2 by scipy.integrate.quad (split at |s1|, epsabs 0, epsrel 1e-13).

    green_scipy.py M C K ALPHA T_FILE   -> prints the computation time (s) and a checksum;
                                           writes t,G to stdout with --print.
Used by crates/fracosc-cli/bench/whole_process.sh; not part of the tests.
"""
import math
import sys
import time

import numpy as np
from scipy import integrate, optimize


def green(m, c, k, alpha, ts):
    def p(s):
        return m * s * s + c * s**alpha + k

    def dp(s):
        return 2 * m * s + c * alpha * s ** (alpha - 1)

    w0 = math.sqrt(k / m)
    sol = optimize.root(
        lambda v: [p(complex(*v)).real, p(complex(*v)).imag],
        [-0.1 * w0, w0],
        tol=1e-15,
    )
    s1 = complex(*sol.x)
    res = 1 / dp(s1)
    sa = math.sin(alpha * math.pi)
    ea = complex(math.cos(alpha * math.pi), sa)

    def kcut(r, t):
        q = m * r * r + c * r**alpha * ea + k
        return math.exp(-r * t) * c * r**alpha * sa / (q.real**2 + q.imag**2)

    split = abs(s1)
    out = np.empty(len(ts))
    for i, t in enumerate(ts):
        a, _ = integrate.quad(kcut, 0, split, args=(t,), epsabs=0, epsrel=1e-13, limit=200)
        b, _ = integrate.quad(kcut, split, np.inf, args=(t,), epsabs=0, epsrel=1e-13, limit=200)
        out[i] = 2 * (res * np.exp(s1 * t)).real + (a + b) / math.pi
    return out


def main():
    m, c, k, alpha = (float(eval(x, {"pi": math.pi})) for x in sys.argv[1:5])
    ts = np.loadtxt(sys.argv[5])
    t0 = time.process_time()
    g = green(m, c, k, alpha, ts)
    dt = time.process_time() - t0
    if "--print" in sys.argv:
        print("t,G")
        for t, v in zip(ts, g):
            print(f"{float(t)!r},{float(v)!r}")
    else:
        print(f"{dt:.3f} s CPU for {len(ts)} t; checksum {g.sum():.15e}")


if __name__ == "__main__":
    main()
