#!/usr/bin/env bash
# make demo: the study engine end to end with the reference solver, on coarse meshes so
# that the whole demo takes well under 2.5 min on a 2-core machine (each step's time is
# printed; `make plots` renders the same figures on the default meshes).
# Results land in out/demo/ (CSV, JSON) and out/demo/plots/ (PNG).
set -euo pipefail
BUILD=${1:-build}
ENGINE=host_sim/engines/study_5ring.ini
OUT=out/demo
PL=$OUT/plots
mkdir -p "$OUT" "$PL"
rs=$BUILD/ringsim
# the meshes (named in the plot titles too)
CYCLE_MESH="--nx 40 --step-deg 2"                                  # elastic, axisymmetric (ny 1)
GAP_MESH="--ny 8 --rigid --nx 40 --step-deg 4 --cycles 2"          # gap resolved, rigid
WEAR_MESH="--nx 40 --step-deg 2 --rigid --cycles 2"                # warm 400 h and the cold start
t_start=$(date +%s.%N)
t_last=$t_start
lap() { # print the time of the step just done
    local now
    now=$(date +%s.%N)
    awk -v a="$t_last" -v b="$now" -v s="$1" 'BEGIN { printf "   [%s: %.1f s]\n", s, b - a }'
    t_last=$now
}
echo "== ringwear demo: study engine ($ENGINE), 1050 rpm, full load (coarse meshes: see each step)"
echo "-- cylinder pressure trace -> $OUT/trace.csv"
"$rs" trace --engine "$ENGINE" > "$OUT/trace.csv"
echo "-- inter-ring gas and blowby -> $OUT/gas.csv"
"$rs" gas --engine "$ENGINE" --trace "$OUT/trace.csv" --out "$OUT" --quiet | tee "$OUT/gas_summary.json"
bash host_sim/plots/plot_gas.sh "$OUT/gas.csv" "$PL" > /dev/null
lap "trace, gas, plots"

# the long steps run side by side (2 cores): the comparison (its reference: nx 80, 1 deg,
# elastic; the longest step), the gap-resolved cycle and the wear runs; each job's output
# and time are printed in this order when it is done
LOG=$OUT/logs
mkdir -p "$LOG"
job() { # NAME FUNCTION: run FUNCTION in the background, output in $LOG/NAME.log, seconds in $LOG/NAME.time
    local name=$1
    shift
    (
        t0=$(date +%s.%N)
        "$@" >"$LOG/$name.log" 2>&1
        awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f\n", b - a }' >"$LOG/$name.time"
    ) &
    eval "pid_$name=\$!"
}
finish() { # NAME TITLE: wait for the job, print its output and time
    local pid
    eval "pid=\$pid_$1"
    echo "-- $2"
    if ! wait "$pid"; then
        cat "$LOG/$1.log" >&2
        echo "demo.sh: step $1 failed" >&2
        exit 1
    fi
    cat "$LOG/$1.log"
    echo "   [$1: $(cat "$LOG/$1.time") s, run alongside the other steps]"
}

run_compare() {
    "$rs" compare --engine "$ENGINE" --trace "$OUT/trace.csv" --out "$OUT/compare" --quiet > "$OUT/compare_summary.json"
    python3 - "$OUT/compare_summary.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
print("   ring   min film [um]     W_A dt [N s]       mean |F| [N]      ring wear/cycle [pm]   rel. errors h_min h_rms W_A F")
print("          est     ref       est      ref       est      ref       est      ref")
for r in d["rings"]:
    print("   %4d %7.3f %7.3f  %8.2f %8.2f  %8.1f %8.1f  %8.3f %8.3f     %5.3f %5.3f %5.3f %5.3f" % (
        r["ring"], r["h_min_m"]["est"] * 1e6, r["h_min_m"]["ref"] * 1e6, r["w_asp_int_ns"]["est"], r["w_asp_int_ns"]["ref"],
        r["friction_mean_n"]["est"], r["friction_mean_n"]["ref"], r["ring_wear_cycle_m"]["est"] * 1e12,
        r["ring_wear_cycle_m"]["ref"] * 1e12, r["h_min_rel_err"], r["h_rms_rel_err"], r["w_asp_rel_err"], r["friction_rel_err"]))
l = d["liner"]
print("   liner: deepest bin %.3f pm/cycle (reference %.3f), wear_max_rel_err %.3f over %d bins; reference %s" % (
    l["wear_cycle_max_m"]["est"] * 1e12, l["wear_cycle_max_m"]["ref"] * 1e12, l["wear_max_rel_err"], l["bins_compared"],
    "with elastic deformation" if d["reference"]["elastic"] else "rigid"))
PY
    bash host_sim/plots/plot_compare.sh "$OUT/compare" "$PL" > /dev/null
}

run_gap() {
    # shellcheck disable=SC2086
    "$rs" cycle --engine "$ENGINE" --trace "$OUT/trace.csv" --out "$OUT/cycle_gap" $GAP_MESH --quiet > "$OUT/cycle_gap_summary.json"
    python3 - "$OUT/cycle_gap_summary.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
print("   min film [um] per ring: " + "  ".join("%d: %.3f at %.0f deg" % (r["ring"], r["h_min_m"] * 1e6, r["h_min_deg"]) for r in d["rings"]))
print("   (run time %.1f s; failed steps %d)" % (d["run_time_s"], sum(r["failed_steps"] for r in d["rings"])))
PY
    bash host_sim/plots/plot_cycle.sh --fields-only "$OUT/cycle_gap" "$PL" > /dev/null
}

run_wear() {
    # shellcheck disable=SC2086
    "$rs" wear --engine "$ENGINE" --trace "$OUT/trace.csv" --hours 400 --ntheta 180 $WEAR_MESH --out "$OUT/wear" --quiet > "$OUT/wear_summary.json"
    # shellcheck disable=SC2086
    "$rs" wear --engine "$ENGINE" --trace "$OUT/trace.csv" --hours 1 --start cold --duration-s 150 --stages 4 $WEAR_MESH \
        --out "$OUT/wear_cold" --quiet > "$OUT/wear_cold_summary.json"
    python3 - "$OUT/wear_summary.json" "$OUT/wear_cold_summary.json" "host_sim/plots/study_table2_liner_wear.csv" <<'PY'
import csv, json, sys
w = json.load(open(sys.argv[1]))
c = json.load(open(sys.argv[2]))
rows = [r for r in csv.reader(l for l in open(sys.argv[3]) if not l.startswith("#"))][1:]
m160 = sum(float(r[1]) for r in rows) / len(rows) * 1e6
m350 = sum(float(r[2]) for r in rows) / len(rows) * 1e6
print("   liner wear after %g h: 160 mm %.1f um, 350 mm %.1f um (Table 2: measured mean %.1f / %.1f um, study simulated 30 / 23 um)"
      % (w["hours"], w["wear_at_160mm_m"] * 1e6, w["wear_at_350mm_m"] * 1e6, m160, m350))
print("   deepest liner wear %.0f um at %.1f mm; ring shares of the liner volume %s"
      % (w["max_wear_m"] * 1e6, w["max_wear_depth_m"] * 1e3, " ".join("%.2f" % s for s in w["ring_share"])))
cs = c["cold_start"]
print("   cold start %g s: worth %.2f min of warm running (the study: %.1f min); failed steps in the start stages: %d"
      % (cs["duration_s"], cs["warm_equivalent_min"], cs["study_warm_equivalent_min"], sum(s["failed_steps"] for s in cs["stage_rows"])))
PY
    bash host_sim/plots/plot_wear.sh "$OUT/wear" "$PL" "$OUT/wear_cold" 2>&1 >/dev/null | sed 's/^/   /'
}

job compare run_compare
job gap run_gap
job wear run_wear

echo "-- ring lubrication over the cycle (5 rings, film + asperity contact + force balance; elastic, $CYCLE_MESH, ny 1) -> $OUT/cycle/"
# shellcheck disable=SC2086
"$rs" cycle --engine "$ENGINE" --trace "$OUT/trace.csv" --out "$OUT/cycle" $CYCLE_MESH --quiet > "$OUT/cycle_summary.json"
python3 - "$OUT/cycle_summary.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
print("   ring  min film [um]  at [deg]  mean |F_hydro| [N]  mean |F_asp| [N]  mean power [W]")
for r in d["rings"]:
    print("   %4d  %13.3f  %8.0f  %18.1f  %16.1f  %14.0f" % (r["ring"], r["h_min_m"] * 1e6, r["h_min_deg"],
          r["mean_abs_f_hydro_n"], r["mean_abs_f_asp_n"], r["mean_power_w"]))
print("   (run time %.1f s; min film = nominal gap between the mean planes, negative under asperity contact;"
      " composite roughness 1.84 um)" % d["run_time_s"])
PY
bash host_sim/plots/plot_cycle.sh "$OUT/cycle" "$PL" > /dev/null
lap "cycle + plots"

finish gap "gap-resolved ring faces at TDC, field maps ($GAP_MESH) -> $OUT/cycle_gap/"
finish wear "wear: 400 h warm (Table 2's hours) and a 150 s cold start in 4 stages ($WEAR_MESH, 180 bore-angle bins) -> $OUT/wear/, $OUT/wear_cold/"
finish compare "ECU estimator (firmware, float32, calibration generated from $ENGINE) next to the reference (nx 80, 1 deg, elastic) -> $OUT/compare/"
echo "-- plots ($(find "$PL" -name '*.png' | wc -l)) in $PL/:"
find "$PL" -name '*.png' -printf '%f\n' | sort | sed 's/^/   /'
awk -v a="$t_start" -v b="$(date +%s.%N)" 'BEGIN { printf "== done in %.0f s (after the build): results in out/demo/\n", b - a }'
