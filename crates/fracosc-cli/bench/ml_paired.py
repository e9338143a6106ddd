"""`fracosc ml` against the `mittagleffler` crate's whole process, as paired runs.

    python3 crates/fracosc-cli/bench/ml_paired.py FRACOSC_BINARY ML_PEER_BINARY [PAIRS]

E_{alpha,1} at the 20,000 points of whole_process.sh (the negative real axis and complex
|z| <= 1000), in 8 processes of 2,500 points read from standard input on both sides. Each
pair runs the peer's 8 processes, then fracosc's, and takes the ratio of their CPU times
(user + sys of the children, getrusage) and of their wall times; the medians and quartiles
over the pairs are printed. On a shared machine the load drifts between runs: a ratio within a
pair sees the same load, the median discards the outliers. ML_PEER_BINARY is
`cargo build --release --example ml_peer -p fracosc-cli` (target/release/examples/ml_peer).
"""
import math
import resource
import statistics
import subprocess
import sys
import tempfile
import time

fracosc, peer = sys.argv[1], sys.argv[2]
pairs = int(sys.argv[3]) if len(sys.argv) > 3 else 21

pts = []
for i in range(20000):
    r = 1000.0 * (i + 1) / 20000
    if i % 2 == 0:
        pts.append(repr(-r))
    else:
        th = math.pi * (0.55 + 0.9 * i / 20000)
        re, im = r * math.cos(th), r * math.sin(th)
        pts.append(f"{re!r}{'+' if im >= 0 else ''}{im!r}i")
work = tempfile.mkdtemp()
chunks = []
for k in range(8):
    path = f"{work}/z{k}.txt"
    with open(path, "w") as f:
        f.write("\n".join(pts[k * 2500:(k + 1) * 2500]) + "\n")
    chunks.append(path)


def run(argv_of):
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    for path in chunks:
        with open(path) as f:
            subprocess.run(argv_of(), stdin=f, stdout=subprocess.DEVNULL, check=True)
    w = time.perf_counter() - t
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime), w


print("| α | CPU ratio, median (quartiles) | wall ratio, median | peer CPU | fracosc CPU |")
print("|---|---|---|---|---|")
for a in ("0.5", "0.9", "1.5"):
    rc, rw, pc, fc = [], [], [], []
    for _ in range(pairs):
        p = run(lambda: [peer, a, "1"])
        f = run(lambda: [fracosc, "ml", "--alpha", a, "--beta", "1", "--z-file", "-"])
        rc.append(p[0] / f[0])
        rw.append(p[1] / f[1])
        pc.append(p[0])
        fc.append(f[0])
    q = statistics.quantiles(rc, n=4)
    print(f"| {a} | {statistics.median(rc):.2f}× ({q[0]:.2f}–{q[2]:.2f}) | "
          f"{statistics.median(rw):.2f}× | {statistics.median(pc) * 1e3:.1f} ms | "
          f"{statistics.median(fc) * 1e3:.1f} ms |")
