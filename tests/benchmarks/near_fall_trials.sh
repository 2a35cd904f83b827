#!/usr/bin/env bash
# Measures the near-fall detector through the CLI, as a user would, on simulated laboratory
# trials of people (docs/near-falls.md, "Measured"): near-falls and falls of every kind and
# ordinary activities, SEEDS seeds each, realistic subjects, Consensys exports at 128 Hz.
# Usage: tests/benchmarks/near_fall_trials.sh CLI SEEDS [FIRST_SEED]
# Prints one line per trial kind and the totals.
set -euo pipefail
cli=${1:?usage: near_fall_trials.sh CLI SEEDS [FIRST_SEED]}
seeds=${2:?usage: near_fall_trials.sh CLI SEEDS [FIRST_SEED]}
first=${3:-1000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

run() { # name, simulate options...
  local name=$1
  shift
  for ((s = first; s < first + seeds; ++s)); do
    "$cli" simulate --realistic --format consensys --rate 128 --seed "$s" "$@" -o "$work/t" >/dev/null 2>&1
    "$cli" near-falls "$work/t" --json 2>/dev/null |
      python3 -c 'import json, sys
j = json.load(sys.stdin); t = j["truth"]
print(sys.argv[1], t["near_falls"], t["found"], t["falls"], t["falls_found"], t["false_candidates"],
      1 if j["candidates"] else 0, j["duration_s"])' "$name"
    rm -rf "$work/t"
  done
}

{
  for kind in trip slip misstep lateral; do
    run "near-fall/$kind" --trial near-fall --kind "$kind"
    run "fall/$kind" --trial fall --kind "$kind"
  done
  run "standing" --trial standing
  for adl in 1 2 3 4 5 6 7 8 9; do
    run "adl/$adl" --trial adl --adl "$adl"
  done
} | python3 -c 'import sys, collections
rows = collections.OrderedDict()
for line in sys.stdin:
    name, nf, found, falls, ff, false, flagged, dur = line.split()
    r = rows.setdefault(name, [0, 0, 0, 0, 0, 0, 0, 0.0])
    for i, v in enumerate((nf, found, falls, ff, false, flagged)):
        r[i] += int(v)
    r[6 + 0] += 1
    r[7] += float(dur)
tot = [0, 0, 0, 0, 0, 0, 0, 0.0]
adl = [0, 0, 0.0, 0]
for name, r in rows.items():
    print(f"{name:18s} trials {r[6]:3d}  near-falls {r[1]}/{r[0]}  falls {r[3]}/{r[2]}  "
          f"false candidates {r[4]}  trials flagged {r[5]}")
    for i in range(8):
        tot[i] += r[i]
    if not name.startswith(("near-fall", "fall")):
        adl[0] += r[6]; adl[1] += r[5]; adl[2] += r[7]; adl[3] += r[4]
print(f"near-fall recall {tot[1]}/{tot[0]} = {100 * tot[1] / max(1, tot[0]):.1f} %")
print(f"falls found as falls {tot[3]}/{tot[2]} = {100 * tot[3] / max(1, tot[2]):.1f} %")
print(f"ADL trials flagged {adl[1]}/{adl[0]} = {100 * adl[1] / max(1, adl[0]):.1f} %, "
      f"{adl[3]} false candidates in {adl[2] / 3600:.2f} h")'
