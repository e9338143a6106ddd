"""Reference values of the steady state and the transient of a harmonic load, computed with
mpmath at 40 digits independently of fracosc:

    y_ss(t) = Im[A e^{i w t} H(i w)],   H(s) = 1/P(s),  P(s) = m s^2 + c s^alpha + k,
    y_tr(t) = -int_t^inf G(tau) A sin(w (t - tau)) dtau
            = Im[A sum_{s1, conj s1} e^{s t} / (P'(s) (s - i w))]
              + (A / pi) int_0^inf K(r) e^{-r t} w / (r^2 + w^2) dr,
    K(r) = c r^alpha sin(alpha pi) / |m r^2 + c r^alpha e^{i alpha pi} + k|^2,

for the load A sin(w t) from rest. The zero s1 of P (upper half plane, principal sheet) by
mpmath.findroot from the undamped guess; the cut integral by tanh-sinh, split at |s1|.

Run: python3 harmonic_split.py > harmonic_split.json
"""
import json
import mpmath as mp

mp.mp.dps = 40

CASES = [
    # m, c, k, alpha, omega, amplitude
    ("1", "20", "400", "pi/4", "10", "1"),
    ("1", "0.5", "1", "0.5", "2", "1"),
    ("1", "1", "4", "1.5", "1", "2"),
    ("2", "0.3", "5", "0.25", "3", "1"),
    ("1", "2", "1", "0.9", "0.5", "1"),
]
TIMES = ["0.5", "2", "10", "50", "200"]


def num(s):
    return mp.pi / 4 if s == "pi/4" else mp.mpf(s)


def P(s, m, c, k, a):
    return m * s**2 + c * mp.exp(a * mp.log(s)) + k


def dP(s, m, c, k, a):
    return 2 * m * s + c * a * mp.exp((a - 1) * mp.log(s))


out = []
for cs in CASES:
    m, c, k, a, w, amp = (num(x) for x in cs)
    s1 = mp.findroot(lambda s: P(s, m, c, k, a), mp.mpc(-c / (2 * m) * 0.1, mp.sqrt(k / m)))
    if s1.imag < 0:
        s1 = mp.conj(s1)
    assert abs(P(s1, m, c, k, a)) < mp.mpf(10) ** -30
    assert mp.pi / 2 < mp.arg(s1) < mp.pi
    iw = mp.mpc(0, w)
    H = 1 / P(iw, m, c, k, a)
    sa = mp.sin(a * mp.pi)
    ea = mp.exp(mp.mpc(0, a * mp.pi))

    def K(r):
        return c * r**a * sa / abs(m * r**2 + c * r**a * ea + k) ** 2

    rows = []
    for ts in TIMES:
        t = mp.mpf(ts)
        ss = mp.im(amp * mp.exp(iw * t) * H)
        pole = mp.im(
            amp * sum(mp.exp(s * t) / (dP(s, m, c, k, a) * (s - iw)) for s in (s1, mp.conj(s1)))
        )
        cut = amp / mp.pi * mp.quad(
            lambda r: K(r) * mp.exp(-r * t) * w / (r**2 + w**2),
            [0, abs(s1) / 4, abs(s1), 4 * abs(s1), mp.inf],
        )
        rows.append({"t": ts, "steady": mp.nstr(ss, 30), "transient": mp.nstr(pole + cut, 30)})
    out.append(
        {"m": cs[0], "c": cs[1], "k": cs[2], "alpha": cs[3], "omega": cs[4], "amplitude": cs[5],
         "rows": rows}
    )
print(json.dumps(out, indent=1))
