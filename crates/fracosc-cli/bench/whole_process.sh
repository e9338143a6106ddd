#!/usr/bin/env bash
# Whole-process timings of `fracosc green` and `fracosc ml`, a baseline binary against a new
# one in the same run (alternating, best of R runs; peak RSS from GNU time).
# usage: whole_process.sh BASELINE_BINARY NEW_BINARY [RUNS]
set -euo pipefail
BASE=$1 NEW=$2 R=${3:-5}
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
PY

# best wall time (s) and its peak RSS (KiB) of R runs of "$@"
best() {
  local b=999999 m=0
  for _ in $(seq "$R"); do
    /usr/bin/time -f "%e %M" -o "$W/t" "$@" > /dev/null
    read -r s k < "$W/t"
    if awk "BEGIN{exit !($s < $b)}"; then b=$s; m=$k; fi
  done
  echo "$b $m"
}
ml_chunks() { # BIN ALPHA: 8 processes of 2,500 points each, through --z
  for k in $(seq 0 7); do "$1" ml --alpha "$2" --beta 1 "--z=$(cat "$W/z$k.arg")"; done
}
export -f ml_chunks
export W

row() { # NAME then the base and new commands as two strings
  local name=$1 a b
  a=$(best bash -c "$2"); b=$(best bash -c "$3")
  read -r ta ma <<< "$a"; read -r tb mb <<< "$b"
  awk -v n="$name" -v ta="$ta" -v tb="$tb" -v ma="$ma" -v mb="$mb" 'BEGIN{
    printf "| %s | %.3f s, %.1f MB | %.3f s, %.1f MB | %.2f× | %.2f× |\n", n, ta, ma/1024, tb, mb/1024, ta/tb, ma/mb }'
}
echo "| case | baseline | new | time ratio | memory ratio |"
echo "|---|---|---|---|---|"
row "green, 10^4 t in [0.01, 50]" "$BASE green $OSC --t-range 0.01:50:10000" "$NEW green $OSC --t-range 0.01:50:10000"
row "green, 10^6 t in [0.01, 50]" "$BASE green $OSC --t-range 0.01:50:1000000" "$NEW green $OSC --t-range 0.01:50:1000000"
row "green, 10^6 t, JSON" "$BASE green $OSC --t-range 0.01:50:1000000 --format json" "$NEW green $OSC --t-range 0.01:50:1000000 --format json"
for a in 0.5 0.9 1.5; do
  row "ml α = $a, 8 × 2,500 points (--z)" "ml_chunks $BASE $a" "ml_chunks $NEW $a"
  row "ml α = $a, 20,000 points: 8 × 2,500 (--z) vs one --z-file" "ml_chunks $BASE $a" "$NEW ml --alpha $a --beta 1 --z-file $W/z.txt"
done
