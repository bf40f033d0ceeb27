#!/bin/sh
# Render `ringsim compare --out DIR` results as PNG: the ECU estimator against
# the reference solver over the cycle.
#   usage: plot_compare.sh DIR OUTDIR
# Writes OUTDIR/compare_film.png (minimum film per ring), compare_asp.png
# (asperity load per ring), compare_friction.png (total friction per ring) and
# compare_liner.png (liner wear of one cycle over the depth).  Needs gnuplot
# (apt-get install -y gnuplot-nox; installed when missing and running as root).
set -eu
if [ $# -ne 2 ] || [ "$1" = "--help" ]; then
    echo "usage: plot_compare.sh DIR OUTDIR" >&2
    [ $# -eq 1 ] && [ "$1" = "--help" ] && exit 0
    exit 2
fi
dir=$1
out=$2
for r in 1 2 3 4 5; do
    [ -r "$dir/compare_ring$r.csv" ] || { echo "plot_compare.sh: cannot read $dir/compare_ring$r.csv" >&2; exit 1; }
done
[ -r "$dir/compare_liner.csv" ] || { echo "plot_compare.sh: cannot read $dir/compare_liner.csv" >&2; exit 1; }
if ! command -v gnuplot >/dev/null 2>&1; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
        apt-get install -y gnuplot-nox >/dev/null 2>&1 ||
            { apt-get update >/dev/null 2>&1 && apt-get install -y gnuplot-nox >/dev/null 2>&1; } ||
            { echo "plot_compare.sh: cannot install gnuplot" >&2; exit 1; }
    else
        echo "plot_compare.sh: gnuplot not found (apt-get install -y gnuplot-nox)" >&2
        exit 1
    fi
fi
mkdir -p "$out"
gnuplot <<GP
set datafile separator ","
set terminal pngcairo size 1400,1000 font "DejaVu Sans,10" noenhanced
set grid
set xrange [0:720]
set xtics 90
set xlabel "crank angle [deg] (firing TDC 360)"
do for [q=1:3] {
    if (q == 1) { set output "$out/compare_film.png"; col_e = 2; col_r = 3; sc = 1e6; yl = "h_min [um] (< 0: contact)"; tt = "minimum nominal film h_min (mean-plane gap)" }
    if (q == 2) { set output "$out/compare_asp.png"; col_e = 4; col_r = 5; sc = 1e-3; yl = "asperity load [kN]"; tt = "asperity load" }
    if (q == 3) { set output "$out/compare_friction.png"; col_e = 6; col_r = 7; sc = 1.0; yl = "friction (hydrodynamic + asperity) [N]"; tt = "friction" }
    set multiplot layout 3,2 title "ECU estimator (float32, film maps) vs reference solver (ringsim cycle, 80 axial cells, 1 deg steps, elastic): ".tt
    set key below horizontal
    do for [r=1:5] {
        set title sprintf("ring %d", r)
        set ylabel yl
        f = sprintf("$dir/compare_ring%d.csv", r)
        plot f using 1:(column(col_r)*sc) skip 1 with lines lw 2 lc rgb "#1f77b4" title "reference", \
             f using 1:(column(col_e)*sc) skip 1 with lines lw 1 dt 2 lc rgb "#d62728" title "estimator"
    }
    set multiplot next
    unset multiplot
}
set terminal pngcairo size 1000,600 font "DejaVu Sans,11" noenhanced
set output "$out/compare_liner.png"
set key inside top right
unset xrange
set xtics auto
set xlabel "depth below the liner top [mm]"
set ylabel "liner wear of one cycle [pm]"
set title "liner wear per bin, one cycle (Archard, study Eq. 19): ECU estimator vs reference (80 cells, 1 deg, elastic)"
plot "$dir/compare_liner.csv" using (\$1*1e3):(\$3*1e12) skip 1 with steps lw 2 lc rgb "#1f77b4" title "reference", \
     "$dir/compare_liner.csv" using (\$1*1e3):(\$2*1e12) skip 1 with steps lw 1 lc rgb "#d62728" title "estimator"
GP
