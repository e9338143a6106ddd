#!/usr/bin/env bash
# Whole-process timings of `fracosc green`, `fracosc ml` and `fracosc frf`, a baseline binary
# against a new one in the same run (alternating runs, best of R by CPU time; peak RSS from GNU
# time).
# usage: whole_process.sh BASELINE_BINARY NEW_BINARY [RUNS] [PEER] [ONLY]
# PEER: the `ml_peer` example (the `mittagleffler` crate's whole process), optional; with it,
# each α also gets the peer against the baseline binary (the ratio before) and against the new
# one (after), in the same run. ONLY=ml skips the green rows; ONLY=frf runs only the frf rows.
set -euo pipefail
BASE=$1 NEW=$2 R=${3:-5} PEER=${4:-} ONLY=${5:-}
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
OSC="--m 1 --c 20 --k 400 --alpha pi/4"

# 20,000 points per α: the negative real axis and complex |z| ≤ 1000 (left half-plane)
python3 - "$W" <<'PY'
import math, sys
w = sys.argv[1]
pts = []
for i in range(20000):
    r = 1000.0 * (i + 1) / 20000
    if i % 2 == 0:
        pts.append(repr(-r))
    else:
        th = math.pi * (0.55 + 0.9 * i / 20000)
        re, im = r * math.cos(th), r * math.sin(th)
        pts.append(f"{re!r}{'+' if im >= 0 else ''}{im!r}i")
open(f"{w}/z.txt", "w").write("\n".join(pts) + "\n")
for k in range(8):
    open(f"{w}/z{k}.arg", "w").write(",".join(pts[k * 2500:(k + 1) * 2500]))
    open(f"{w}/z{k}.txt", "w").write("\n".join(pts[k * 2500:(k + 1) * 2500]) + "\n")
PY

# R runs of each of two commands, alternating (A B A B ..., so a change of the machine's load
# hits both alike): per command the wall time (s) and CPU time user+sys of the command and its
# children (s, from getrusage: microseconds, not the 10 ms of GNU time's output) of the run with
# the least CPU time (on a shared machine wall time mostly measures the queue); then the peak
# RSS (KiB) of one more run under GNU time (a child forked from python would carry python's RSS)
pair() {
  python3 - "$R" "$1" "$2" <<'PY'
import resource, subprocess, sys, time
runs, cmds = int(sys.argv[1]), sys.argv[2:4]
best = [None, None]
for _ in range(runs):
    for i, cmd in enumerate(cmds):
        r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        t = time.perf_counter()
        subprocess.run(["bash", "-c", cmd], stdout=subprocess.DEVNULL, check=True)
        w = time.perf_counter() - t
        r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        c = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
        if best[i] is None or c < best[i][1]:
            best[i] = (w, c)
print(" ".join(f"{w:.4f} {c:.4f}" for w, c in best))
PY
}
rss() { # peak RSS (KiB) of one run of the command string
  /usr/bin/time -f "%M" -o "$W/m" bash -c "$1" > /dev/null
  cat "$W/m"
}
ml_chunks() { # BIN ALPHA: 8 processes of 2,500 points each, through --z
  for k in $(seq 0 7); do "$1" ml --alpha "$2" --beta 1 "--z=$(cat "$W/z$k.arg")"; done
}
ml_chunks_stdin() { # BIN ALPHA: 8 processes of 2,500 points each, through standard input
  for k in $(seq 0 7); do "$1" ml --alpha "$2" --beta 1 --z-file - < "$W/z$k.txt"; done
}
peer_chunks() { # PEER ALPHA
  for k in $(seq 0 7); do "$1" "$2" 1 < "$W/z$k.txt"; done
}
green_small() { # BIN: 10 processes of 10^4 t
  for _ in $(seq 10); do "$1" green --m 1 --c 20 --k 400 --alpha pi/4 --t-range 0.01:50:10000; done
}
export -f ml_chunks ml_chunks_stdin peer_chunks green_small
export W

row() { # NAME then the base and new commands as two strings
  local name=$1 wa ca wb cb ma mb
  read -r wa ca wb cb <<< "$(pair "$2" "$3")"
  ma=$(rss "$2"); mb=$(rss "$3")
  awk -v n="$name" -v wa="$wa" -v wb="$wb" -v ca="$ca" -v cb="$cb" -v ma="$ma" -v mb="$mb" 'BEGIN{
    printf "| %s | %.3f s / %.3f s / %.1f MB | %.3f s / %.3f s / %.1f MB | %.2f× | %.2f× | %.1f× |\n",
      n, ca, wa, ma/1024, cb, wb, mb/1024, ca/(cb > 0 ? cb : 0.005), wa/(wb > 0 ? wb : 0.005), ma/mb }'
}

echo "| case | baseline: CPU / wall / peak RSS | new: CPU / wall / peak RSS | CPU ratio | wall ratio | memory ratio |"
echo "|---|---|---|---|---|---|"
if [ "$ONLY" = frf ]; then
  # 10^6 log-spaced ω on one thread (the frequency issue's target: <= 0.5 s whole process)
  F="frf $OSC --omega-range 0.01:1000:1000000 --log"
  row "frf, 10^6 ω, --threads 1" "$BASE --threads 1 $F" "$NEW --threads 1 $F"
  row "frf, 10^6 ω, 2 threads" "$BASE --threads 2 $F" "$NEW --threads 2 $F"
  row "frf, 10^6 ω, JSON, --threads 1" "$BASE --threads 1 $F --format json" "$NEW --threads 1 $F --format json"
  exit 0
fi
if [ "$ONLY" != ml ]; then
  row "green, 10^4 t in [0.01, 50], 10 processes" "green_small $BASE" "green_small $NEW"
  row "green, 10^6 t in [0.01, 50]" "$BASE green $OSC --t-range 0.01:50:1000000" "$NEW green $OSC --t-range 0.01:50:1000000"
  row "green, 10^6 t, JSON" "$BASE green $OSC --t-range 0.01:50:1000000 --format json" "$NEW green $OSC --t-range 0.01:50:1000000 --format json"
fi
for a in 0.5 0.9 1.5; do
  row "ml α = $a, 8 × 2,500 points (--z)" "ml_chunks $BASE $a" "ml_chunks $NEW $a"
  row "ml α = $a, 20,000 points: 8 × 2,500 (--z) vs one --z-file" "ml_chunks $BASE $a" "$NEW ml --alpha $a --beta 1 --z-file $W/z.txt"
  if [ -n "$PEER" ]; then
    row "ml α = $a, 8 × 2,500 points on stdin: \`mittagleffler\` (baseline column) vs the baseline binary" "peer_chunks $PEER $a" "ml_chunks_stdin $BASE $a"
    row "ml α = $a, 8 × 2,500 points on stdin: \`mittagleffler\` (baseline column) vs fracosc" "peer_chunks $PEER $a" "ml_chunks_stdin $NEW $a"
  fi
done
