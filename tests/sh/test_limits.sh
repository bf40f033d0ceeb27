#!/usr/bin/env bash
# The estimator's input limits (engine file [limits], docs/ESTIMATOR.md "Limits"):
#  - the accepted range is not hard-coded: no literal of it in the calibration generator or the
#    application (the values come from the engine file, once);
#  - gen_cal takes [limits] from the file it is given: another engine file, another header;
#  - `ringsim compare --trace LOG` on logs at 1260 rpm (accepted: the overspeed trip; above the
#    validated 1155 rpm) and at a 20 MPa peak (accepted; above the validated 16 MPa): every cycle
#    with a verdict is out of calibration (est_verdict 512 = RW_PLAUS_F_OOC, est_ooc), compared and
#    not flagged, and its credited ring wear (the estimate times ooc_wear_factor) is not below the
#    reference's.
# Usage: BUILD=build bash tests/sh/test_limits.sh
set -u
BUILD=${BUILD:-build}
RS="$BUILD/ringsim"
GEN="$BUILD/host/gen_cal"
ENGINE=host_sim/engines/study_5ring.ini
. tests/sh/lib.sh
lib_tmp
require_exe "ringsim built" "$RS"
require_exe "gen_cal built" "$GEN"

# no second copy of the range (the former 0..25 MPa, 100..2000 rpm literals)
if grep -nE '25e6|25\.0e6|2000\.0f?|rpm_(min|max) = [0-9]|p_max_pa = [0-9]' host_sim/calgen/rs_calgen.c \
    firmware/app/rw_app.c > "$T/lit.txt"; then
    bad "no literal input range in rs_calgen.c / rw_app.c" "$(head -3 "$T/lit.txt" | tr '\n' ' ')"
else
    ok "no literal input range in rs_calgen.c / rw_app.c"
fi

# gen_cal: the header carries the file's [limits]
sed -e 's/^accept_rpm_max = 1260 /accept_rpm_max = 1200 /; s/^valid_rpm_max = 1155 /valid_rpm_max = 1100 /' \
    -e 's/^valid_p_max_pa = 16e6 /valid_p_max_pa = 17.5e6 /; s/^ooc_wear_factor = 1.2 /ooc_wear_factor = 1.4 /' \
    -e 's/^accept_p_max_pa = 25e6 /accept_p_max_pa = 30e6 /; s/^accept_rpm_min = 100 /accept_rpm_min = 150 /' \
    -e 's/^valid_rpm_min = 500 /valid_rpm_min = 550 /' "$ENGINE" > "$T/eng.ini"
if "$GEN" "$T/eng.ini" "$T/cal.h" rw_cal_t1 "$T/cal.cal" > "$T/gen.log" 2>&1; then
    want='.p_min_pa = 0.00000000e+00f .p_max_pa = 3.00000000e+07f .rpm_min = 1.50000000e+02f .rpm_max = 1.20000000e+03f .valid_p_max_pa = 1.75000000e+07f .valid_rpm_min = 5.50000000e+02f .valid_rpm_max = 1.10000000e+03f .ooc_wear_factor = 1.39999998e+00f'
    got=$(grep -oE '\.(p_min_pa|p_max_pa|rpm_min|rpm_max|valid_p_max_pa|valid_rpm_min|valid_rpm_max|ooc_wear_factor) = [^,]*' "$T/cal.h" | tr '\n' ' ' | sed 's/ $//')
    ok_if "gen_cal writes the engine file's [limits]" '[ "$got" = "$want" ]' "$got"
else
    bad "gen_cal on a changed [limits]" "$(tail -2 "$T/gen.log")"
fi
# and refuses a validated range outside the accepted one (rs_config's check)
sed -e 's/^valid_rpm_max = 1155 /valid_rpm_max = 1300 /' "$ENGINE" > "$T/bad.ini"
"$GEN" "$T/bad.ini" "$T/bad.h" rw_cal_t2 "$T/bad.cal" > "$T/bad.log" 2>&1; rc=$?
# refused for the reason (the configuration's check names the key), not as a usage error
ok_if "gen_cal refuses valid_rpm_max above accept_rpm_max" '[ $rc -eq 1 ] && [ ! -e "$T/bad.h" ] && [ ! -e "$T/bad.cal" ] && grep -q "valid_rpm_max" "$T/bad.log"' \
    "exit $rc: $(head -1 "$T/bad.log")"

# logs of the study engine, its own traces, outside the validated range: every cycle with a verdict
# out of calibration, compared, credited conservatively (the credited wear, estimate x
# ooc_wear_factor, at least the reference's on every ring)
ooc_log() { # NAME WHAT LOG-ARGS...
    local name=$1 what=$2 out
    shift 2
    "$RS" log --engine "$ENGINE" --scenario steady --cycles 3 "$@" --out "$T/$name.csv" 2>/dev/null
    if "$RS" compare --engine "$ENGINE" --trace "$T/$name.csv" --quiet > "$T/$name.json" 2>"$T/$name.err"; then
        if out=$(python3 - "$T/$name.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
cyc = [c for c in d["cycles"] if c["est_verdict"] is not None]
assert len(cyc) == 2 and d["est_cycles_ooc"] == 2, (len(cyc), d["est_cycles_ooc"])
for c in cyc:
    assert c["est_verdict"] == 512 and c["est_ooc"] and not c["est_flagged"] and c["compared"], c
rat = [r["ring_wear_cycle_m"]["est"] / r["ring_wear_cycle_m"]["ref"] for c in cyc for r in c["rings"]]
assert min(rat) >= 1.0, rat
print("credited / reference ring wear %.3f .. %.3f" % (min(rat), max(rat)))
PY
        ); then
            ok "compare at $what: out of calibration, compared, $out"
        else
            bad "compare at $what" "$out"
        fi
    else
        bad "compare --trace a log at $what" "$(tail -2 "$T/$name.err")"
    fi
}
ooc_log l1260 "1260 rpm (the overspeed trip), full load" --rpm 1260
ooc_log l20 "a 20 MPa overload (load 1.61, 1050 rpm)" --load 1.61
summary
exit $?
