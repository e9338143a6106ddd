"""Independent reference for a tabulated PSD (linear interpolation, zero outside the table):
mpmath quad of 2 S(w) w^j / |P(iw)|^2 segment by segment. Run: python3 reference_table.py > table.json"""
import json, math
from mpmath import mp, mpf, quad, sin, cos, pi

mp.dps = 30
p = dict(m=1.0, c=0.5, k=4.0, alpha=0.7)
W = [0.0, 0.5, 1.5, 2.0, 2.5, 6.0]
S = [1.0, 2.0, 0.5, 3.0, 1.0, 0.0]


def Q(w):
    m, c, k, a = (mpf(p[n]) for n in ("m", "c", "k", "alpha"))
    x = k - m * w**2 + c * w**a * cos(a * pi / 2)
    y = c * w**a * sin(a * pi / 2)
    return x * x + y * y


def moment(j):
    tot = mpf(0)
    for i in range(len(W) - 1):
        w0, w1, s0, s1 = mpf(W[i]), mpf(W[i + 1]), mpf(S[i]), mpf(S[i + 1])
        f = lambda w: 2 * w**j * (s0 + (w - w0) / (w1 - w0) * (s1 - s0)) / Q(w)
        tot += quad(f, [w0, (w0 + w1) / 2, w1])
    return tot


print(json.dumps(dict(generator="crates/fracosc-frequency/tests/data/reference_table.py", mpmath_dps=30,
                      params=p, omega=W, s=S,
                      sigma2_y=mp.nstr(moment(0), 25), sigma2_ydot=mp.nstr(moment(2), 25)), indent=1))
