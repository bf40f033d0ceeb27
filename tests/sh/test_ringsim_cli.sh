#!/usr/bin/env bash
# CLI tests of build/ringsim: help on every verb, usage errors (exit 2) and
# bad input (exit 1) and I/O errors (exit 3) each give exactly one stderr
# line, --out is never half-written, and the trace/gas verbs produce
# well-formed output.  Exit codes: docs/CLI.md.  Every option of every
# program: tests/sh/test_cli_options.sh.
# Usage: BUILD=build bash tests/sh/test_ringsim_cli.sh   (from the repository root)
set -u
BUILD=${BUILD:-build}
RS="$BUILD/ringsim"
ENGINE=host_sim/engines/study_5ring.ini
. tests/sh/lib.sh
lib_tmp

require_exe "ringsim built" "$RS"

# ---- help
for v in "" trace gas; do
    if "$RS" $v --help >"$T/out" 2>"$T/err" && grep -q "^usage: ringsim" "$T/out" && [ ! -s "$T/err" ]; then
        ok "help ${v:-main}"
    else
        bad "help ${v:-main}" "$(head -c 200 "$T/err")"
    fi
done

# ---- usage errors: exit 2, one line
expect "no verb" 2 "missing verb" "$RS"
expect "unknown verb" 2 "unknown verb 'frobnicate'" "$RS" frobnicate
expect "unknown flag gas" 2 "unknown option '--bogus'" "$RS" gas --bogus
expect "unknown flag trace" 2 "unknown option '-x'" "$RS" trace -x
expect "missing engine" 2 "missing --engine" "$RS" gas --out "$T/o"
expect "missing out" 2 "missing --out" "$RS" gas --engine "$ENGINE"
expect "flag without value" 2 "needs a value" "$RS" trace --engine
expect "bad load" 2 "--load: expected a number in \(0, 2\], got '2.5'" "$RS" trace --engine "$ENGINE" --load 2.5
expect "bad rpm" 2 "--rpm: expected a number" "$RS" trace --engine "$ENGINE" --rpm abc
expect "load with trace" 2 "--load applies" "$RS" gas --engine "$ENGINE" --trace x.csv --load 1 --out "$T/o"

# ---- bad input: exit 1, one line FILE:LINE; a file that cannot be opened or written: exit 3
sed 's/^bore_m = 0.280 /bore_m = 0.28x /' "$ENGINE" >"$T/bad_num.ini"
expect "config bad number" 1 "bad_num.ini:[0-9]+: \[engine\] key 'bore_m': expected a number" \
    "$RS" trace --engine "$T/bad_num.ini"
sed '/^wiebe_m/d' "$ENGINE" >"$T/missing.ini"
expect "config missing key" 1 "missing.ini:[0-9]+: \[combustion\] key 'wiebe_m': missing" \
    "$RS" gas --engine "$T/missing.ini" --out "$T/o"
printf '[engine]\nbore_mm = 1\n' >"$T/unknown.ini"
expect "config unknown key" 1 "unknown.ini:2: \[engine\] key 'bore_mm': unknown key" \
    "$RS" trace --engine "$T/unknown.ini"
expect "config missing file" 3 "cannot open" "$RS" trace --engine "$T/nope.ini"
printf 'crank_deg,p_cyl_pa\n0,1e5\n10,1e5\n5,2e5\n' >"$T/bad_order.csv"
expect "trace out of order" 1 "bad_order.csv:4: field 'crank_deg'" \
    "$RS" gas --engine "$ENGINE" --trace "$T/bad_order.csv" --out "$T/o"
expect "out is a file" 3 "not a directory" "$RS" gas --engine "$ENGINE" --out "$T/bad_num.ini"

# ---- nothing half-written: a failed run leaves --out untouched
mkdir -p "$T/keep"
echo "previous" >"$T/keep/gas.csv"
"$RS" gas --engine "$ENGINE" --trace "$T/bad_order.csv" --out "$T/keep" >/dev/null 2>&1
if [ "$(cat "$T/keep/gas.csv")" = "previous" ] && [ "$(ls "$T/keep" | wc -l)" -eq 1 ]; then
    ok "failed run leaves out dir untouched"
else
    bad "failed run leaves out dir untouched" "$(ls -la "$T/keep")"
fi
mkdir -p "$T/empty"
"$RS" gas --engine "$T/missing.ini" --out "$T/empty" >/dev/null 2>&1
if [ -z "$(ls -A "$T/empty")" ]; then ok "failed run creates no file"; else bad "failed run creates no file" "$(ls -A "$T/empty")"; fi
# non-converging run (max_cycles = 1): error, nothing written
sed 's/^max_cycles = 200/max_cycles = 1/' "$ENGINE" >"$T/short.ini"
expect "no convergence" 1 "no periodic steady state" "$RS" gas --engine "$T/short.ini" --out "$T/empty" --quiet
if [ -z "$(ls -A "$T/empty")" ]; then ok "no-convergence writes nothing"; else bad "no-convergence writes nothing" "$(ls -A "$T/empty")"; fi

# ---- trace verb
if "$RS" trace --engine "$ENGINE" >"$T/trace.csv" 2>"$T/err"; then
    rows=$(($(wc -l <"$T/trace.csv") - 1))
    peak=$(awk -F, 'NR > 1 && $2 > m { m = $2; a = $1 } END { printf "%.6g %.6g", m, a }' "$T/trace.csv")
    if [ "$(head -1 "$T/trace.csv")" = "crank_deg,p_cyl_pa,speed_rpm" ] && [ "$rows" -eq 1440 ] &&
        awk -v p="$peak" 'BEGIN { split(p, v, " "); exit !(v[1] > 13.0e6 && v[1] < 13.4e6 && v[2] > 355 && v[2] < 390) }'; then
        ok "trace full load: 1440 rows, peak $peak"
    else
        bad "trace full load" "rows $rows peak $peak header $(head -1 "$T/trace.csv")"
    fi
else
    bad "trace full load" "$(cat "$T/err")"
fi
"$RS" trace --engine "$ENGINE" --load 0.5 --rpm 900 >"$T/part.csv" 2>/dev/null
pk_part=$(awk -F, 'NR > 1 && $2 > m { m = $2 } END { print m }' "$T/part.csv")
if awk -v a="$pk_part" 'BEGIN { exit !(a > 3e6 && a < 13.3e6) }' && grep -q ',900$' "$T/part.csv"; then
    ok "trace part load / other speed (peak $pk_part Pa)"
else
    bad "trace part load / other speed" "peak $pk_part"
fi

# ---- gas verb on the study engine, from the trace file
if "$RS" gas --engine "$ENGINE" --trace "$T/trace.csv" --out "$T/run" --quiet >"$T/json" 2>"$T/err"; then
    hdr=$(head -1 "$T/run/gas.csv")
    want="crank_deg,p_cyl_pa,p1_pa,p2_pa,p3_pa,p4_pa,mdot1_kgps,mdot2_kgps,mdot3_kgps,mdot4_kgps,mdot5_kgps"
    rows=$(($(wc -l <"$T/run/gas.csv") - 1))
    if [ "$hdr" = "$want" ] && [ "$rows" -eq 1441 ] && [ "$(ls "$T/run" | wc -l)" -eq 1 ]; then
        ok "gas.csv header and 1441 rows, no temp files"
    else
        bad "gas.csv header and rows" "$hdr / $rows rows / $(ls "$T/run")"
    fi
    if [ "$(wc -l <"$T/json")" -eq 1 ] &&
        python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["converged"] and d["blowby_lpm_std"] > 0 and len(d["peak_p_pa"]) == 4 and d["cycles"] >= 3' "$T/json" 2>/dev/null; then
        ok "gas JSON summary is one valid line"
    else
        bad "gas JSON summary" "$(head -c 400 "$T/json")"
    fi
    # the same run from the built-in synthetic trace gives the same blowby
    "$RS" gas --engine "$ENGINE" --out "$T/run2" --quiet >"$T/json2" 2>/dev/null
    if python3 -c 'import json,sys; a=json.load(open(sys.argv[1]))["blowby_kg_per_cycle"]; b=json.load(open(sys.argv[2]))["blowby_kg_per_cycle"]; assert abs(a-b) <= 1e-5*abs(b)' "$T/json" "$T/json2" 2>/dev/null; then
        ok "trace file round trip gives the same blowby"
    else
        bad "trace file round trip" "$(cat "$T/json") // $(cat "$T/json2")"
    fi
else
    bad "gas run" "$(tail -3 "$T/err")"
fi
# progress goes to stderr, not stdout
"$RS" gas --engine "$ENGINE" --out "$T/run3" >"$T/json3" 2>"$T/err3"
if grep -q "cycle 1:" "$T/err3" && [ "$(wc -l <"$T/json3")" -eq 1 ]; then ok "progress on stderr"; else bad "progress on stderr"; fi

# a trace that cannot stand for a whole cycle (2 samples, or only 0..9.5 deg) is refused, not
# interpolated across 710 deg and reported converged
printf 'crank_deg,p_cyl_pa\n0,1e5\n360,1e7\n' >"$T/two.csv"
awk 'BEGIN { print "crank_deg,p_cyl_pa"; for (i = 0; i <= 19; ++i) printf "%.1f,%g\n", i * 0.5, 1e5 + 1e4 * i }' >"$T/short_span.csv"
expect "gas: 2-sample trace refused" 1 "two.csv: 2 samples leave a gap of 360 deg" "$RS" gas --engine "$ENGINE" --trace "$T/two.csv" --out "$T/never1" --quiet
expect "gas: 0..9.5 deg trace refused" 1 "short_span.csv: 20 samples leave a gap of 710.5 deg after 9.5 deg" "$RS" gas --engine "$ENGINE" --trace "$T/short_span.csv" --out "$T/never2" --quiet
expect "play: 0..9.5 deg trace refused" 1 "short_span.csv: 20 samples leave a gap" timeout 20 "$RS" play --can loopback --engine "$ENGINE" --trace "$T/short_span.csv"

# a trace in bar under the p_cyl_pa header (1..133 "Pa") is refused, not run to negative blowby
"$RS" trace --engine "$ENGINE" 2>/dev/null | awk -F, 'NR == 1 { print; next } { printf "%s,%.4f,%s\n", $1, $2 / 1e5, $3 }' >"$T/bar.csv"
expect "gas: trace in bar refused" 1 "bar.csv: p_cyl_pa .* below 10000 Pa absolute.*bar or MPa" "$RS" gas --engine "$ENGINE" --trace "$T/bar.csv" --out "$T/never3" --quiet

# a heat-release parameter outside its physical range (a 1e-300 deg burn used to calibrate to a 9.6 MPa
# peak with exit 0) is refused at load, FILE:LINE and key, by every verb that builds a trace from the
# engine file; the valid file works (the trace checks above)
sed 's/^burn_duration_deg = 60 /burn_duration_deg = 1e-300 /' "$ENGINE" >"$T/burn.ini"
bl=$(grep -n '^burn_duration_deg' "$T/burn.ini" | cut -d: -f1)
burn_msg="burn.ini:$bl: \[combustion\] key 'burn_duration_deg': expected a number in \[10, 180\], got '1e-300'"
expect "trace: 1e-300 deg burn refused" 1 "$burn_msg" timeout 20 "$RS" trace --engine "$T/burn.ini"
expect "gas: 1e-300 deg burn refused" 1 "$burn_msg" timeout 20 "$RS" gas --engine "$T/burn.ini" --out "$T/nb1" --quiet
expect "cycle: 1e-300 deg burn refused" 1 "$burn_msg" timeout 20 "$RS" cycle --engine "$T/burn.ini" --out "$T/nb2" --quiet
expect "wear: 1e-300 deg burn refused" 1 "$burn_msg" timeout 20 "$RS" wear --engine "$T/burn.ini" --hours 1 --out "$T/nb3" --quiet
expect "compare: 1e-300 deg burn refused" 1 "$burn_msg" timeout 20 "$RS" compare --engine "$T/burn.ini" --quiet
expect "play: 1e-300 deg burn refused" 1 "$burn_msg" timeout 20 "$RS" play --can loopback --engine "$T/burn.ini" --cycles 1 --rate ecu
sed 's/^wiebe_m = 0.9 /wiebe_m = 10 /' "$ENGINE" >"$T/wiebe.ini"
expect "trace: Wiebe m 10 refused" 1 "wiebe.ini:[0-9]+: \[combustion\] key 'wiebe_m': expected a number in \[0, 5\]" "$RS" trace --engine "$T/wiebe.ini"
sed 's/^soc_deg = 355 /soc_deg = 100 /' "$ENGINE" >"$T/soc.ini"
expect "trace: start of combustion 100 deg refused" 1 "soc.ini:[0-9]+: \[combustion\] key 'soc_deg'" "$RS" trace --engine "$T/soc.ini"

# play --can loopback runs the in-process ECU on the built-in calibration: an engine file it was not
# made from (a 320 mm bore) is refused, not played against the study's maps (issue 17); more
# cylinders than the engine has, too
sed 's/^bore_m = 0.280 /bore_m = 0.320 /' "$ENGINE" >"$T/b320.ini"
expect "play: an engine the calibration was not made for refused" 1 "b320.ini' \(id [0-9a-f]+\) does not match the calibration \(made for 'study_5ring.ini'" \
    timeout 20 "$RS" play --can loopback --engine "$T/b320.ini" --cycles 1 --rate ecu
expect "play: more cylinders than the engine has refused" 2 "--cylinders 17: .* has 16" \
    timeout 20 "$RS" play --can loopback --engine "$ENGINE" --cycles 1 --rate ecu --cylinders 17

# play: a trace sample the PCYL frame cannot carry (0..32.1275 MPa) is refused at its line instead of
# being clamped; samples the ECU's estimator rejects fail the run (exit 1, counted on stdout), where a
# 999 MPa trace used to be clamped, rejected by the ECU sample by sample, with exit 0
awk 'BEGIN { print "crank_deg,p_cyl_pa"; for (i = 0; i < 720; ++i) printf "%d,%s\n", i, i == 300 ? "9.99e8" : "2e6" }' >"$T/p999.csv"
expect "play: 999 MPa sample refused at its line" 1 "p999.csv:302: field 'p_cyl_pa': expected a number in \(0, 3.21275e\+07\] Pa \(the PCYL frame" \
    timeout 20 "$RS" play --can loopback --engine "$ENGINE" --trace "$T/p999.csv" --cycles 1 --rate ecu
# a 40 MPa engine (its [limits] widened with it: the configuration requires the rated peak validated)
sed -e 's/^p_peak_pa = 13.3e6 /p_peak_pa = 40e6 /' -e 's/^accept_p_max_pa = 25e6 /accept_p_max_pa = 45e6 /' \
    -e 's/^valid_p_max_pa = 16e6 /valid_p_max_pa = 40e6 /' "$ENGINE" >"$T/p40.ini"
expect "play: a 40 MPa synthetic trace refused" 1 "p40.ini: the synthetic trace peaks at [0-9.e+]+ Pa .*above the PCYL frame" \
    timeout 20 "$RS" play --can loopback --engine "$T/p40.ini" --cycles 1 --rate ecu
# 30 MPa: the frame carries it, the ECU's estimator (0..25 MPa, the calibration's p_max_pa) rejects it
awk 'BEGIN { print "crank_deg,p_cyl_pa"; for (i = 0; i < 720; ++i) printf "%d,%s\n", i, "3e7" }' >"$T/p30.csv"
expect "play: samples the ECU rejects fail the run" 1 "the ECU rejected 528 of the 528 samples .*est_rej_range 528" \
    timeout 20 "$RS" play --can loopback --engine "$ENGINE" --trace "$T/p30.csv" --cycles 3 --rate ecu
ok_if "play: rejected samples in the summary" 'grep -q "^play samples accepted 0 rejected 528 nan 0 range 528 order 0 time 0$" "$T/out"' \
    "$(grep '^play samples' "$T/out")"
if timeout 20 "$RS" play --can loopback --engine "$ENGINE" --cycles 3 --rate realtime >"$T/play_ok.txt" 2>"$T/play_ok.err" &&
    grep -q "^play samples accepted 528 rejected 0 nan 0 range 0 order 0 time 0$" "$T/play_ok.txt" && [ ! -s "$T/play_ok.err" ]; then
    ok "play: the study engine, every sample accepted, exit 0"
else
    bad "play: the study engine, every sample accepted, exit 0" "$(grep '^play samples' "$T/play_ok.txt") $(head -c 300 "$T/play_ok.err")"
fi

# play faster than real time (issue 14 finding 5): the ECU's time check drops the samples whose
# crank advance its clock and EEC1 cannot explain, so no cycle and no wear is credited, and play
# says so (it used to credit 19 cycles played in 0.45 s, exit 0)
expect "play --rate max: the ECU's time check drops it" 1 "the ECU dropped [0-9]+ samples whose crank advance disagreed with its clock" \
    timeout 30 "$RS" play --can loopback --engine "$ENGINE" --cycles 20 --rate max
ok_if "play --rate max: no cycle credited" 'grep -q "^play diag est_cycles 0$" "$T/out" && grep -q "^play diag sample_time [1-9]" "$T/out"' \
    "$(grep -E '^play diag (est_cycles|sample_time) ' "$T/out" | tr '\n' ' ')"
expect "play --ecu-bench refused by the product" 1 "ringsim play: --ecu-bench: this build's ECU has no bench mode" \
    "$RS" play --can loopback --engine "$ENGINE" --cycles 1 --ecu-bench
expect "play --ecu-bench only for loopback" 2 "ringsim play: --ecu-bench is for --can loopback" \
    "$RS" play --can vcan0 --engine "$ENGINE" --cycles 1 --ecu-bench

# play --replay: a timestamp that is not finite, runs backwards or lies beyond a day after the
# first frame is bad input, named by file and line (it used to hang or overflow the pacing clock)
printf '(1700000000.000000) vcan0 18FF21F9#0102030405060708\n(nan) vcan0 18FF21F9#0102030405060708\n' >"$T/r_nan.log"
printf '(1700000000.000000) vcan0 18FF21F9#0102030405060708\n(1699999990.000000) vcan0 18FF21F9#0102030405060708\n' >"$T/r_back.log"
printf '(1700000000.000000) vcan0 18FF21F9#01020304\n(1e300) vcan0 18FF21F9#01020304\n' >"$T/r_huge.log"
expect "replay nan timestamp" 1 "r_nan.log:2: timestamp" timeout 20 "$RS" play --can loopback --replay "$T/r_nan.log"
expect "replay backward timestamp" 1 "r_back.log:2: timestamp .* before" timeout 20 "$RS" play --can loopback --replay "$T/r_back.log"
expect "replay huge timestamp" 1 "r_huge.log:2: timestamp" timeout 20 "$RS" play --can loopback --replay "$T/r_huge.log"

summary
exit $?
