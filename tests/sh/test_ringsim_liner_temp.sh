#!/usr/bin/env bash
# The liner temperature of the reference from the command line ([liner] temperature = linear |
# heat; docs/CLI.md "Liner temperature", docs/THERMAL.md):
#  - cycle and compare: --t-coolant-k / --t-oil-k in the help, refused with linear and with a log,
#    the profile of the run stated in the JSON (model, temperatures, t_tdc_ring1_k);
#  - heat: the rated temperatures by default, a colder coolant a colder wall and thicker films;
#  - a log: each cycle's lagged temperature in the per-cycle output, "rated" without the columns;
#  - wear: the cold start's wall lag from [liner_heat] wall_tau_s unless --tau-wall-s.
# Both engine-file variants are made from the study file, whatever it says.  Coarse rigid meshes.
# Usage: BUILD=build bash tests/sh/test_ringsim_liner_temp.sh
set -u
BUILD=${BUILD:-build}
RS="$BUILD/ringsim"
ENGINE=host_sim/engines/study_5ring.ini
. tests/sh/lib.sh
lib_tmp
require_exe "ringsim built" "$RS"

sed 's/^temperature = [a-z]*/temperature = heat  /' "$ENGINE" > "$T/heat.ini"
sed 's/^temperature = [a-z]*/temperature = linear/' "$ENGINE" > "$T/lin.ini"
sed 's/^wall_tau_s = [0-9.]*/wall_tau_s = 30/' "$T/lin.ini" > "$T/tau30.ini"
grep -q '^temperature = heat' "$T/heat.ini" && grep -q '^wall_tau_s = 30' "$T/tau30.ini" &&
    ok "engine-file variants (heat, linear, wall_tau_s 30)" || bad "engine-file variants"
COARSE="--rigid --nx 20 --step-deg 4 --cycles 2 --quiet"

for v in cycle compare; do
    "$RS" "$v" --help > "$T/h" 2>&1
    grep -q -- "--t-coolant-k K" "$T/h" && grep -q -- "--t-oil-k K" "$T/h" &&
        ok "$v --help: --t-coolant-k, --t-oil-k" || bad "$v --help lacks the temperature options"
done
expect "cycle --t-coolant-k with linear: exit 2" 2 "liner temperature model" \
    "$RS" cycle --engine "$T/lin.ini" $COARSE --t-coolant-k 320 --out "$T/x"
expect "compare --t-oil-k with linear: exit 2" 2 "liner temperature model" \
    "$RS" compare --engine "$T/lin.ini" --rigid --quiet --t-oil-k 320
expect "cycle --t-coolant-k 450: out of range" 2 "t-coolant-k" \
    "$RS" cycle --engine "$T/heat.ini" $COARSE --t-coolant-k 450 --out "$T/x"

# periodic: linear states its profile, heat the model's at the rated / given temperatures
"$RS" cycle --engine "$T/lin.ini" $COARSE --out "$T/cl" > "$T/cl.json" 2>"$T/e" &&
"$RS" cycle --engine "$T/heat.ini" $COARSE --out "$T/ch" > "$T/ch.json" 2>>"$T/e" &&
"$RS" cycle --engine "$T/heat.ini" $COARSE --t-coolant-k 313.15 --t-oil-k 313.15 --out "$T/cc" > "$T/cc.json" 2>>"$T/e"
if [ $? -eq 0 ] && python3 - "$T/cl.json" "$T/ch.json" "$T/cc.json" "$T/ch/cycle.json" <<'PY'
import json, sys
l, h, c, f = (json.load(open(p)) for p in sys.argv[1:5])
assert l["liner_temperature"] == {"model": "linear", "t_tdc_ring1_k": 449.15}, l["liner_temperature"]
lh, lc = h["liner_temperature"], c["liner_temperature"]
assert lh["model"] == "heat" and lh["t_coolant_k"] == 358.15 and lh["t_oil_k"] == 353.15, lh
# the rated full-load state at ring 1's TDC depth is the model's calibration point, 453.15 K
assert abs(lh["t_tdc_ring1_k"] - 453.15) < 2.0, lh
assert lc["t_coolant_k"] == 313.15 and lc["t_oil_k"] == 313.15 and lc["t_tdc_ring1_k"] < lh["t_tdc_ring1_k"] - 30, lc
assert f["liner_temperature"] == lh
# the model's lower liner is colder than the linear profile, and colder coolant colder still:
# rings 3-5 (mid-stroke minima on the flat faces) run on thicker films
hl, hh, hc = ([r["h_min_m"] for r in d["rings"]] for d in (l, h, c))
for r in (2, 3):
    assert hc[r] > hh[r] > hl[r], (r, hl[r], hh[r], hc[r])
print("   ring 3 h_min linear / heat rated / heat 40 C: %.3g / %.3g / %.3g m" % (hl[2], hh[2], hc[2]))
PY
then ok "cycle: the profile stated; heat at rated and at 40 C, thicker films when cold"
else bad "cycle liner temperature JSON: $(tail -1 "$T/e")"; fi

# compare: the reference's profile in "reference" (the estimator's side is not judged here)
"$RS" compare --engine "$T/heat.ini" --rigid --quiet --cycles 2 --t-coolant-k 320 > "$T/cmp.json" 2>"$T/e"
if [ $? -eq 0 ] && python3 - "$T/cmp.json" <<'PY'
import json, sys
lt = json.load(open(sys.argv[1]))["reference"]["liner_temperature"]
assert lt["model"] == "heat" and lt["t_coolant_k"] == 320 and lt["t_oil_k"] == 353.15, lt
PY
then ok "compare --t-coolant-k: the reference on the model at 320 K"
else bad "compare liner temperature: $(tail -1 "$T/e")"; fi

# a log: the lagged temperature per cycle; without temperature columns the rated ones, said so
"$RS" log --engine "$ENGINE" --scenario warmup --cycles 3 --step 4 --out "$T/warm.csv" 2>/dev/null
cut -d, -f1-4 "$T/warm.csv" > "$T/bare.csv"
expect "cycle --trace LOG --t-coolant-k: exit 2" 2 "do not apply to a log" \
    "$RS" cycle --engine "$T/heat.ini" --trace "$T/warm.csv" --t-coolant-k 320 --out "$T/x"
expect "compare --trace LOG --t-oil-k: exit 2" 2 "do not apply to a log" \
    "$RS" compare --engine "$T/heat.ini" --trace "$T/warm.csv" --t-oil-k 320
"$RS" cycle --engine "$T/heat.ini" --trace "$T/warm.csv" --rigid --nx 20 --cycles 2 --quiet --out "$T/tw" \
    > "$T/tw.json" 2>"$T/e" &&
"$RS" cycle --engine "$T/heat.ini" --trace "$T/bare.csv" --rigid --nx 20 --cycles 2 --out "$T/tb" \
    > "$T/tb.json" 2>"$T/eb" &&
"$RS" cycle --engine "$T/lin.ini" --trace "$T/warm.csv" --rigid --nx 20 --cycles 2 --quiet --out "$T/tl" \
    > "$T/tl.json" 2>>"$T/e"
if [ $? -eq 0 ] && grep -q "runs at the rated" "$T/eb" && python3 - "$T/tw.json" "$T/tb.json" "$T/tl.json" <<'PY'
import json, sys
w, b, l = (json.load(open(p)) for p in sys.argv[1:4])
assert w["liner_temperature"] == {"model": "heat", "temperatures": "log", "wall_tau_s": 52}, w["liner_temperature"]
assert b["liner_temperature"]["temperatures"] == "rated", b["liner_temperature"]
assert l["liner_temperature"]["model"] == "linear" and "t_liner_tdc1_k" not in l["cycles"][0]
t = [c["t_liner_tdc1_k"] for c in w["cycles"]]
q = [c["t_liner_qs_tdc1_k"] for c in w["cycles"]]
# the start cycle at its quasi-steady profile; then the wall lags (52 s) behind the warming log
assert t[0] == q[0] and all(abs(a - t[0]) <= abs(c - t[0]) + 1e-9 for a, c in zip(t[1:], q[1:])), (t, q)
# and it does move, by the backward-Euler step of the wall: t_i = t_(i-1) + alpha (q_i - t_(i-1)),
# alpha = dt / (tau + dt), dt the cycle's time in the log (the figures are printed to 6 digits)
ts = [c["time_s"] for c in w["cycles"]]
assert t[-1] != t[0], t
for i in range(1, len(t)):
    dt = ts[i] - ts[i - 1]
    want = t[i - 1] + dt / (52.0 + dt) * (q[i] - t[i - 1])
    assert abs(t[i] - want) < 2e-3 + 1e-3 * abs(q[i] - t[i - 1]), (i, t[i], want)
print("   warm-up log t_liner_tdc1_k", t, "quasi-steady", q)
PY
then ok "cycle --trace LOG: per-cycle lagged liner temperature; rated without the columns"
else bad "cycle --trace LOG liner temperature: $(tail -1 "$T/e")"; fi

# wear: the cold start's wall lag from the engine file, --tau-wall-s over it
WEAR="--hours 0.02 --start cold --duration-s 20 --stages 1 --new-surfaces $COARSE"
"$RS" wear --engine "$T/tau30.ini" $WEAR --out "$T/w30" > "$T/w30.json" 2>"$T/e" &&
"$RS" wear --engine "$T/tau30.ini" $WEAR --tau-wall-s 70 --out "$T/w70" > "$T/w70.json" 2>>"$T/e"
if [ $? -eq 0 ] && python3 - "$T/w30.json" "$T/w70.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["cold_start"]["tau_wall_s"] == 30 and b["cold_start"]["tau_wall_s"] == 70, (a["cold_start"], b["cold_start"])
assert a["liner_temperature"]["model"] == "linear"
# a faster wall is warmer in the stage
assert a["cold_start"]["stage_rows"][0]["t_liner_top_k"] > b["cold_start"]["stage_rows"][0]["t_liner_top_k"]
PY
then ok "wear --start cold: tau_wall_s from [liner_heat] wall_tau_s, --tau-wall-s over it"
else bad "wear cold-start wall lag: $(tail -1 "$T/e")"; fi

# a cycle the reference does not solve is not a result: at 20 C coolant and oil and full load (a
# cold engine at full load) ring 1 loses one step on this coarse elastic mesh; exit 1, the ring
# named on stderr, solved false in cycle.json (the files written for the diagnosis).  Before, the
# run exited 0 (on the default mesh its ring 1 reached h_min -5297 m with 6 failed steps)
expect "cycle: an unsolved ring step exits 1" 1 "ring 1: 1 step\(s\) failed .*not a solution" \
    "$RS" cycle --engine "$ENGINE" --t-coolant-k 293.15 --t-oil-k 293.15 --nx 20 --step-deg 4 --cycles 2 --quiet \
    --out "$T/unsolved"
ok_if "cycle: the unsolved ring marked in cycle.json" \
    'python3 -c "import json,sys; d=json.load(open(sys.argv[1])); r=d[\"rings\"]; sys.exit(0 if (not r[0][\"solved\"]) and r[0][\"failed_steps\"] > 0 and all(x[\"solved\"] for x in r[1:]) else 1)" "$T/unsolved/cycle.json"' \
    "$(head -c 300 "$T/unsolved/cycle.json")"

summary
exit $?
