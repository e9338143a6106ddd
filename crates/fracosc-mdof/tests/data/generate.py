#!/usr/bin/env python3
"""Independent reference values for fracosc-mdof (not computed by the library).

Each entry of P(s)^-1, P(s) = M s^2 + C s^alpha + K, and each response Y(s) is inverted
numerically with mpmath.invertlaplace (Talbot) at mp.dps = 45 and again at mp.dps = 60
(mpmath then uses a different contour and node count); a value is kept only when the two
agree to 1e-20. (At 30 digits Talbot is wrong at t = 10 for the shear building: its poles
lie near the contour.) Run: python3 generate.py > matrix_green.json
"""
import json
from mpmath import mp, mpf, matrix, inverse, invertlaplace, pi, gamma

mp.dps = 30  # the data; the inversions run at 45 and 60 digits

SYSTEMS = [
    {   # two masses, the fractional damper on the first only (non-proportional)
        "name": "two_dof",
        "alpha": "0.5",
        "M": [["1", "0"], ["0", "2"]],
        "C": [["0.4", "0"], ["0", "0"]],
        "K": [["3", "-1"], ["-1", "1"]],
        "y0": ["1", "-0.5"], "y1": ["0.25", "0"],
        "force": [None, ["sin", "1.3", "0.7"]],
    },
    {   # 3-storey shear building, one fractional damper between ground and first floor
        "name": "shear_building",
        "alpha": "0.6",
        "M": [["2", "0", "0"], ["0", "1.5", "0"], ["0", "0", "1"]],
        "C": [["1.2", "0", "0"], ["0", "0", "0"], ["0", "0", "0"]],
        "K": [["30", "-12", "0"], ["-12", "20", "-8"], ["0", "-8", "8"]],
        "y0": ["0", "0", "0.1"], "y1": ["0", "0.2", "0"],
        "force": [["cos", "2.5", "1"], None, None],
    },
    {   # 1 < alpha < 2, non-proportional
        "name": "three_halves",
        "alpha": "1.5",
        "M": [["1", "0.2"], ["0.2", "1"]],
        "C": [["0.3", "0"], ["0", "0.05"]],
        "K": [["4", "-2"], ["-2", "3"]],
        "y0": ["0.5", "0"], "y1": ["0", "-0.3"],
        "force": [["sin", "0.8", "1"], None],
    },
    {   # the classical viscous damper (alpha = 1): no branch cut
        "name": "viscous",
        "alpha": "1",
        "M": [["1", "0"], ["0", "1"]],
        "C": [["0.5", "-0.5"], ["-0.5", "0.5"]],
        "K": [["2", "-1"], ["-1", "2"]],
        "y0": ["1", "0"], "y1": ["0", "0"],
        "force": [None, ["cos", "1.1", "0.5"]],
    },
]

TIMES = ["0.1", "0.5", "1", "2", "3.5", "6", "10"]


def mat(rows):
    return matrix([[mpf(x) for x in r] for r in rows])


def p_inv(sys_, s):
    a = mpf(sys_["alpha"])
    return inverse(mat(sys_["M"]) * s**2 + mat(sys_["C"]) * s**a + mat(sys_["K"]))


def inv(fun, t):
    with mp.workdps(45):
        a = invertlaplace(fun, t, method="talbot")
    with mp.workdps(60):
        b = invertlaplace(fun, t, method="talbot")
    return a, b


def check(vals, name):
    scale = max(abs(max(p)) for p in vals) if vals else 1
    for a, b in vals:
        if abs(a - b) > mpf("1e-20") * max(scale, mpf(1)):
            raise SystemExit(f"{name}: talbot at 45 digits {a} and at 60 digits {b} disagree")


def force_transform(f, s):
    if f is None:
        return mpf(0)
    kind, w, amp = f[0], mpf(f[1]), mpf(f[2])
    if kind == "sin":
        return amp * w / (s**2 + w**2)
    return amp * s / (s**2 + w**2)


out = {"generator": "crates/fracosc-mdof/tests/data/generate.py (mpmath invertlaplace, talbot at 45 and 60 digits)",
       "systems": []}
for S in SYSTEMS:
    n = len(S["M"])
    a = mpf(S["alpha"])
    entry = {k: S[k] for k in ("name", "alpha", "M", "C", "K", "y0", "y1", "force")}
    entry["t"] = TIMES
    # G(t), row-major
    g = []
    for t in TIMES:
        row = []
        for i in range(n):
            for j in range(n):
                if j < i:
                    row.append(row[j * n + i])
                    continue
                va, vb = inv(lambda s: p_inv(S, s)[i, j], mpf(t))
                check([(va, vb)], f"{S['name']} G{i+1}{j+1}({t})")
                row.append(va)
        g.append(row)
    entry["G"] = [[mp.nstr(v, 25) for v in r] for r in g]
    # responses: RL and Caputo, free + forced
    M, C = mat(S["M"]), mat(S["C"])
    y0 = matrix([mpf(x) for x in S["y0"]])
    y1 = matrix([mpf(x) for x in S["y1"]])
    for deriv in ("rl", "caputo"):
        ys = []
        for t in TIMES:
            row = []
            for i in range(n):
                def Y(s, i=i):
                    rhs = M * (s * y0 + y1)
                    if deriv == "caputo":
                        # L[D^a y] = s^a Y - s^(a-1) y0 (- s^(a-2) y1 when 1 < a < 2)
                        rhs += C * (s ** (a - 1)) * y0
                        if a > 1:
                            rhs += C * (s ** (a - 2)) * y1
                    for j in range(n):
                        rhs[j] += force_transform(S["force"][j], s)
                    return (p_inv(S, s) * rhs)[i]
                va, vb = inv(Y, mpf(t))
                check([(va, vb)], f"{S['name']} y{i+1}({t}) {deriv}")
                row.append(va)
            ys.append(row)
        entry["y_" + deriv] = [[mp.nstr(v, 25) for v in r] for r in ys]
    out["systems"].append(entry)

print(json.dumps(out, indent=1))
