#!/usr/bin/env bash
# host_sim/plots/plot_cycle.sh on two small `ringsim cycle` runs: axisymmetric (ny 1,
# rigid, coarse) -> crank-angle plots and the axial field plot; gap-resolved (ny 8,
# rigid, very coarse, two snapshot angles) with --fields-only -> the field maps.
# The data feeding the plots have the expected columns and finite values; every
# expected PNG exists, is a PNG and is not trivially small, and is listed on stdout;
# usage errors and a non-cycle directory are refused.  A few seconds.
# Usage: BUILD=build bash tests/sh/test_plot_cycle.sh   (from the repository root)
set -u
. tests/sh/lib.sh
BUILD=${BUILD:-build}
RS="$BUILD/ringsim"
PLOT=host_sim/plots/plot_cycle.sh
ENGINE=host_sim/engines/study_5ring.ini
MIN_BYTES=4096
MIN_MAP_BYTES=40000
lib_tmp
require_exe "ringsim built" "$RS"

# every row after the header: NCOLS fields, all finite numbers
finite_csv() { # FILE NCOLS
    awk -F, -v n="$2" 'NR == 1 { next } NF == 0 { next } NF != n { bad++; next }
        { for (c = 1; c <= NF; c++) if ($c !~ /^[-+]?[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?$/) bad++; rows++ }
        END { exit !(rows > 0 && bad == 0) }' "$1"
}
png_ok() { # FILE MINBYTES LISTING
    local f=$1 png magic size
    png=$(basename "$f")
    if [ ! -f "$f" ]; then
        bad "$png exists"
        return
    fi
    magic=$(head -c 8 "$f" | od -An -tx1 | tr -d ' \n')
    size=$(wc -c <"$f")
    if [ "$magic" != "89504e470d0a1a0a" ]; then
        bad "$png is a PNG" "magic $magic"
    elif [ "$size" -le "$2" ]; then
        bad "$png is a PNG > $2 B" "$size bytes"
    else
        ok "$png is a PNG of $size B"
    fi
    grep -qxF "$f" "$3" || bad "$png listed on stdout"
}
quiet() { # NAME STDERRFILE: nothing on stderr bar the note of a gnuplot install
    if ! grep -v 'installing gnuplot-nox' "$2" | grep -q .; then ok "$1 quiet on stderr"; else bad "$1 quiet on stderr" "$(head -c 500 "$2")"; fi
}

# ---- axisymmetric run: crank-angle plots and the fields over x
if "$RS" cycle --engine "$ENGINE" --out "$T/cyc" --ny 1 --rigid --nx 20 --step-deg 2 --cycles 2 --quiet \
        >"$T/run.json" 2>"$T/run.err"; then
    ok "ringsim cycle small run (ny 1)"
else
    bad "ringsim cycle small run (ny 1)" "$(head -c 300 "$T/run.err")"
    summary
    exit 1
fi
nring=$(find "$T/cyc" -maxdepth 1 -name "ring*.csv" | wc -l)
if [ "$nring" -eq 5 ]; then ok "five ring CSVs"; else bad "five ring CSVs" "found $nring"; fi
hdr='crank_deg,h_min_m,h0_m,w_hydro_n,w_asp_n,f_hydro_n,f_asp_n,power_w,heat_flux_wpm2,p_back_pa,t_film_k,p_max_pa,residual_rel,flank'
for r in $(seq 1 "$nring"); do
    if head -1 "$T/cyc/ring$r.csv" | grep -qxF "$hdr" && finite_csv "$T/cyc/ring$r.csv" 14 &&
        [ "$(awk 'NR > 1 && NF' "$T/cyc/ring$r.csv" | wc -l)" -eq 360 ]; then
        ok "ring$r.csv: 14 columns, 360 finite rows"
    else
        bad "ring$r.csv: 14 columns, 360 finite rows" "$(head -2 "$T/cyc/ring$r.csv")"
    fi
    if head -1 "$T/cyc/field_ring${r}_360.csv" | grep -qx 'x_m,y_m,p_pa,h_m,v_m,p_asp_pa' && finite_csv "$T/cyc/field_ring${r}_360.csv" 6; then
        ok "field_ring${r}_360.csv: 6 finite columns"
    else
        bad "field_ring${r}_360.csv: 6 finite columns" "$(head -2 "$T/cyc/field_ring${r}_360.csv")"
    fi
done
check "cycle.json names the mesh" grep -q '"nx":20,"ny":1,' "$T/cyc/cycle.json"

if bash "$PLOT" "$T/cyc" "$T/png" >"$T/plot.out" 2>"$T/plot.err"; then
    ok "plot_cycle.sh exit 0"
else
    bad "plot_cycle.sh exit 0" "$(head -c 500 "$T/plot.err")"
fi
quiet "plot_cycle.sh" "$T/plot.err"
expected="cycle_friction.png cycle_heat_flux.png cycle_min_film.png field_axial_tdc.png"
for png in $expected; do png_ok "$T/png/$png" "$MIN_BYTES" "$T/plot.out"; done
nlisted=$(wc -l <"$T/plot.out")
nexp=$(echo "$expected" | wc -w)
if [ "$nlisted" -eq "$nexp" ]; then ok "stdout lists $nexp PNGs"; else bad "stdout lists $nexp PNGs" "listed $nlisted"; fi

# ---- gap-resolved run, two snapshot angles: the field maps (one colour scale over all)
if "$RS" cycle --engine "$ENGINE" --out "$T/gap" --ny 8 --rigid --nx 10 --step-deg 8 --cycles 2 --snap-deg 360,400 --quiet \
        >"$T/gap.json" 2>"$T/gap.err"; then
    ok "ringsim cycle small gap-resolved run (ny 8)"
else
    bad "ringsim cycle small gap-resolved run (ny 8)" "$(head -c 300 "$T/gap.err")"
    summary
    exit 1
fi
for f in "$T"/gap/field_ring1_360.csv "$T"/gap/field_ring5_400.csv; do
    rows=$(awk -F, 'NR > 1 && NF >= 6 { print $2 }' "$f" | sort -u | wc -l)
    if finite_csv "$f" 6 && [ "$rows" -eq 8 ]; then
        ok "$(basename "$f"): 6 finite columns, 8 circumferential rows"
    else
        bad "$(basename "$f"): 6 finite columns, 8 circumferential rows" "rows $rows"
    fi
done
if bash "$PLOT" --fields-only "$T/gap" "$T/maps" >"$T/maps.out" 2>"$T/maps.err"; then
    ok "plot_cycle.sh --fields-only exit 0"
else
    bad "plot_cycle.sh --fields-only exit 0" "$(head -c 500 "$T/maps.err")"
fi
quiet "plot_cycle.sh --fields-only" "$T/maps.err"
expected=""
for tag in tdc 400deg; do
    for q in pressure film contact; do expected="$expected field_map_${q}_$tag.png"; done
done
for png in $expected; do png_ok "$T/maps/$png" "$MIN_MAP_BYTES" "$T/maps.out"; done
nlisted=$(wc -l <"$T/maps.out")
if [ "$nlisted" -eq 6 ] && [ ! -e "$T/maps/cycle_min_film.png" ] && [ ! -e "$T/maps/field_map_deformation_tdc.png" ]; then
    ok "--fields-only: the six maps only (no deformation map for a rigid run)"
else
    bad "--fields-only: the six maps only (no deformation map for a rigid run)" "listed $nlisted"
fi

# ---- refusals
bash "$PLOT" >/dev/null 2>&1
rc=$?
if [ "$rc" -eq 2 ]; then ok "no arguments: exit 2"; else bad "no arguments: exit 2" "exit $rc"; fi
mkdir -p "$T/empty"
bash "$PLOT" "$T/empty" "$T/png2" >/dev/null 2>"$T/err"
rc=$?
if [ "$rc" -eq 1 ] && grep -q 'plot_cycle.sh: cannot read' "$T/err" && [ ! -e "$T/png2" ]; then
    ok "not a cycle directory: exit 1, nothing written"
else
    bad "not a cycle directory: exit 1, nothing written" "exit $rc: $(head -c 300 "$T/err")"
fi

summary
exit $?
