#!/bin/sh
# Render ringsim gas results as PNG (study Figs. 9 and 10).
#   usage: plot_gas.sh GASCSV OUTDIR
# Writes OUTDIR/gas_pressure.png (cylinder and inter-ring pressures, linear and
# log scale) and OUTDIR/gas_flow.png (mass flow through each ring gap).
# Needs gnuplot (Debian/Ubuntu: apt-get install -y gnuplot-nox); installs it
# with apt-get when missing and running as root.
set -eu
if [ $# -ne 2 ] || [ "$1" = "--help" ]; then
    echo "usage: plot_gas.sh GASCSV OUTDIR" >&2
    [ $# -eq 1 ] && [ "$1" = "--help" ] && exit 0
    exit 2
fi
csv=$1
out=$2
[ -r "$csv" ] || { echo "plot_gas.sh: cannot read $csv" >&2; exit 1; }
if ! command -v gnuplot >/dev/null 2>&1; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
        echo "plot_gas.sh: installing gnuplot-nox" >&2
        apt-get install -y gnuplot-nox >/dev/null 2>&1 ||
            { apt-get update >/dev/null 2>&1 && apt-get install -y gnuplot-nox >/dev/null 2>&1; } ||
            { echo "plot_gas.sh: cannot install gnuplot" >&2; exit 1; }
    else
        echo "plot_gas.sh: gnuplot not found (apt-get install -y gnuplot-nox)" >&2
        exit 1
    fi
fi
mkdir -p "$out"
head -1 "$csv" | grep -q '^crank_deg,p_cyl_pa,p1_pa' ||
    { echo "plot_gas.sh: $csv: not a ringsim gas.csv (header)" >&2; exit 1; }
# number of chambers from the header
nch=$(head -1 "$csv" | tr ',' '\n' | grep -c '^p[0-9]*_pa$')
ngap=$((nch + 1))
gnuplot <<GP
set datafile separator ","
set terminal pngcairo size 1200,900 font "DejaVu Sans,11" noenhanced
set grid
set xrange [0:720]
set xtics 90
# one colour per ring (gap k and the chamber below ring k: colour k) in every panel
set linetype 1 lc rgb "#1f77b4"
set linetype 2 lc rgb "#ff7f0e"
set linetype 3 lc rgb "#2ca02c"
set linetype 4 lc rgb "#d62728"
set linetype 5 lc rgb "#9467bd"
set linetype 6 lc rgb "#8c564b"
set linetype 7 lc rgb "#e377c2"
set linetype 8 lc rgb "#7f7f7f"
set linetype cycle 8
set key outside right top Left reverse
set lmargin at screen 0.08
set rmargin at screen 0.80
set output "$out/gas_pressure.png"
set multiplot layout 2,1 title "Cylinder and inter-ring gas pressure (cf. study Fig. 9); p_k: chamber below ring k"
set ylabel "pressure [MPa]"
set xlabel "crank angle [deg] (firing TDC = 360)"
plot "$csv" using 1:(\$2/1e6) skip 1 with lines lw 2 lc rgb "black" title "p_cyl", \
     for [i=1:$nch] "" using 1:(column(2+i)/1e6) skip 1 with lines lw 2 lc i title sprintf("p%d (below ring %d)", i, i)
set logscale y
set format y "%g"
set ylabel "pressure [MPa], log scale"
plot "$csv" using 1:(\$2/1e6) skip 1 with lines lw 2 lc rgb "black" title "p_cyl", \
     for [i=1:$nch] "" using 1:(column(2+i)/1e6) skip 1 with lines lw 2 lc i title sprintf("p%d (below ring %d)", i, i)
unset multiplot
unset logscale y
set format y "%g"
set output "$out/gas_flow.png"
set multiplot layout 2,1 title "Gas mass flow through the ring gaps, + downward (cf. study Fig. 10); colour k: gap of ring k in both panels"
set ylabel "mass flow [g/s]"
set xlabel "crank angle [deg] (firing TDC = 360)"
set title "all gaps"
plot for [i=1:$ngap] "$csv" using 1:(column(2+$nch+i)*1e3) skip 1 with lines lw 2 lc i title sprintf("gap %d (ring %d)", i, i)
set title "gaps 2..$ngap enlarged"
plot for [i=2:$ngap] "$csv" using 1:(column(2+$nch+i)*1e3) skip 1 with lines lw 2 lc i title sprintf("gap %d (ring %d)", i, i)
unset multiplot
GP
echo "$out/gas_pressure.png"
echo "$out/gas_flow.png"
