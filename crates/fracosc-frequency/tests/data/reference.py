"""Independent reference values for fracosc-frequency, computed with mpmath outside the
library: H(i omega) from its definition, resonance by findroot on mpmath's numerical
derivative of |P|^2, stationary variances by mpmath quad, and the variances from rest by
quad of G^2 with G from the poles + branch-cut formula evaluated in mpmath.

Run: python3 reference.py > frequency.json   (mpmath 1.3; takes a few minutes)
Parameters are f64 values, read exactly (mpf(float)).
"""
import json, math, sys
from mpmath import mp, mpf, mpc, quad, findroot, diff, sin, cos, pi, exp, sqrt, atan2, inf, re, im, fabs

mp.dps = 40

SETS = [
    dict(m=1.0, c=20.0, k=400.0, alpha=math.pi / 4),
    dict(m=1.0, c=0.05, k=1.0, alpha=0.3),
    dict(m=2.0, c=0.5, k=3.0, alpha=1.5),
    dict(m=1.0, c=1.0, k=0.0, alpha=0.4),
    dict(m=1.5, c=0.1, k=2.0, alpha=1.9),
    dict(m=1.0, c=0.2, k=1.0, alpha=1.0),
    dict(m=1.0, c=1.0, k=4.0, alpha=0.5),
]
OMEGAS = [1e-3, 0.01, 0.1, 0.5, 0.9, 1.0, 1.1, 1.5, 2.0, 5.0, 10.0, 19.0, 20.0, 21.0, 50.0, 100.0, 1e3]


def s(x):
    return mp.nstr(x, 35, min_fixed=1, max_fixed=0) if x != 0 else "0"


def P(p, w):
    m, c, k, a = (mpf(p[n]) for n in ("m", "c", "k", "alpha"))
    return k - m * w**2 + c * w**a * (cos(a * pi / 2) + 1j * sin(a * pi / 2))


def Q(p, w):
    z = P(p, w)
    return re(z) ** 2 + im(z) ** 2


def bisect(g, a, b):
    """Root of g in [a, b] (opposite signs) by bisection to 1e-36 relative."""
    ga = g(a)
    for _ in range(400):
        c = (a + b) / 2
        gc = g(c)
        if (gc > 0) == (ga > 0):
            a, ga = c, gc
        else:
            b = c
        if b - a < mpf(10) ** -37 * b:
            break
    return (a + b) / 2


def peak(p, power=0):
    """Interior maximum of w^power/|P|, located by sampling (to start) and findroot."""
    f = lambda w: Q(p, w) / w ** (2 * power)
    grid = [mpf(10) ** (mpf(i) / 100) for i in range(-300, 301)]
    vals = [f(w) for w in grid]
    best = None
    for i in range(1, len(grid) - 1):
        if vals[i] < vals[i - 1] and vals[i] < vals[i + 1]:
            best = i
    if best is None:
        return None
    wp = findroot(lambda w: diff(f, w), grid[best], tol=mpf(10) ** -35)
    fp = f(wp)
    out = dict(omega_peak=s(wp), abs_peak=s(1 / sqrt(fp)))
    g = lambda w: f(w) - 2 * fp
    # the nearest half-power crossings on each side, bracketed on the grid
    lo = hi = None
    for i in range(best, 0, -1):
        if g(grid[i - 1]) > 0:
            lo = bisect(g, grid[i - 1], min(grid[i], wp))
            break
    for i in range(best, len(grid) - 1):
        if g(grid[i + 1]) > 0:
            hi = bisect(g, max(grid[i], wp), grid[i + 1])
            break
    out["half_power_low"] = s(lo) if lo is not None else None
    out["half_power_high"] = s(hi) if hi is not None else None
    if power == 0:
        m, c, k, a = (mpf(p[n]) for n in ("m", "c", "k", "alpha"))
        keq = k + c * wp**a * cos(a * pi / 2)
        ceq = c * wp ** (a - 1) * sin(a * pi / 2)
        out["zeta_eq"] = s(ceq / (2 * sqrt(m * keq))) if keq > 0 else None
    return out


def variance(p, S, j, breaks):
    """2 int_0^inf w^j S(w) / Q(w) dw, split at the breakpoints. With k = 0 the integrand
    has a power singularity at 0; w = x^5 removes it."""
    f = lambda w: 2 * w**j * S(w) / Q(p, w)
    if p["k"] == 0:
        g = lambda x: f(x**5) * 5 * x**4
        pts = [mpf(0)] + sorted(mpf(b) ** (mpf(1) / 5) for b in breaks) + [inf]
        return quad(g, pts, maxdegree=10)
    pts = [mpf(0)] + sorted(mpf(b) for b in breaks) + [inf]
    return quad(f, pts, maxdegree=10)


def kt(s0, wg, zg):
    s0, wg, zg = mpf(s0), mpf(wg), mpf(zg)
    return lambda w: s0 * (wg**4 + 4 * zg**2 * wg**2 * w**2) / ((wg**2 - w**2) ** 2 + 4 * zg**2 * wg**2 * w**2)


def green_fns(p):
    """G and G' from the pole pair plus the branch cut (mpmath)."""
    m, c, k, a = (mpf(p[n]) for n in ("m", "c", "k", "alpha"))
    Ps = lambda z: m * z**2 + c * z**a + k
    dPs = lambda z: 2 * m * z + c * a * z ** (a - 1)
    z0 = sqrt(k / m) * 1j if k > 0 else mpc(-0.1, 1)
    z0 = mpc(-c / (2 * m) * 0.5, im(z0) if im(z0) != 0 else 1)
    s1 = findroot(Ps, z0)
    K = lambda r: c * r**a * sin(a * pi) / fabs(m * r**2 + c * r**a * exp(1j * a * pi) + k) ** 2 / pi

    def G(t, d):
        pole = 2 * re(s1**d * exp(s1 * t) / dPs(s1))
        cut = quad(lambda r: (-r) ** d * exp(-r * t) * K(r), [0, 1, 10, 100, inf])
        return pole + cut

    return G


def main():
    out = dict(generator="crates/fracosc-frequency/tests/data/reference.py", mpmath_dps=mp.dps, sets=[])
    for p in SETS:
        print('set', p, file=sys.stderr, flush=True)
        e = dict(p)
        pts = []
        for w in OMEGAS:
            h = 1 / P(p, mpf(w))
            pts.append(dict(omega=w, re=s(re(h)), im=s(im(h)), abs=s(abs(h)), phase=s(-atan2(im(P(p, mpf(w))), re(P(p, mpf(w)))))))
        e["frf"] = pts
        e["resonance"] = {name: peak(p, pw) for name, pw in (("displacement", 0), ("velocity", 1), ("acceleration", 2))}
        r = e["resonance"]["displacement"]
        breaks = [float(r["omega_peak"]), float(r["half_power_low"] or r["omega_peak"]) , float(r["half_power_high"] or r["omega_peak"])] if r else []
        breaks += [math.sqrt(p["k"] / p["m"])] if p["k"] > 0 else []
        breaks += [1.0]
        breaks = sorted(set(b for b in breaks if b > 0))
        mp.dps = 30
        white = lambda w: mpf(1)
        v = dict()
        if p["k"] > 0 or 2 * p["alpha"] < 1:
            v["white"] = dict(s0=1.0, sigma2_y=s(variance(p, white, 0, breaks)), sigma2_ydot=s(variance(p, white, 2, breaks)) if (p["k"] > 0 or 2 - 2 * p["alpha"] > -1) else None)
        ktf = kt(0.5, 15.6, 0.6)
        m2 = mpf(p["m"]) ** 2
        v["kanai_tajimi"] = dict(s0=0.5, omega_g=15.6, zeta_g=0.6,
                                 sigma2_y=s(variance(p, lambda w: m2 * ktf(w), 0, breaks + [15.6])) if (p["k"] > 0 or 2 * p["alpha"] < 1) else None,
                                 sigma2_ydot=s(variance(p, lambda w: m2 * ktf(w), 2, breaks + [15.6])))
        e["stationary"] = v
        mp.dps = 40
        out["sets"].append(e)
    # variances from rest, white noise S0 = 1, two sets with 0 < alpha < 1
    mp.dps = 20
    rest = []
    for p in (SETS[6],):
        print('from rest', p, file=sys.stderr, flush=True)
        G = green_fns(p)
        rows = []
        for t in (0.5, 2.0):
            iy = quad(lambda x: G(x, 0) ** 2, [0, t / 4, t / 2, t], maxdegree=7)
            idd = quad(lambda x: G(x, 1) ** 2, [0, t / 4, t / 2, t], maxdegree=7)
            rows.append(dict(t=t, sigma2_y=s(2 * pi * iy), sigma2_ydot=s(2 * pi * idd)))
        rest.append(dict(params=p, s0=1.0, points=rows))
    out["from_rest"] = rest
    print(json.dumps(out, indent=1))


main()
