#!/usr/bin/env bash
# host_sim/plots/plot_wear.sh on small `ringsim wear` runs (warm and cold, ny = 1,
# rigid, coarse): the data feeding the plots have the expected columns and finite
# values; every expected PNG exists, is a PNG and is not trivially small, and is
# listed on stdout; usage errors and a non-wear directory are refused.  A few seconds.
# Usage: BUILD=build bash tests/sh/test_plot_wear.sh   (from the repository root)
set -u
. tests/sh/lib.sh
BUILD=${BUILD:-build}
RS="$BUILD/ringsim"
PLOT=host_sim/plots/plot_wear.sh
ENGINE=host_sim/engines/study_5ring.ini
MIN_BYTES=4096
lib_tmp
require_exe "ringsim built" "$RS"

# every row after the header: NCOLS fields, all finite numbers
finite_csv() { # FILE NCOLS
    awk -F, -v n="$2" 'NR == 1 { next } NF == 0 { next } NF != n { bad++; next }
        { for (c = 1; c <= NF; c++) if ($c !~ /^[-+]?[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?$/) bad++; rows++ }
        END { exit !(rows > 0 && bad == 0) }' "$1"
}
# header exactly HDR and finite values in every column
data_ok() { # FILE HDR
    local n
    n=$(echo "$2" | tr ',' '\n' | wc -l)
    if head -1 "$1" | grep -qxF "$2" && finite_csv "$1" "$n"; then
        ok "$(basename "$(dirname "$1")")/$(basename "$1"): $n finite columns"
    else
        bad "$(basename "$(dirname "$1")")/$(basename "$1"): $n finite columns" "$(head -2 "$1" | tr '\n' ' ' | head -c 300)"
    fi
}

small="--nx 20 --step-deg 2 --rigid --cycles 2 --quiet"
# shellcheck disable=SC2086
if "$RS" wear --engine "$ENGINE" --hours 400 --ntheta 36 --out "$T/warm" $small >/dev/null 2>"$T/err" &&
    "$RS" wear --engine "$ENGINE" --hours 1 --start cold --stages 2 --out "$T/cold" $small >/dev/null 2>>"$T/err"; then
    ok "ringsim wear small warm and cold runs"
else
    bad "ringsim wear small warm and cold runs" "$(head -c 300 "$T/err")"
    summary
    exit 1
fi
rings="wear_ring1_m,wear_ring2_m,wear_ring3_m,wear_ring4_m,wear_ring5_m"
data_ok "$T/warm/liner_profile.csv" "depth_m,wear_m,$rings"
data_ok "$T/warm/liner_wear.csv" "depth_m,theta_deg,wear_m,$rings"
data_ok "$T/cold/liner_profile.csv" "depth_m,wear_m,$rings,wear_start_m,wear_warm_same_time_m"
for r in 1 2 3 4 5; do data_ok "$T/warm/ring${r}_wear.csv" "x_m,y_m,wear_m"; done
nth=$(awk -F, 'NR > 1 && NF > 3 { print $2 }' "$T/warm/liner_wear.csv" | sort -u | wc -l)
if [ "$nth" -eq 36 ]; then ok "liner_wear.csv: 36 bore-angle bins"; else bad "liner_wear.csv: 36 bore-angle bins" "$nth"; fi
# the values the titles quote
check "wear.json: the wear at 160 and 350 mm and the mesh" \
    grep -q '"nx":20,"ny":1,"step_deg":2,"ny_elastic":0.*"wear_at_160mm_m":[0-9].*"wear_at_350mm_m":[0-9]' "$T/warm/wear.json"
check "cold wear.json: the warm equivalent" grep -q '"warm_equivalent_min":[0-9]' "$T/cold/wear.json"

if bash "$PLOT" "$T/warm" "$T/png" "$T/cold" >"$T/plot.out" 2>"$T/plot.err"; then
    ok "plot_wear.sh exit 0"
else
    bad "plot_wear.sh exit 0" "$(head -c 500 "$T/plot.err")"
fi
# nothing on stderr bar a gnuplot install and the warning on failed start steps
if ! grep -v -e 'installing gnuplot-nox' -e '^plot_wear.sh: warning: .* failed steps in the start stages$' "$T/plot.err" | grep -q .; then
    ok "plot_wear.sh quiet on stderr"
else
    bad "plot_wear.sh quiet on stderr" "$(head -c 500 "$T/plot.err")"
fi
expected="wear_rings.png wear_liner_rings.png wear_liner_total.png wear_measured.png wear_cold_start.png"
for png in $expected; do
    f="$T/png/$png"
    if [ ! -f "$f" ]; then
        bad "$png exists"
        continue
    fi
    magic=$(head -c 8 "$f" | od -An -tx1 | tr -d ' \n')
    size=$(wc -c <"$f")
    if [ "$magic" != "89504e470d0a1a0a" ]; then
        bad "$png is a PNG" "magic $magic"
    elif [ "$size" -le "$MIN_BYTES" ]; then
        bad "$png is a PNG > $MIN_BYTES B" "$size bytes"
    else
        ok "$png is a PNG of $size B"
    fi
    grep -qxF "$f" "$T/plot.out" || bad "$png listed on stdout"
done
if [ "$(wc -l <"$T/plot.out")" -eq 5 ]; then ok "stdout lists 5 PNGs"; else bad "stdout lists 5 PNGs" "$(cat "$T/plot.out")"; fi
# without the cold run: no Fig. 21, the rest as before
if bash "$PLOT" "$T/warm" "$T/png2" >"$T/plot2.out" 2>&1 && [ "$(wc -l <"$T/plot2.out")" -eq 4 ] &&
    [ ! -e "$T/png2/wear_cold_start.png" ]; then
    ok "warm only: four PNGs"
else
    bad "warm only: four PNGs" "$(head -c 300 "$T/plot2.out")"
fi
# ---- refusals
bash "$PLOT" >/dev/null 2>&1
rc=$?
if [ "$rc" -eq 2 ]; then ok "no arguments: exit 2"; else bad "no arguments: exit 2" "exit $rc"; fi
mkdir -p "$T/empty"
bash "$PLOT" "$T/empty" "$T/png3" >/dev/null 2>"$T/err"
rc=$?
if [ "$rc" -eq 1 ] && grep -q 'plot_wear.sh: cannot read' "$T/err" && [ ! -e "$T/png3" ]; then
    ok "not a wear directory: exit 1, nothing written"
else
    bad "not a wear directory: exit 1, nothing written" "exit $rc: $(head -c 300 "$T/err")"
fi
bash "$PLOT" "$T/warm" "$T/png4" "$T/warm" >/dev/null 2>"$T/err"
rc=$?
if [ "$rc" -eq 1 ] && grep -q 'not a ringsim wear --start cold' "$T/err"; then
    ok "warm dir as cold dir refused"
else
    bad "warm dir as cold dir refused" "exit $rc"
fi

summary
exit $?
