#!/usr/bin/env bash
# The transient reference through multi-cycle logs (`ringsim log` -> `ringsim cycle --trace LOG`,
# `ringsim compare --trace LOG`; host_sim/solver/cycle/rs_transient.h, docs/CLI.md):
#  - a steady log of 3 cycles: every cycle solved and compared, the same figures in each cycle
#    (the log repeats one cycle) and the estimator's targets met in all of them;
#  - a NaN run (20 deg around the peak of cycle 1): that cycle flagged by the estimator (it
#    refused the samples), bridged by the reference, not compared; the others compared;
#  - `cycle --trace LOG`: one row per sample, the per-cycle summary, usage errors.
# Usage: BUILD=build bash tests/sh/test_ringsim_transient.sh
set -u
BUILD=${BUILD:-build}
RS="$BUILD/ringsim"
ENGINE=host_sim/engines/study_5ring.ini
. tests/sh/lib.sh
lib_tmp
require_exe "ringsim built" "$RS"

"$RS" log --engine "$ENGINE" --scenario steady --cycles 3 --out "$T/steady.csv" 2>/dev/null
"$RS" log --engine "$ENGINE" --scenario nanrun --cycles 4 --out "$T/nanrun.csv" 2>/dev/null

# usage: the log's speeds and sampling are its own
"$RS" cycle --engine "$ENGINE" --trace "$T/steady.csv" --rpm 900 --out "$T/c" >/dev/null 2>"$T/e"; rc=$?
[ $rc -eq 2 ] && [ "$(wc -l < "$T/e")" -eq 1 ] && ok "cycle --trace LOG --rpm: exit 2, one line" || bad "cycle --rpm with a log (rc $rc)"
"$RS" compare --engine "$ENGINE" --trace "$T/steady.csv" --rpm 900 >/dev/null 2>"$T/e"; rc=$?
[ $rc -eq 2 ] && ok "compare --trace LOG --rpm: exit 2" || bad "compare --rpm with a log (rc $rc)"

# cycle --trace LOG (rigid, coarse: the file layout and the summary)
if "$RS" cycle --engine "$ENGINE" --trace "$T/steady.csv" --rigid --nx 40 --quiet --out "$T/c" > "$T/c.json" 2>"$T/c.err"; then
    if python3 - "$T/c.json" "$T/c/ring1.csv" <<'PY'
import csv, json, sys
d = json.load(open(sys.argv[1]))
rows = list(csv.DictReader(open(sys.argv[2])))
assert d["mode"] == "transient" and d["log_cycles"] == 3 and len(d["cycles"]) == 3, d
assert len(rows) == 3 * 720, len(rows)
assert [int(r["cycle"]) for r in rows[::720]] == [0, 1, 2]
assert all(c["complete"] and sum(c["failed_steps"]) == 0 for c in d["cycles"])
h = [c["h_min_m"][1] for c in d["cycles"]]
# a log of one repeated cycle from its periodic state stays on it
assert max(h) - min(h) < 1e-3 * abs(h[0]), h
print("   ring 2 h_min per cycle", h)
PY
    then ok "cycle --trace LOG: one row per sample, 3 cycles, periodic"; else bad "cycle --trace LOG output"; fi
else
    bad "cycle --trace LOG failed: $(tail -1 "$T/c.err")"
fi

check_log() { # name python-check
    local name=$1
    "$RS" compare --engine "$ENGINE" --trace "$T/$name.csv" --quiet > "$T/$name.json" 2>"$T/$name.err"; rc=$?
    echo "$rc" > "$T/$name.rc"
}

check_log steady
if [ "$(cat "$T/steady.rc")" -eq 0 ] && python3 - "$T/steady.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
lim = {"h_min_rel_err": 0.05, "h_rms_rel_err": 0.05, "friction_rel_err": 0.10, "w_asp_rel_err": 0.15}
# the log's last cycle has no verdict of the estimator's plausibility (it is given at the next
# cycle's first sample): flagged, not compared
assert d["mode"] == "transient" and d["cycles_compared"] == 2 and d["est_cycles_flagged"] == 1, d["cycles_compared"]
assert d["cycles"][2]["est_verdict"] is None and d["cycles"][0]["est_verdict"] == 0
assert d["ref_cycles_unsolved"] == 0
okk = True
for r in d["worst"]["rings"]:
    for k, v in lim.items():
        okk &= r[k] <= v
        print("   steady log worst ring %d %-17s %.4f (<= %.2f)" % (r["ring"], k, r[k], v))
okk &= d["worst"]["wear_max_rel_err"] <= 0.10
print("   steady log worst wear_max_rel_err %.4f (<= 0.10)" % d["worst"]["wear_max_rel_err"])
# the same cycle three times: the same figures in each (the estimator is spun up)
e = [c["rings"][0]["w_asp_rel_err"] for c in d["cycles"][:2]]
assert max(e) - min(e) < 2e-3, e
for k in ("rej_nan", "rej_range", "rej_order", "gaps", "ring_noconv", "ring_clamp"):
    assert k in d["estimator_diag"], k
sys.exit(0 if okk else 1)
PY
then ok "compare steady log: 2 cycles compared (the last unjudged), targets met"; else bad "compare steady log (rc $(cat "$T/steady.rc")): $(tail -1 "$T/steady.err")"; fi

check_log nanrun
if [ "$(cat "$T/nanrun.rc")" -eq 0 ] && python3 - "$T/nanrun.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
c = {x["cycle"]: x for x in d["cycles"]}
# the NaN run is in cycle 1 (N/4 of 4): the estimator refused its 20 samples and its plausibility
# flagged it MISSING (0x20); cycle 3, the last, has no verdict
assert c[1]["est_flagged"] and not c[1]["compared"] and c[1]["est_rejected"] == 20, c[1]
assert c[1]["est_verdict"] & 0x20, c[1]["est_verdict"]
assert all(c[k]["compared"] for k in (0, 2)) and not c[3]["compared"], [c[k]["compared"] for k in c]
assert d["est_cycles_flagged"] == 2 and d["cycles_compared"] == 2
assert d["estimator_diag"]["rej_nan"] == 20
print("   nanrun: cycle 1 flagged, rej_nan", d["estimator_diag"]["rej_nan"])
PY
then ok "compare NaN-run log: the cycle flagged and not compared"; else bad "compare NaN-run log (rc $(cat "$T/nanrun.rc")): $(tail -1 "$T/nanrun.err")"; fi

# a one-cycle trace the estimator refuses entirely (2500 rpm, above its speed range): no
# comparison (exit 1), valid JSON with null figures and the reject counters
"$RS" trace --engine "$ENGINE" --step 1 2>/dev/null | sed 's/,1050$/,2500/' > "$T/fast.csv"
"$RS" compare --engine "$ENGINE" --trace "$T/fast.csv" --rigid --quiet > "$T/fast.json" 2>"$T/fast.err"; rc=$?
if [ $rc -eq 1 ] && grep -q "refused 720 sample" "$T/fast.err" && python3 - "$T/fast.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))      # valid JSON (no bare nan)
assert all(r["h_min_rel_err"] is None and r["w_asp_rel_err"] is None for r in d["rings"]), d["rings"]
assert d["estimator_diag"]["rej_range"] > 0 and d["estimator_diag"]["samples_ok"] == 0
PY
then ok "every sample refused: exit 1, null figures, reject counters"; else bad "every sample refused (rc $rc): $(tail -1 "$T/fast.err")"; fi

summary
exit $?
