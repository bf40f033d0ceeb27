#!/usr/bin/env bash
# `ringsim wear`: usage errors, output shape, and the checks against
# the study, printed beside the study's and the measured figures:
#   - 400 h warm with running-in, the default run (nx 40, 2 deg, rigid: the run kappa
#     was fitted on): wear at 160 mm reproduces the calibration (0.030 mm, 1 %),
#     wear at 350 mm lies within
#     the scatter of the 14 measurements (0 .. 0.035 mm; mean 0.0189, study 0.023),
#     the 160/350 ratio is printed beside the measured 1.40 and the study's 1.30,
#     the ring shares (which ring leads is printed beside the study's ring 1),
#     where the maximum lies (printed), the liner volume equals the rings' Archard
#     volumes; running-in against the new surfaces; the same run with kappa x (1 + 1e-5)
#     within 0.3 % at 160 mm and 0.3 points in every ring share (the integration is robust);
#   - cold start of 150 s: the warm-running equivalent in minutes printed beside
#     the study's 13.8 min.  To bound the run time the cold start runs on a
#     coarser mesh (nx 40, 2 deg, rigid, 6 stages; warm reference on the same
#     mesh), so its figure is a ratio of two runs on one mesh; docs/VALIDATION.md
#     gives the default-mesh figure.
# Usage: BUILD=build bash tests/sh/test_ringsim_wear.sh   (from the repository root)
set -u
BUILD=${BUILD:-build}
RS="$BUILD/ringsim"
ENGINE=host_sim/engines/study_5ring.ini
. tests/sh/lib.sh
lib_tmp
# a usage error writes nothing: every expect below also checks that --out was not created
EXPECT_ABSENT="$T/never"

# jnum FILE KEY: first number after "KEY":
jnum() { grep -o "\"$2\":[-0-9.e+]*" "$1" | head -1 | cut -d: -f2; }
# check_awk NAME AWK-CONDITION A [B [C]]: the condition evaluated by awk on the numbers a, b, c;
# a value that is missing or not a number fails (awk would compare it as a string)
check_awk() {
    local name=$1 cond=$2; shift 2
    local v
    for v in "$@"; do
        if ! echo "$v" | grep -qE '^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$'; then
            bad "$name" "not a number: '$v' (values: $*)"
            return
        fi
    done
    if awk -v a="${1:-}" -v b="${2:-}" -v c="${3:-}" "BEGIN { exit !($cond) }"; then
        ok "$name"
    else
        bad "$name" "values: $*"
    fi
}

require_exe "ringsim built" "$RS"

# ---- help and usage errors (exit 2, one line, nothing written)
if "$RS" wear --help >"$T/help" 2>"$T/err" && grep -q "^usage: ringsim wear" "$T/help" && [ ! -s "$T/err" ]; then
    ok "wear --help"
else
    bad "wear --help"
fi
"$RS" --help | grep -q "^  wear " && ok "wear listed in ringsim --help" || bad "wear listed in ringsim --help"
expect "missing hours" 2 "missing --hours" "$RS" wear --engine "$ENGINE" --out "$T/never"
expect "missing out" 2 "missing --out" "$RS" wear --engine "$ENGINE" --hours 1
expect "missing engine" 2 "missing --engine" "$RS" wear --hours 1 --out "$T/never"
expect "bad start" 2 "--start: expected warm or cold" "$RS" wear --engine "$ENGINE" --hours 1 --start tepid --out "$T/never"
expect "negative hours" 2 "--hours: expected a number" "$RS" wear --engine "$ENGINE" --hours -1 --out "$T/never"
expect "duration without cold" 2 "--duration-s needs --start cold" "$RS" wear --engine "$ENGINE" --hours 1 --duration-s 150 --out "$T/never"
expect "hours shorter than the start" 2 "shorter than the cold start" "$RS" wear --engine "$ENGINE" --hours 0.01 --start cold --out "$T/never"
expect "unknown option" 2 "unknown option '--bogus'" "$RS" wear --engine "$ENGINE" --hours 1 --bogus --out "$T/never"
expect "value missing" 2 "needs a value" "$RS" wear --engine "$ENGINE" --hours
expect "bad stages" 2 "--stages: expected an integer" "$RS" wear --engine "$ENGINE" --hours 1 --stages 2.5 --out "$T/never"
expect "bad fill" 2 "--fill-start: expected a number" "$RS" wear --engine "$ENGINE" --hours 1 --start cold --fill-start 0 --out "$T/never"
expect "step not dividing 720" 2 "does not divide 720" "$RS" wear --engine "$ENGINE" --hours 1 --step-deg 0.7 --out "$T/never"
expect "fit with out" 2 "--fit-kappa runs the warm reference only" "$RS" wear --engine "$ENGINE" --hours 400 --fit-kappa --out "$T/never"
expect "missing engine file" 3 "^ringsim: .*nonexistent.*cannot open" "$RS" wear --engine "$T/nonexistent.ini" --hours 1 --out "$T/never" --quiet


# ---- 400 h warm, the default run (running-in, coarse rigid mesh)
t0=$SECONDS
if "$RS" wear --engine "$ENGINE" --hours 400 --out "$T/warm" >"$T/warm.json" 2>"$T/warm.err"; then
    ok "wear 400 h warm runs ($((SECONDS - t0)) s)"
else
    bad "wear 400 h warm runs" "$(tail -c 400 "$T/warm.err")"
fi
W="$T/warm/wear.json"
if [ -r "$W" ] && cmp -s "$W" "$T/warm.json"; then ok "wear.json written and printed"; else bad "wear.json written and printed"; fi
head -1 "$T/warm/liner_wear.csv" 2>/dev/null | grep -qx 'depth_m,theta_deg,wear_m,wear_ring1_m,wear_ring2_m,wear_ring3_m,wear_ring4_m,wear_ring5_m' &&
    ok "liner_wear.csv header" || bad "liner_wear.csv header" "$(head -1 "$T/warm/liner_wear.csv" 2>&1)"
nr=0
for i in 1 2 3 4 5; do head -1 "$T/warm/ring${i}_wear.csv" 2>/dev/null | grep -qx 'x_m,y_m,wear_m' && nr=$((nr + 1)); done
[ "$nr" -eq 5 ] && ok "ring1..5_wear.csv" || bad "ring1..5_wear.csv" "$nr of 5"
# total column = sum of the ring columns, every row
awk -F, 'NR > 1 && NF > 1 { n++; s = $4 + $5 + $6 + $7 + $8; d = s - $3; if (d < 0) d = -d; if (d > 1e-5 * ($3 + 1e-30) + 1e-15) bad++ } END { exit bad > 0 || n == 0 }' \
    "$T/warm/liner_wear.csv" && ok "liner_wear.csv: total = sum of ring columns" || bad "liner_wear.csv: total = sum of ring columns"

w160=$(jnum "$W" wear_at_160mm_m)
w350=$(jnum "$W" wear_at_350mm_m)
ratio=$(jnum "$W" ratio_160_350)
zmax=$(jnum "$W" max_wear_depth_m)
wmax=$(jnum "$W" max_wear_m)
vchk=$(jnum "$W" volume_check_rel)
shares=$(grep -o '"ring_share":\[[^]]*\]' "$W" | sed 's/.*\[//; s/\]//')
pos1=$(grep -E '^position_m' "$ENGINE" | head -1 | awk '{print $3}')
b1=$(grep -E '^axial_height_m' "$ENGINE" | head -1 | awk '{print $3}')
echo "  figure liner wear at 160 mm after 400 h [mm]: ringwear $(awk -v v="$w160" 'BEGIN{printf "%.4f", v*1e3}') (calibration point) | study 0.030 | measured mean 0.0264, range 0.015..0.045"
echo "  figure liner wear at 350 mm after 400 h [mm]: ringwear $(awk -v v="$w350" 'BEGIN{printf "%.4f", v*1e3}') | study 0.023 | measured mean 0.0189, range 0..0.035"
echo "  figure ratio 160 mm / 350 mm: ringwear $(awk -v v="$ratio" 'BEGIN{printf "%.3f", v}') | study 1.30 | measured mean ratio 1.40"
echo "  figure ring shares of the liner wear volume: $shares"
echo "  figure maximum liner wear [mm] at depth [mm]: $(awk -v v="$wmax" 'BEGIN{printf "%.4f", v*1e3}') at $(awk -v v="$zmax" 'BEGIN{printf "%.1f", v*1e3}') (ring 1 at TDC covers $(awk -v p="$pos1" -v b="$b1" 'BEGIN{printf "%.1f..%.1f", p*1e3, (p+b)*1e3}'))"
check_awk "calibration reproduced: 160 mm = 0.030 mm within 1 %" "a > 0.0297e-3 && a < 0.0303e-3" "$w160"
check_awk "350 mm within the scatter of the measurements (0..0.035 mm)" "a >= 0 && a <= 0.035e-3" "$w350"
# which ring dominates is a prediction compared with the study's statement (ring 1), not a check:
# since the gas load acts on the inner face (issue 15) the oil ring leads (docs/VALIDATION.md)
echo "  figure ring with the largest share of liner wear: ring $(awk -v s="$shares" 'BEGIN { n = split(s, v, ","); k = 1; for (i = 2; i <= n; i++) if (v[i] + 0 > v[k] + 0) k = i; print k }') | study ring 1"
if awk -v s="$shares" 'BEGIN { n = split(s, v, ","); t = 0; for (i = 1; i <= n; i++) { if (v[i] + 0 < 0) exit 1; t += v[i] }; exit !(n == 5 && t > 0.999999 && t < 1.000001) }'; then
    ok "ring shares of liner wear: five, non-negative, sum 1"
else
    bad "ring shares of liner wear: five, non-negative, sum 1" "$shares"
fi
# where the liner wear peaks is a prediction beside the study's "near TDC" (Fig. 6): with running-in
# ring 1's reversal zone runs in first (docs/VALIDATION.md); printed above, not asserted

# ---- the running-in integration is robust: a rounding-level change of kappa (x (1 + 1e-5)) moves the
# wear at 160 mm by less than 0.3 % and no ring's share by more than 0.3 points (before the last step
# held the mean of its last cycles (RUNIN_MEAN_CYCLES), a 7e-6 change of kappa moved 160 mm by 3 % and ring 5's share
# by 2 points: the phase of the steps' period-2 oscillation; docs/VALIDATION.md)
kap=$(grep -E '^kappa *=' "$ENGINE" | head -1 | awk '{print $3}')
kap1=$(awk -v k="$kap" 'BEGIN { printf "%.9e", k * (1 + 1e-5) }')
t0=$SECONDS
if "$RS" wear --engine "$ENGINE" --hours 400 --kappa "$kap1" --quiet --out "$T/warmk" >"$T/warmk.json" 2>"$T/warmk.err"; then
    ok "wear 400 h warm with kappa x (1 + 1e-5) runs ($((SECONDS - t0)) s)"
else
    bad "wear 400 h warm with kappa x (1 + 1e-5) runs" "$(tail -c 400 "$T/warmk.err")"
fi
w160k=$(jnum "$T/warmk.json" wear_at_160mm_m)
sharesk=$(grep -o '"ring_share":\[[^]]*\]' "$T/warmk.json" | sed 's/.*\[//; s/\]//')
echo "  figure kappa x (1 + 1e-5): 160 mm $(awk -v v="$w160k" 'BEGIN{printf "%.5f", v*1e3}') mm (kappa: $(awk -v v="$w160" 'BEGIN{printf "%.5f", v*1e3}')), shares $sharesk"
check_awk "kappa x (1 + 1e-5): 160 mm within 0.3 % of kappa's" "a > 0 && b > 0 && (a / b - 1 < 0.003) && (b / a - 1 < 0.003)" "$w160k" "$w160"
if awk -v s="$shares" -v t="$sharesk" 'BEGIN { n = split(s, u, ","); m = split(t, v, ","); if (n != 5 || m != 5) exit 1;
        for (i = 1; i <= n; i++) { d = u[i] - v[i]; if (d < 0) d = -d; if (d > 0.003) exit 1 }; exit 0 }'; then
    ok "kappa x (1 + 1e-5): every ring share within 0.3 points of kappa's"
else
    bad "kappa x (1 + 1e-5): every ring share within 0.3 points of kappa's" "$shares | $sharesk"
fi

# ---- running-in (rs_runin.h), the default of the run above, against the new surfaces on the same
# coarse mesh.  What running-in must do: the liner under ring 1 at TDC gets smoother step by step,
# down to no less than its equilibrium roughness; ring 1's worn face profile grows; the peak liner
# wear rate of the last step is far below the first's; the run-in liner wears less in 400 h than
# new surfaces would.
if "$RS" wear --engine "$ENGINE" --hours 400 --new-surfaces --nx 40 --step-deg 2 --rigid --quiet --out "$T/new" >"$T/new.json" 2>"$T/new.err"; then
    ok "wear 400 h on the new surfaces (coarse rigid mesh)"
else
    bad "wear 400 h on the new surfaces" "$(tail -c 300 "$T/new.err")"
fi
if python3 - "$W" "$T/new.json" "$ENGINE" <<'PY'
import json, re, sys
d5, d1 = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
eq = float(re.search(r"^sigma_runin_m = ([0-9.e+-]+)", open(sys.argv[3]).read(), re.M).group(1))
ri = d5["run_in"]
rows = ri["step_rows"]
n = len(rows)
s = [r["sigma_liner_tdc_ring1_m"] for r in rows]
rel = [r["face_relief_m"][0] for r in rows]
print("  figure running-in: %d cycles, capped %d" % (ri["cycles_run"], ri["capped"]))
print("  figure liner rms under ring 1 at TDC, first steps [um]:", ", ".join("%.3f" % (v * 1e6) for v in s[:12]), "..., %.3f" % (s[-1] * 1e6))
print("  figure ring 1 worn face relief, first steps [um]:", ", ".join("%.2f" % (v * 1e6) for v in rel[:12]), "..., %.2f" % (rel[-1] * 1e6))
print("  figure peak liner wear rate, first and last step [mm/1000 h]: %.4f, %.4f" % (rows[0]["max_liner_wear_rate_m_per_h"] * 1e6, rows[-1]["max_liner_wear_rate_m_per_h"] * 1e6))
print("  figure liner max after 400 h [mm]: run-in %.4f, new surfaces %.4f" % (d5["max_wear_m"] * 1e3, d1["max_wear_m"] * 1e3))
assert ri["enabled"] == 1 and n == ri["cycles_run"] >= 3
assert rows[0]["t0_h"] == 0 and abs(rows[-1]["t1_h"] - 400) < 1e-9
assert all(abs(rows[k]["t1_h"] - rows[k + 1]["t0_h"]) < 1e-9 * 400 for k in range(n - 1))
assert s[0] == 1.8e-6 and all(s[k + 1] <= s[k] for k in range(n - 1)) and s[-1] < 0.8 * s[0] and min(s) >= eq * (1 - 1e-12)
assert rel[0] == 0 and rel[-1] > 1e-6
assert rows[-1]["max_liner_wear_rate_m_per_h"] < 0.2 * rows[0]["max_liner_wear_rate_m_per_h"]
assert d5["max_wear_m"] < d1["max_wear_m"] and d1["run_in"]["enabled"] == 0 and d1["run_in"]["cycles_run"] == 1
PY
then ok "running-in: smoother liner, growing face relief, falling wear rate, less wear than new surfaces"
else bad "running-in: smoother liner, growing face relief, falling wear rate, less wear than new surfaces"
fi
check_awk "liner grid volume = sum of ring Archard volumes (1e-9)" "a < 1e-9" "$vchk"

# ---- cold start, 150 s, coarse mesh (see the header)
t0=$SECONDS
if "$RS" wear --engine "$ENGINE" --hours 1 --start cold --duration-s 150 --nx 40 --step-deg 2 --rigid \
        --out "$T/cold" >"$T/cold.json" 2>"$T/cold.err"; then
    ok "wear cold start 150 s runs ($((SECONDS - t0)) s, nx 40, 2 deg, rigid)"
else
    bad "wear cold start 150 s runs" "$(tail -c 400 "$T/cold.err")"
fi
C="$T/cold/wear.json"
eqm=$(jnum "$C" warm_equivalent_min)
head -1 "$T/cold/start_stages.csv" 2>/dev/null | grep -q '^stage,t0_s,t1_s,fill_in,t_liner_top_k' && ok "start_stages.csv" || bad "start_stages.csv"
nst=$(($(wc -l <"$T/cold/start_stages.csv" 2>/dev/null || echo 1) - 1))
[ "$nst" -eq 6 ] && ok "six cold-start stages" || bad "six cold-start stages" "$nst"
# warming and oil supply rise over the stages
awk -F, 'NR > 2 && ($4 <= f || $5 <= t) { bad++ } NR > 1 { f = $4; t = $5 } END { exit bad > 0 }' "$T/cold/start_stages.csv" &&
    ok "liner temperature and fill fraction rise stage by stage" || bad "liner temperature and fill fraction rise stage by stage"
echo "  figure 150 s of cold start equal warm running [min]: ringwear $(awk -v v="$eqm" 'BEGIN{printf "%.3g", v}') (nx 40, 2 deg, rigid) | study 13.8"
check_awk "cold-start equivalence is a positive number" "a > 0" "$eqm"

summary
exit $?
