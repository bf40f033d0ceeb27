#!/usr/bin/env bash
# Render `ringsim wear` results as PNG (study Figs. 17, 19-22).
#   usage: plot_wear.sh WEARDIR OUTDIR [COLDDIR]
# WEARDIR: a warm run (ideally --hours 400, the hours of Table 2); COLDDIR: a
# --start cold run (its start phase is drawn against warm running).  Writes
#   OUTDIR/wear_rings.png          ring face wear across the face, each ring (cf. Fig. 17)
#   OUTDIR/wear_liner_rings.png    liner wear caused by each ring over depth and bore
#                                  angle, the gap notch visible (cf. Fig. 19)
#   OUTDIR/wear_liner_total.png    total liner wear over depth and each ring's part (cf. Fig. 20)
#   OUTDIR/wear_measured.png       prediction vs the 14 measurements of Table 2 at
#                                  160 and 350 mm, their mean and the study's values (cf. Fig. 22)
#   OUTDIR/wear_cold_start.png     (with COLDDIR) liner wear of the cold start vs warm
#                                  running for the same time and for the equivalent time (cf. Fig. 21)
# Needs gnuplot (apt-get install -y gnuplot-nox; installed when missing and root).
set -euo pipefail
if [ $# -lt 2 ] || [ $# -gt 3 ] || [ "$1" = "--help" ]; then
    echo "usage: plot_wear.sh WEARDIR OUTDIR [COLDDIR]" >&2
    [ $# -ge 1 ] && [ "$1" = "--help" ] && exit 0
    exit 2
fi
dir=$1
out=$2
cold=${3:-}
here=$(cd "$(dirname "$0")" && pwd)
table2="$here/study_table2_liner_wear.csv"
for f in "$dir/liner_profile.csv" "$dir/liner_wear.csv" "$dir/ring1_wear.csv" "$dir/wear.json"; do
    [ -r "$f" ] || { echo "plot_wear.sh: cannot read $f (not a ringsim wear directory)" >&2; exit 1; }
done
if [ -n "$cold" ]; then
    [ -r "$cold/liner_profile.csv" ] && [ -r "$cold/wear.json" ] && grep -q '"cold_start"' "$cold/wear.json" ||
        { echo "plot_wear.sh: $cold is not a ringsim wear --start cold directory" >&2; exit 1; }
fi
[ -r "$table2" ] || { echo "plot_wear.sh: cannot read $table2" >&2; exit 1; }
if ! command -v gnuplot >/dev/null 2>&1; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
        echo "plot_wear.sh: installing gnuplot-nox" >&2
        apt-get install -y gnuplot-nox >/dev/null 2>&1 ||
            { apt-get update >/dev/null 2>&1 && apt-get install -y gnuplot-nox >/dev/null 2>&1; } ||
            { echo "plot_wear.sh: cannot install gnuplot" >&2; exit 1; }
    else
        echo "plot_wear.sh: gnuplot not found (apt-get install -y gnuplot-nox)" >&2
        exit 1
    fi
fi
jnum() { grep -o "\"$2\":[-0-9.e+]*" "$1" | head -1 | cut -d: -f2; }
n=0
while [ -r "$dir/ring$((n + 1))_wear.csv" ]; do n=$((n + 1)); done
hours=$(jnum "$dir/wear.json" hours)
kappa=$(jnum "$dir/wear.json" kappa)
kappa_txt=$(printf '%.3g' "$kappa")
# the run's mesh and model, against the study, for the titles
mesh_of() { # wear.json -> one line
    local nx ny st nye model
    nx=$(jnum "$1" nx); ny=$(jnum "$1" ny); st=$(jnum "$1" step_deg); nye=$(jnum "$1" ny_elastic)
    if [ "${nye:-0}" = 0 ]; then model="rigid ring"; else model="elastic"; fi
    if [ "${ny:-1}" = 1 ]; then echo "$model, $nx axial cells, axisymmetric (ny 1), $st deg steps"; else echo "$model, ${nx}x${ny} cells, $st deg steps"; fi
}
run="ringsim: $(mesh_of "$dir/wear.json"), $hours h warm"
is_default_mesh=0
[ "$(jnum "$dir/wear.json" nx)" = 80 ] && [ "$(jnum "$dir/wear.json" ny)" = 1 ] && [ "$(jnum "$dir/wear.json" step_deg)" = 1 ] &&
    [ "$(jnum "$dir/wear.json" ny_elastic)" != 0 ] && is_default_mesh=1
ny=$(awk -F, 'NR > 1 && NF > 1 && !($2 in s) { s[$2] = 1; k++ } END { print k + 0 }' "$dir/ring1_wear.csv")
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat >"$tmp/common.gp" <<GP
set datafile separator ","
set datafile columnheaders
set datafile commentschars "#"
set terminal pngcairo size 1200,900 font "DejaVu Sans,11" noenhanced
set grid
set linetype 1 lc rgb "#1f77b4"
set linetype 2 lc rgb "#ff7f0e"
set linetype 3 lc rgb "#2ca02c"
set linetype 4 lc rgb "#d62728"
set linetype 5 lc rgb "#9467bd"
set linetype 6 lc rgb "#8c564b"
set linetype 7 lc rgb "#e377c2"
set linetype 8 lc rgb "#7f7f7f"
set linetype cycle 8
set palette defined (0 "#30123b", 0.15 "#4662d7", 0.3 "#36aaf9", 0.45 "#1ae4b6", 0.6 "#72fe5e", 0.75 "#c7ef34", 0.87 "#faba39", 1 "#e4460a")
GP
cols=3
rows=$(((n + 1 + cols - 1) / cols))

# ---- Fig. 17: ring face wear (the study: after 1000 h, 3D, greatest at the gap)
fig17_study="the study (Fig. 17): 1000 h, 3D elastic EHD; rectangular rings least worn at the face centre, ring 1 (barrel) most; all greatest at the gap"
if [ "$ny" -gt 1 ]; then
    # one logarithmic colour scale over all rings: 1e-3 of the largest wear up to it
    wmax=$(cat "$dir"/ring*_wear.csv | awk -F, '$1 !~ /^x/ && NF >= 3 && $3 * 1e6 > m { m = $3 * 1e6 } END { printf "%.4g", (m > 0 ? m : 1) }')
    wfloor=$(awk -v m="$wmax" 'BEGIN { printf "%.3g", m * 1e-3 }')
    body=""
    for i in $(seq 1 "$n"); do
        body="$body
set title \"ring $i\"
splot \"$dir/ring${i}_wear.csv\" using (\$1*1e3):(\$2*1e3):(\$3*1e6 > $wfloor ? \$3*1e6 : $wfloor) with pm3d notitle"
    done
    gnuplot <<GP
load "$tmp/common.gp"
set terminal pngcairo size 1800,$((rows * 470 + 110)) font "DejaVu Sans,11" noenhanced
set output "$out/wear_rings.png"
set multiplot layout $rows,$cols title "Ring face wear after $hours h (kappa $kappa_txt), unrolled from the gap (cf. study Fig. 17); colour: wear [um], one log scale $wfloor..$wmax um for all rings\n$run\n$fig17_study"
set pm3d map
set logscale cb
set cbrange [$wfloor:$wmax]
set xlabel "x, axial from the face centre [mm]"
set ylabel "y, circumferential from the gap end [mm]"
set autoscale xfix
set autoscale yfix
$body
unset multiplot
GP
else
    # x [m] from the face centre -> fraction of the width (the last centre is at (0.5 - 0.5/nx) B)
    for i in $(seq 1 "$n"); do
        awk -F, 'NR == 1 { next } NF > 1 { x[++k] = $1; w[k] = $3; if ($1 > xm) xm = $1; if ($3 > wm) wm = $3 }
                 END { print "xb,wear_um,wrel"; for (q = 1; q <= k; q++) printf "%.6g,%.6g,%.6g\n", x[q] / (2 * xm) * (k - 1) / k, w[q] * 1e6, (wm > 0 ? w[q] / wm : 0) }' \
            "$dir/ring${i}_wear.csv" >"$tmp/ring$i.csv"
    done
    # rectangular rings 2..n: worn more at the face centre than at the edges? (the study: less)
    more=0
    for i in $(seq 2 "$n"); do
        c=$(awk -F, 'NR > 1 { a = ($1 < 0 ? -$1 : $1); if (!s || a < m) { m = a; w = $3 } s = 1 } END { print (w > 0.5) }' "$tmp/ring$i.csv")
        more=$((more + c))
    done
    fig17_diff=""
    [ "$more" -gt 0 ] && fig17_diff="\nDIFFERS from the study: ringwear's rectangular rings ($more of $((n - 1))) wear most at the face centre, the study's least"
    wmax=$(cat "$tmp"/ring*.csv | awk -F, '$1 !~ /^x/ && $2 > m { m = $2 } END { printf "%.4g", (m > 0 ? m : 1) }')
    gnuplot <<GP
load "$tmp/common.gp"
set terminal pngcairo size 1200,1000 font "DejaVu Sans,11" noenhanced
set output "$out/wear_rings.png"
set multiplot layout 2,1 title "Ring face wear after $hours h (kappa $kappa_txt), axial distribution (cf. study Fig. 17)\n$run: uniform around the ring (the gap not resolved)\n$fig17_study$fig17_diff"
set xlabel "x across the face / face width (-0.5 top, +0.5 bottom)"
set key outside right top
set xrange [-0.5:0.5]
set title "all rings (log scale)"
set ylabel "ring face wear [um]"
set logscale y
set format y "%g"
set yrange [$wmax * 1e-3:$wmax * 2]
plot for [i=1:$n] sprintf("$tmp/ring%d.csv", i) using 1:(\$2 > 0 ? \$2 : NaN) with lines lw 2 lc i title sprintf("ring %d", i)
unset logscale y
unset yrange
set title "each ring normalised by its own maximum: barrel ring 1 vs rectangular rings 2..$n"
set ylabel "wear / maximum of the ring [-]"
plot for [i=1:$n] sprintf("$tmp/ring%d.csv", i) using 1:3 with lines lw 2 lc i title sprintf("ring %d", i)
unset multiplot
GP
fi
echo "$out/wear_rings.png"

# ---- Fig. 19: liner wear by each ring over depth x bore angle, one log colour scale for all
# rings (1e-4 of the largest up to it); the last panel: each ring's wear around the bore
lmax=$(awk -F, -v n="$n" 'NR > 1 && NF > 3 { for (c = 4; c < 4 + n; c++) if ($c * 1e6 > m) m = $c * 1e6 } END { printf "%.4g", (m > 0 ? m : 1) }' "$dir/liner_wear.csv")
lfloor=$(awk -v m="$lmax" 'BEGIN { printf "%.3g", m * 1e-4 }')
ntheta=$(awk -F, 'NR > 1 && NF > 3 && !($2 in s) { s[$2] = 1; k++ } END { print k + 0 }' "$dir/liner_wear.csv")
# around the bore: each ring's wear summed over the depth, / its mean over the bore angle
awk -F, -v n="$n" 'NR == 1 { next } NF > 3 { if (!($2 in seen)) { seen[$2] = 1; th[++k] = $2 } for (r = 1; r <= n; r++) s[$2, r] += $(3 + r) }
    END { for (r = 1; r <= n; r++) { m[r] = 0; for (q = 1; q <= k; q++) m[r] += s[th[q], r] / k }
          printf "theta_deg"; for (r = 1; r <= n; r++) printf ",ring%d", r; printf "\n"
          for (q = 1; q <= k; q++) { printf "%s", th[q]; for (r = 1; r <= n; r++) printf ",%.6g", (m[r] > 0 ? s[th[q], r] / m[r] : 0); printf "\n" } }' \
    "$dir/liner_wear.csv" >"$tmp/around.csv"
body=""
for i in $(seq 1 "$n"); do
    col=$((3 + i))
    body="$body
set title \"ring $i\"
splot \"$dir/liner_wear.csv\" using (\$1*1e3):2:(\$$col*1e6 > $lfloor ? \$$col*1e6 : $lfloor) with pm3d notitle"
done
gnuplot <<GP
load "$tmp/common.gp"
set terminal pngcairo size 1800,$((rows * 470 + 110)) font "DejaVu Sans,11" noenhanced
set output "$out/wear_liner_rings.png"
set multiplot layout $rows,$cols title "Liner wear caused by each ring after $hours h over depth and bore angle (cf. study Fig. 19); colour: wear [um], one log scale for all rings\n$run, $ntheta bore-angle bins; the study: 3D elastic EHD\nbelow $lfloor um (1e-4 of the largest, $lmax um): the bottom colour"
set pm3d map
set xlabel "depth from the liner top [mm]"
set ylabel "bore angle [deg]"
set logscale cb
set format cb "%g"
set cbrange [$lfloor:$lmax]
set xrange [0:*]
set autoscale xfixmax
set autoscale yfix
set ytics 90
$body
unset logscale cb
set autoscale x
set xrange [-45:315]
set xtics 45
set yrange [*:*]
set ytics auto
set key outside right top
set title "around the bore: each ring's liner wear summed over depth / its mean,\nring k shifted up by 0.2 (k - 1); a notch: where the ring's gap runs"
set xlabel "bore angle [deg]"
set ylabel "wear / mean over the bore [-], shifted"
plot for [i=1:$n] "$tmp/around.csv" using (\$1 > 315 ? \$1 - 360 : \$1):(column(1 + i) + 0.2 * (i - 1)) with points pt 7 ps 0.5 lc i title sprintf("ring %d", i)
unset multiplot
GP
echo "$out/wear_liner_rings.png"

# ---- Fig. 20: total liner wear over depth
gnuplot <<GP
load "$tmp/common.gp"
set terminal pngcairo size 1200,1000 font "DejaVu Sans,11" noenhanced
set output "$out/wear_liner_total.png"
set multiplot layout 2,1 title "Total liner wear after $hours h (circumferential mean) and each ring's part (cf. study Fig. 20)\n$run\nthe study: 3D elastic EHD, drawn with an AVL 2D result (no data here: not reproduced)"
set xlabel "depth from the liner top [mm]"
set ylabel "liner wear [um]"
set key outside right top
set title "linear"
plot "$dir/liner_profile.csv" using (\$1*1e3):(\$2*1e6) with lines lw 3 lc rgb "black" title "total", \
     for [i=1:$n] "" using (\$1*1e3):(column(2 + i)*1e6) with lines lw 1.5 lc i title sprintf("ring %d", i)
set title "logarithmic"
set logscale y
set format y "%g"
set yrange [1e-3:*]
set ylabel "liner wear [um], log scale"
plot "$dir/liner_profile.csv" using (\$1*1e3):(\$2 > 0 ? \$2*1e6 : NaN) with lines lw 3 lc rgb "black" title "total", \
     for [i=1:$n] "" using (\$1*1e3):(column(2 + i) > 0 ? column(2 + i)*1e6 : NaN) with lines lw 1.5 lc i title sprintf("ring %d", i)
unset multiplot
GP
echo "$out/wear_liner_total.png"

# ---- Fig. 22: against Table 2
pred160=$(jnum "$dir/wear.json" wear_at_160mm_m | awk '{ printf "%.4g", $1 * 1e6 }')
pred350=$(jnum "$dir/wear.json" wear_at_350mm_m | awk '{ printf "%.4g", $1 * 1e6 }')
peak=$(jnum "$dir/wear.json" max_wear_m | awk '{ printf "%.4g", $1 * 1e6 }')
peakz=$(jnum "$dir/wear.json" max_wear_depth_m | awk '{ printf "%.4g", $1 * 1e3 }')
awk -F, '!/^#/ && $1 != "test" { printf "%.4f,%s\n%.4f,%s\n", 160 + ($1 - 7.5) * 0.6, $2 * 1e6, 350 + ($1 - 7.5) * 0.6, $3 * 1e6 }' "$table2" >"$tmp/meas.csv"
awk -F, '!/^#/ && $1 != "test" { a += $2; b += $3; k++ } END { printf "160,%.6g\n350,%.6g\n", a / k * 1e6, b / k * 1e6 }' "$table2" >"$tmp/mean.csv"
printf '160,30\n350,23\n' >"$tmp/study.csv"
if [ "$hours" != 400 ]; then hnote=" (Table 2: after 400 h; this run $hours h)"; else hnote=""; fi
if [ "$is_default_mesh" = 1 ]; then
    knote="kappa fitted once on this mesh: 30 um at 160 mm, as the study's simulation"
else
    knote="kappa fitted once on the default mesh (80 cells, 1 deg, elastic)\\nto the study's 30 um at 160 mm: this coarse run is not exactly 30 um there"
fi
gnuplot <<GP
load "$tmp/common.gp"
set datafile nocolumnheaders
set terminal pngcairo size 1200,900 font "DejaVu Sans,11" noenhanced
set output "$out/wear_measured.png"
set title "Liner wear: ringwear vs the 14 measurements of Table 2 after 400 h (cf. study Fig. 22)$hnote\nringwear at 160 / 350 mm: $pred160 / $pred350 um (study simulated 30 / 23 um)\n$run; $knote\nnear TDC off scale: maximum $peak um at $peakz mm depth (ring 1's reversal zone)"
set xlabel "depth from the liner top [mm]"
set ylabel "liner wear [um]"
set xrange [0:*]
set yrange [0:60]
set key below horizontal maxrows 2
plot "$dir/liner_profile.csv" every ::1 using (\$1*1e3):(\$2*1e6) with lines lw 3 lc rgb "black" title "ringwear (circumferential mean)", \
     "$tmp/meas.csv" using 1:2 with points pt 7 ps 1.2 lc rgb "#d62728" title "measured, 14 times (spread sideways for legibility)", \
     "$tmp/mean.csv" using 1:2 with points pt 5 ps 2.2 lc rgb "#ff7f0e" title "measured mean", \
     "$tmp/study.csv" using 1:2 with points pt 9 ps 2.5 lc rgb "#1f77b4" title "study simulated"
GP
echo "$out/wear_measured.png"

# ---- Fig. 21: cold vs warm start
if [ -n "$cold" ]; then
    dur=$(jnum "$cold/wear.json" duration_s)
    eqm=$(jnum "$cold/wear.json" warm_equivalent_min)
    crun="ringsim: $(mesh_of "$cold/wear.json"), $(jnum "$cold/wear.json" stages) quasi-steady stages over the start"
    cfail=$(grep -o '"failed_steps":[0-9]*' "$cold/wear.json" | awk -F: '{ s += $2 } END { print s + 0 }')
    if [ "$cfail" -gt 0 ]; then
        echo "plot_wear.sh: warning: $cold/wear.json reports $cfail failed steps in the start stages" >&2
        crun="$crun\nWARNING: $cfail crank steps of the start stages failed the force balance (wear.json stage_rows)"
    fi
    cmax=$(awk -F, -v d="$dur" 'NR == 1 { for (c = 1; c <= NF; c++) { if ($c == "wear_start_m") a = c; if ($c == "wear_warm_same_time_m") b = c } next }
        { if ($a > m) m = $a; if ($b * 13.8 * 60 / d > m) m = $b * 13.8 * 60 / d } END { printf "%.4g", (m > 0 ? m * 1e6 : 1) }' "$cold/liner_profile.csv")
    if awk -v e="$eqm" 'BEGIN { exit !(e < 13.8 / 3 || e > 13.8 * 3) }'; then
        cnote="differs from the study: ringwear's cold start is worth $(printf '%.3g' "$eqm") min of warm running, the study's 13.8 min"
    else
        cnote="ringwear: the cold start's maximum equals $(printf '%.3g' "$eqm") min of warm running (study: 13.8 min)"
    fi
    gnuplot <<GP
load "$tmp/common.gp"
set output "$out/wear_cold_start.png"
set title "Liner wear of a $dur s cold start vs warm running (cf. study Fig. 21)\n$cnote\n$crun"
set xlabel "depth from the liner top [mm]"
set ylabel "liner wear [um], log scale"
set key inside top right box opaque
set logscale y
set format y "%g"
set yrange [$cmax * 1e-3:$cmax * 3]
set xrange [0:*]
plot "$cold/liner_profile.csv" using (\$1*1e3):(column("wear_start_m") > 0 ? column("wear_start_m")*1e6 : NaN) with lines lw 3 lc rgb "#1f77b4" title "cold start, $dur s", \
     "" using (\$1*1e3):(column("wear_warm_same_time_m") > 0 ? column("wear_warm_same_time_m")*1e6 : NaN) with lines lw 2 lc rgb "#d62728" title "warm, $dur s", \
     "" using (\$1*1e3):(column("wear_warm_same_time_m") > 0 ? column("wear_warm_same_time_m")*1e6*13.8*60/$dur : NaN) with lines lw 1.5 dt 2 lc rgb "#7f7f7f" title "warm, 13.8 min (the study's equivalent of its cold start)"
GP
    echo "$out/wear_cold_start.png"
fi
