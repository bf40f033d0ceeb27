#!/usr/bin/env bash
# The estimator's raw wear against the reference around and outside the validated range: the table
# of docs/ESTIMATOR.md "Limits" that sizes [limits] ooc_wear_factor.  One periodic `ringsim
# compare` per point on the study engine's own trace (`ringsim trace --rpm N --load L`), ratios of
# the raw estimate (an out-of-calibration cycle's credited wear divided by the engine file's
# factor).  Not a test (no thresholds); ~1 min a point on 2 cores:
#   BUILD=build bash tests/tools/ooc_table.sh [OUTDIR]
set -u
BUILD=${BUILD:-build}
RS="$BUILD/ringsim"
ENGINE=${ENGINE:-host_sim/engines/study_5ring.ini}
OUT=${1:-/tmp/rw_ooc_table}
mkdir -p "$OUT"
FACTOR=$(awk '$1 == "ooc_wear_factor" {print $3}' "$ENGINE")
# name | trace options | compare options | out of calibration (1) or validated (0)
POINTS='300rpm|--rpm 300 --load 0.1||1
500rpm|--rpm 500 --load 0.1||0
rated|||0
1155rpm|--rpm 1155||0
16MPa|--load 1.246||0
1260rpm|--rpm 1260||1
17MPa|--load 1.337||1
18.5MPa|--load 1.475||1
20MPa|--load 1.61||1
21.5MPa|--load 1.75||1
20MPa_40C|--load 1.61|--t-coolant-k 313.15 --t-oil-k 313.15|1'
printf '| point | h_min worst | w_asp worst | liner worst bin ref / est | ring wear ref / est, rings 1..N | credited / reference, least |\n'
printf '|---|---|---|---|---|---|\n'
while IFS='|' read -r name topt copt ooc; do
    # shellcheck disable=SC2086
    "$RS" trace --engine "$ENGINE" $topt > "$OUT/$name.csv" 2>"$OUT/$name.trace.err" || {
        printf '| %s | trace failed: %s |\n' "$name" "$(tail -1 "$OUT/$name.trace.err")"
        continue
    }
    # shellcheck disable=SC2086
    "$RS" compare --engine "$ENGINE" --trace "$OUT/$name.csv" $copt --quiet --out "$OUT/$name" \
        > "$OUT/$name.json" 2>"$OUT/$name.err"
    python3 - "$OUT" "$name" "$ooc" "$FACTOR" <<'PY'
import csv, json, sys
out, name, ooc, factor = sys.argv[1], sys.argv[2], sys.argv[3] == "1", float(sys.argv[4])
try:
    d = json.load(open("%s/%s.json" % (out, name)))
except ValueError:
    print("| %s | no JSON (%s) |" % (name, open("%s/%s.err" % (out, name)).read().strip()[-120:]))
    sys.exit(0)
if any(r.get("h_min_rel_err") is None for r in d["rings"]):
    print("| %s | not a comparison: ref_failed_steps %s, estimator refused %s samples |" %
          (name, [r.get("ref_failed_steps", 0) for r in d["rings"]], d.get("est_refused_in_compared_cycle")))
    sys.exit(0)
f = factor if ooc else 1.0
rows = list(csv.DictReader(open("%s/%s/compare_liner.csv" % (out, name))))
est = [float(r["wear_est_m"]) / f for r in rows]
ref = [float(r["wear_ref_m"]) for r in rows]
mx = max(ref)
wb = max(b / a for a, b in zip(est, ref) if b > 0.1 * mx and a > 0) if max(est) > 0 else float("inf")
ring = [r["ring_wear_cycle_m"]["ref"] / (r["ring_wear_cycle_m"]["est"] / f) if r["ring_wear_cycle_m"]["est"] > 0
        else float("inf") for r in d["rings"]]
least = "%.3f" % min([factor / x for x in ring] + [factor / wb]) if ooc else "(validated)"
print("| %s | %.1f %% | %.1f %% | %.3f | %s | %s |" % (
    name, 100 * max(r["h_min_rel_err"] for r in d["rings"]), 100 * max(r["w_asp_rel_err"] for r in d["rings"]),
    wb, " / ".join("%.3f" % x for x in ring), least))
PY
done <<< "$POINTS"
