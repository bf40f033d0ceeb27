#!/usr/bin/env bash
# The estimator against the transient reference on the scenario logs of issue 16
# (`ringsim log` -> `ringsim compare --trace LOG`): one markdown row per scenario with the worst
# error of each target over the cycles the estimator did not flag, and the flag counts.
# Not a test (no thresholds): the table of docs/ESTIMATOR.md "Transients", reproduced by
#   BUILD=build bash tests/tools/transient_table.sh [OUTDIR] [SCENARIO...]
# Each scenario: CYCLES cycles (default 8) from `ringsim log --scenario NAME`; takes ~1-2 min a
# scenario on 2 cores.
set -u
BUILD=${BUILD:-build}
RS="$BUILD/ringsim"
ENGINE=${ENGINE:-host_sim/engines/study_5ring.ini}
CYCLES=${CYCLES:-8}
OUT=${1:-/tmp/rw_transient_table}
shift || true
SCEN=${*:-"steady warmup ramp loadstep misfire noise idle overspeed overload dead frozen gain2 tdc10 crankjump nanrun"}
mkdir -p "$OUT"
printf '| scenario | cycles compared / flagged / unsolved | h_min | h_rms | friction | w_asp | liner wear | exit |\n'
printf '|---|---|---|---|---|---|---|---|\n'
for s in $SCEN; do
    "$RS" log --engine "$ENGINE" --scenario "$s" --cycles "$CYCLES" --out "$OUT/$s.csv" 2>"$OUT/$s.log.err" || {
        printf '| %s | log failed: %s |\n' "$s" "$(tail -1 "$OUT/$s.log.err")"
        continue
    }
    "$RS" compare --engine "$ENGINE" --trace "$OUT/$s.csv" --quiet --out "$OUT/$s" > "$OUT/$s.json" 2>"$OUT/$s.err"
    rc=$?
    python3 - "$OUT/$s.json" "$s" "$rc" <<'PY'
import json, sys
try:
    d = json.load(open(sys.argv[1]))
except Exception as e:
    print("| %s | no JSON (%s) | | | | | | %s |" % (sys.argv[2], e, sys.argv[3]))
    sys.exit(0)
w = d["worst"]["rings"]
def worst(k):
    v = [r[k] for r in w if r[k] is not None]
    if not v:
        return "-"
    i = max(range(len(v)), key=lambda j: v[j])
    return "%.1f %% (r%d)" % (100 * v[i], w[i]["ring"])
wm = d["worst"]["wear_max_rel_err"]
print("| %s | %d / %d / %d | %s | %s | %s | %s | %s | %s |" % (
    sys.argv[2], d["cycles_compared"], d["est_cycles_flagged"], d["ref_cycles_unsolved"],
    worst("h_min_rel_err"), worst("h_rms_rel_err"), worst("friction_rel_err"), worst("w_asp_rel_err"),
    "-" if wm is None else "%.1f %%" % (100 * wm), sys.argv[3]))
PY
done
