#!/usr/bin/env bash
# Render `ringsim cycle` results as PNG (study Figs. 11-16).
#   usage: plot_cycle.sh [--fields-only] CYCLEDIR OUTDIR
# Reads CYCLEDIR/ring<i>.csv, CYCLEDIR/field_ring<i>_<deg>.csv and (for the mesh
# named in the titles) CYCLEDIR/cycle.json, and writes
#   OUTDIR/cycle_friction.png   total friction per ring over crank angle, rings
#                               2..n enlarged, and hydrodynamic vs asperity
#                               friction of ring 1 (cf. study Fig. 11)
#   OUTDIR/cycle_heat_flux.png  friction heat flux per ring (cf. study Fig. 12)
#   OUTDIR/cycle_min_film.png   minimum nominal film (mean-plane gap) per ring,
#                               the minimum of each ring marked (cf. study Fig. 14)
# and for the field snapshots at each crank angle D (<tag> = tdc for 360, else <D>deg):
#   gap-resolved run (ny > 1): axial x circumferential maps of all rings, one PNG per
#   field, every panel (all rings, all snapshot angles) on one colour scale:
#     OUTDIR/field_map_pressure_<tag>.png  film pressure (cf. study Fig. 13)
#     OUTDIR/field_map_film_<tag>.png      nominal film, mean-plane gap (cf. Fig. 15)
#     OUTDIR/field_map_contact_<tag>.png   asperity contact pressure
#     OUTDIR/field_map_deformation_<tag>.png  elastic deformation (cf. Fig. 16; not for
#                                          a rigid run, whose deformation is zero)
#   axisymmetric run (ny = 1):
#     OUTDIR/field_axial_<tag>.png  pressure, film, contact, deformation over x, all rings
# --fields-only: the field plots only (the crank-angle plots come from another run).
# Prints the PNGs written, one a line.  Needs gnuplot (Debian/Ubuntu: apt-get install
# -y gnuplot-nox); installs it with apt-get when missing and running as root.
set -euo pipefail
fields_only=0
if [ $# -ge 1 ] && [ "$1" = "--fields-only" ]; then
    fields_only=1
    shift
fi
if [ $# -ne 2 ] || [ "$1" = "--help" ]; then
    echo "usage: plot_cycle.sh [--fields-only] CYCLEDIR OUTDIR" >&2
    [ $# -eq 1 ] && [ "$1" = "--help" ] && exit 0
    exit 2
fi
dir=$1
out=$2
[ -r "$dir/ring1.csv" ] || { echo "plot_cycle.sh: cannot read $dir/ring1.csv (not a ringsim cycle directory)" >&2; exit 1; }
if ! command -v gnuplot >/dev/null 2>&1; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
        echo "plot_cycle.sh: installing gnuplot-nox" >&2
        apt-get install -y gnuplot-nox >/dev/null 2>&1 ||
            { apt-get update >/dev/null 2>&1 && apt-get install -y gnuplot-nox >/dev/null 2>&1; } ||
            { echo "plot_cycle.sh: cannot install gnuplot" >&2; exit 1; }
    else
        echo "plot_cycle.sh: gnuplot not found (apt-get install -y gnuplot-nox)" >&2
        exit 1
    fi
fi
# rings: ring1.csv, ring2.csv, ... without gaps
n=0
while [ -r "$dir/ring$((n + 1)).csv" ]; do
    n=$((n + 1))
    head -1 "$dir/ring$n.csv" | grep -q '^crank_deg,h_min_m,h0_m,w_hydro_n,w_asp_n,f_hydro_n,f_asp_n,power_w,heat_flux_wpm2,' ||
        { echo "plot_cycle.sh: $dir/ring$n.csv: not a ringsim cycle ring CSV (header)" >&2; exit 1; }
done
# the run (cycle.json): mesh and model for the titles, failed steps named on stderr and in the titles
jnum() { grep -o "\"$2\":[-0-9.e+]*" "$1" | head -1 | cut -d: -f2; }
failed=""
run="ringsim: mesh not known (no cycle.json)"
if [ -r "$dir/cycle.json" ]; then
    failed=$(grep -o '"ring":[0-9]*\|"failed_steps":[0-9]*' "$dir/cycle.json" |
        awk -F: '/ring/ { r = $2 } /failed/ { if ($2 > 0) s = s (s ? ", " : "") "ring " r ": " $2 } END { print s }')
    j_nx=$(jnum "$dir/cycle.json" nx)
    j_ny=$(jnum "$dir/cycle.json" ny)
    j_step=$(jnum "$dir/cycle.json" step_deg)
    j_nye=$(jnum "$dir/cycle.json" ny_elastic)
    if [ "${j_nye:-0}" = 0 ]; then model="rigid ring (no elastic deformation)"; else model="elastic"; fi
    if [ "${j_ny:-1}" = 1 ]; then mesh="${j_nx} axial cells, axisymmetric (ny 1: gap not resolved)"; else mesh="${j_nx}x${j_ny} cells (axial x circumferential)"; fi
    run="ringsim: $model, $mesh, ${j_step} deg steps"
fi
study="the study: 3D EHD with elastic deformation, gap resolved (mesh not stated)"
if [ "${j_nye:-0}" = 0 ]; then notes="- rigid ring: no elastic deformation\\n  (the study: elastic, Fig. 16)"; else notes="- elastic deformation as the study"; fi
notes="$notes\\n- coarse mesh: ${j_nx:-?} axial x ${j_ny:-?} circumferential\\n  cells, ${j_step:-?} deg crank steps\\n  (the study's mesh is not stated)"
warn=""
if [ -n "$failed" ]; then
    echo "plot_cycle.sh: warning: $dir/cycle.json reports failed steps ($failed); the curves include them" >&2
    warn="\\nWARNING: failed steps in the run ($failed)"
fi
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

cat >"$tmp/colours.gp" <<GP
set linetype 1 lc rgb "#1f77b4"
set linetype 2 lc rgb "#ff7f0e"
set linetype 3 lc rgb "#2ca02c"
set linetype 4 lc rgb "#d62728"
set linetype 5 lc rgb "#9467bd"
set linetype 6 lc rgb "#8c564b"
set linetype 7 lc rgb "#e377c2"
set linetype 8 lc rgb "#7f7f7f"
set linetype cycle 8
GP
# common settings of the crank-angle plots (columns: 1 crank_deg, 2 h_min_m,
# 6 f_hydro_n, 7 f_asp_n, 9 heat_flux_wpm2)
cat >"$tmp/common.gp" <<GP
set datafile separator ","
set datafile columnheaders
set terminal pngcairo size 1200,1200 font "DejaVu Sans,11" noenhanced
set grid
set xrange [0:720]
set xtics 90
set xlabel "crank angle [deg] (firing TDC = 360)"
set key outside right top Left reverse spacing 1.2
load "$tmp/colours.gp"
set lmargin at screen 0.09
set rmargin at screen 0.78
rf(i) = sprintf("$dir/ring%d.csv", i)
GP

if [ "$fields_only" = 0 ]; then
# the enlarged panels of rings 2..n only with more than one ring
if [ "$n" -gt 1 ]; then
    fr_rows=3
    hf_rows=2
    fr_zoom="set ylabel \"total friction [N]\"; set title \"total friction f_hydro + f_asp, rings 2..$n enlarged\"
plot for [i=2:$n] rf(i) using 1:(\$6 + \$7) with lines lw 2 lc i title sprintf(\"ring %d\", i)"
    hf_zoom="set title \"rings 2..$n enlarged\"
plot for [i=2:$n] rf(i) using 1:(\$9/1e6) with lines lw 2 lc i title sprintf(\"ring %d\", i)"
else
    fr_rows=2
    hf_rows=1
    fr_zoom=""
    hf_zoom=""
fi

# ---- friction; ring 1's mean |hydrodynamic| vs |asperity| friction against the study's finding
read -r mfh mfa < <(awk -F, 'NR > 1 && NF > 1 { a += ($6 < 0 ? -$6 : $6); b += ($7 < 0 ? -$7 : $7); k++ } END { printf "%.0f %.0f\n", a / k, b / k }' "$dir/ring1.csv")
if [ "$mfh" -ge "$mfa" ]; then fnote="as the study: hydrodynamic the larger"; else fnote="the study found hydrodynamic friction the larger"; fi
gnuplot <<GP
load "$tmp/common.gp"
set output "$out/cycle_friction.png"
set multiplot layout $fr_rows,1 title "Friction force per ring over the cycle, + toward BDC on the ring (cf. study Fig. 11)\n$run\n$study$warn"
set ylabel "total friction [kN]"
set title "total friction f_hydro + f_asp, all rings"
plot for [i=1:$n] rf(i) using 1:((\$6 + \$7)/1e3) with lines lw 2 lc i title sprintf("ring %d", i)
$fr_zoom
set ylabel "friction [kN]"
set title "ring 1: hydrodynamic vs asperity friction (cycle means of |f|: $mfh N hydrodynamic, $mfa N asperity; $fnote)"
plot rf(1) using 1:((\$6 + \$7)/1e3) with lines lw 1 lc rgb "gray40" dt 2 title "ring 1 total", \
     "" using 1:(\$6/1e3) with lines lw 2 lc rgb "#1f77b4" title "ring 1 hydrodynamic", \
     "" using 1:(\$7/1e3) with lines lw 2 lc rgb "#e6550d" title "ring 1 asperity"
unset multiplot
GP
echo "$out/cycle_friction.png"

# ---- heat flux
gnuplot <<GP
load "$tmp/common.gp"
set terminal pngcairo size 1200,900 font "DejaVu Sans,11" noenhanced
set output "$out/cycle_heat_flux.png"
set multiplot layout $hf_rows,1 title "Friction heat flux per ring over the cycle: friction power / ring face area (cf. study Fig. 12)\n$run\n$study$warn"
set ylabel "heat flux [MW/m^2]"
set title "all rings"
plot for [i=1:$n] rf(i) using 1:(\$9/1e6) with lines lw 2 lc i title sprintf("ring %d", i)
$hf_zoom
unset multiplot
GP
echo "$out/cycle_heat_flux.png"

# ---- minimum film: the minimum of each ring from the data, marked and in the key
curves=""
marks=""
for i in $(seq 1 "$n"); do
    read -r deg hum < <(awk -F, 'NR > 1 && NF > 1 { h = $2 * 1e6; if (!seen || h < m) { m = h; d = $1; seen = 1 } }
                                END { printf "%s %.4f\n", d, m }' "$dir/ring$i.csv")
    printf 'crank_deg,h_min_um\n%s,%s\n' "$deg" "$hum" >"$tmp/min$i.csv"
    curves="$curves${curves:+, }rf($i) using 1:(\$2*1e6) with lines lw 2 lc $i title \"ring $i (min $(printf '%.3g' "$hum") um at $deg deg)\""
    marks="$marks, \"$tmp/min$i.csv\" using 1:2 with points pt 7 ps 2 lc $i notitle"
done
gnuplot <<GP
load "$tmp/common.gp"
set terminal pngcairo size 1200,760 font "DejaVu Sans,11" noenhanced
set output "$out/cycle_min_film.png"
set title "Minimum nominal film per ring over the cycle, dots: minimum of each ring (cf. study Fig. 14)\nh_min = smallest gap between the mean planes of ring and liner roughness; below 0 the asperities overlap (contact)\n$run\n$study$warn"
set ylabel "minimum nominal film h_min [um] (mean-plane gap, < 0: asperity contact)"
set rmargin at screen 0.70
set offsets 0, 0, graph 0.06, graph 0.06
plot $curves$marks, 0 with lines lw 1 dt 2 lc rgb "gray30" title "h = 0 (mean planes touch)"
GP
echo "$out/cycle_min_film.png"
fi

# ---- fields over the ring face
shopt -s nullglob
fields=("$dir"/field_ring*_*.csv)
[ ${#fields[@]} -gt 0 ] || exit 0
degs=""
for f in "${fields[@]}"; do
    head -1 "$f" | grep -q '^x_m,y_m,p_pa,h_m,v_m,p_asp_pa' ||
        { echo "plot_cycle.sh: $f: not a ringsim field CSV (header)" >&2; exit 1; }
    base=$(basename "$f" .csv)
    deg=${base##*_}
    case " $degs " in *" $deg "*) ;; *) degs="$degs $deg" ;; esac
done
degs=$(echo "$degs" | tr ' ' '\n' | grep . | sort -g | tr '\n' ' ')
ny=$(awk -F, 'NR > 1 && NF >= 6 && !($2 in s) { s[$2] = 1; k++ } END { print k + 0 }' "${fields[0]}")
rigid=$(cat "${fields[@]}" | awk -F, '$1 !~ /^x/ && NF >= 6 && $5 + 0 != 0 { nz = 1 } END { print nz ? 0 : 1 }')
tag_of() { if [ "$1" = 360 ]; then echo tdc; else echo "${1}deg"; fi; }
when_of() { if [ "$1" = 360 ]; then echo "TDC (360 deg)"; else echo "$1 deg"; fi; }
# every field file as cells: xc,row,xlo,xhi,row-0.5,row+0.5,p [MPa],h [um],v [um],p_asp [MPa]
# (x in mm; one row per circumferential cell: the mesh is graded to the gap) and the y of each row [mm]
for f in "${fields[@]}"; do
    b=$(basename "$f" .csv)
    awk -F, 'NR > 1 && NF >= 6 { print $1 }' "$f" | sort -g -u >"$tmp/$b.xs"
    awk -F, 'NR > 1 && NF >= 6 { print $2 }' "$f" | sort -g -u >"$tmp/$b.ys"
    awk -F, -v xs="$tmp/$b.xs" -v ys="$tmp/$b.ys" '
        BEGIN { while ((getline v < xs) > 0) { nx++; x[nx] = v + 0; ix[v + 0] = nx }
                while ((getline v < ys) > 0) { nyy++; y[nyy] = v + 0; iy[v + 0] = nyy }
                for (i = 1; i <= nx; i++) {
                    lo[i] = (i > 1) ? (x[i - 1] + x[i]) / 2 : (nx > 1 ? x[1] - (x[2] - x[1]) / 2 : x[1] - 1e-4)
                    hi[i] = (i < nx) ? (x[i] + x[i + 1]) / 2 : (nx > 1 ? x[nx] + (x[nx] - x[nx - 1]) / 2 : x[1] + 1e-4) } }
        NR > 1 && NF >= 6 { i = ix[$1 + 0]; j = iy[$2 + 0] - 1
            printf "%.6g,%d,%.6g,%.6g,%.1f,%.1f,%.6g,%.6g,%.6g,%.6g\n", $1 * 1e3, j, lo[i] * 1e3, hi[i] * 1e3, j - 0.5, j + 0.5,
                   $3 / 1e6, $4 * 1e6, $5 * 1e6, $6 / 1e6 }' "$f" >"$tmp/$b.cells"
done
# one colour scale per field over all rings and snapshot angles: min max of columns 7..10
cat "$tmp"/*.cells | awk -F, '{ for (c = 7; c <= 10; c++) { if (!s || $c < lo[c]) lo[c] = $c; if (!s || $c > hi[c]) hi[c] = $c } s = 1 }
    END { for (c = 7; c <= 10; c++) { if (hi[c] <= lo[c]) { hi[c] = lo[c] + 1 } printf "%.6g %.6g\n", lo[c], hi[c] } }' >"$tmp/ranges"
read -r p_lo p_hi < <(sed -n 1p "$tmp/ranges")
read -r h_lo h_hi < <(sed -n 2p "$tmp/ranges")
read -r v_lo v_hi < <(sed -n 3p "$tmp/ranges")
read -r a_lo a_hi < <(sed -n 4p "$tmp/ranges")
rings_of() { for f in "$dir"/field_ring*_"$1".csv; do b=$(basename "$f" .csv); b=${b#field_ring}; echo "${b%_*}"; done | sort -n; }

if [ "$ny" -gt 1 ]; then
    # one PNG per field and snapshot angle: a panel per ring and a panel of notes
    quantities="pressure film contact"
    [ "$rigid" = 1 ] || quantities="$quantities deformation"
    for deg in $degs; do
        rings=$(rings_of "$deg")
        nr=$(echo "$rings" | wc -w)
        cols=3
        [ "$nr" -lt 3 ] && cols=$((nr + 1))
        rows=$(((nr + 1 + cols - 1) / cols))
        for q in $quantities; do
            case $q in
            pressure) col=7; lo=$p_lo; hi=$p_hi; unit="MPa"; sym="p"; what="film pressure p [MPa]"; fig="study Fig. 13" ;;
            film) col=8; lo=$h_lo; hi=$h_hi; unit="um"; sym="h"; what="nominal film h [um] = mean-plane gap, < 0: asperity contact"; fig="study Fig. 15" ;;
            contact) col=10; lo=$a_lo; hi=$a_hi; unit="MPa"; sym="p_asp"; what="asperity contact pressure p_asp [MPa] (Greenwood-Tripp)"; fig="the study's W_A, not drawn there" ;;
            deformation) col=9; lo=$v_lo; hi=$v_hi; unit="um"; sym="v"; what="elastic deformation v [um]"; fig="study Fig. 16" ;;
            esac
            png="$out/field_map_${q}_$(tag_of "$deg").png"
            # pressures span decades between the rings: a log colour scale (contact: down
            # to 1e-4 of its maximum, smaller shown at the bottom colour)
            cbset="unset logscale cb; set cbrange [$lo:$hi]"
            val="$col"
            scale="linear"
            case $q in
            pressure | contact)
                floor=$(awk -v lo="$lo" -v hi="$hi" 'BEGIN { f = hi * 1e-4; if (lo > f) f = lo; printf "%.3g", f }')
                if awk -v f="$floor" -v hi="$hi" 'BEGIN { exit !(f > 0 && hi / f > 20) }'; then
                    cbset="set logscale cb; set cbrange [$floor:$hi]"
                    val="(column($col) > $floor ? column($col) : $floor)"
                    scale="logarithmic"
                    [ "$(awk -v f="$floor" -v lo="$lo" 'BEGIN { print (lo < f) }')" = 1 ] && scale="$scale;\\nbelow $floor $unit: the bottom colour"
                fi
                ;;
            esac
            body=""
            for r in $rings; do
                c="$tmp/field_ring${r}_$deg.cells"
                read -r mn mx < <(awk -F, -v c=$col '{ if (!s || $c < a) a = $c; if (!s || $c > b) b = $c; s = 1 } END { if (a != 0 && b > 0 && a < b * 1e-6) printf "~0 %.3g\n", b; else printf "%.3g %.3g\n", a, b }' "$c")
                nrow=$(wc -l <"$tmp/field_ring${r}_$deg.ys")
                every=$(((nrow + 11) / 12))
                ytics=$(awk -v e="$every" '{ if ((NR - 1) % e == 0) printf "%s\"%.3g\" %d", (k++ ? ", " : ""), $1 * 1e3, NR - 1 }' "$tmp/field_ring${r}_$deg.ys")
                body="$body
set title \"ring $r: $sym from $mn to $mx $unit\"
set ytics ($ytics)
set yrange [-0.5:$nrow - 0.5]
plot \"$c\" using 1:2:3:4:5:6:$val with boxxyerror fs solid 1.0 noborder lc palette notitle"
            done
            gnuplot <<GP
set datafile separator ","
set terminal pngcairo size 1800,$((rows * 470 + 90)) font "DejaVu Sans,11" noenhanced
set output "$png"
set multiplot layout $rows,$cols title "Ring faces at $(when_of "$deg"): $what, unrolled from the gap (cf. $fig); colour: $sym [$unit]\n$run\n$study$warn"
set palette defined (0 "#30123b", 0.15 "#4662d7", 0.3 "#36aaf9", 0.45 "#1ae4b6", 0.6 "#72fe5e", 0.75 "#c7ef34", 0.87 "#faba39", 1 "#e4460a")
$cbset
set xlabel "x, axial from the face centre [mm]"
set ylabel "y from the gap end [mm]\n(one row per cell, graded: not to scale)"
set autoscale xfix
set tics out
set grid front
set mxtics 2
$body
unset title
unset tics
unset border
unset colorbox
unset grid
unset xlabel
unset ylabel
set xrange [0:1]
set yrange [0:1]
set label 1 "One colour scale in every panel ($scale):\n$sym from $(awk -v a="$lo" -v b="$hi" 'BEGIN { if (a != 0 && b > 0 && a < b * 1e-6) print "~0"; else printf "%.3g", a }') to $(printf '%.3g' "$hi") $unit\n(min and max over all rings\nand snapshot angles of this run)\n\ny: circumferential position from one\nend of the gap (0) round to the other;\nthe cells are graded towards the gap.\n\nDiffers from the study (its Figs. 13, 15, 16):\n$notes" at 0.0,0.97 left front font ",12"
plot -1 notitle
unset multiplot
GP
            echo "$png"
        done
    done
else
    # axisymmetric: the fields over x, all rings in each panel
    for deg in $degs; do
        rings=$(rings_of "$deg")
        png="$out/field_axial_$(tag_of "$deg").png"
        pl() { # column, then the plot list
            local s="" r
            for r in $rings; do
                s="$s${s:+, }\"$tmp/field_ring${r}_$deg.cells\" using 1:$1 with linespoints lw 2 pt 7 ps 0.5 lc $r title \"ring $r\""
            done
            echo "$s"
        }
        vnote=""
        vrange=""
        if [ "$rigid" = 1 ]; then
            vnote=" (rigid run: zero)"
            vrange="set yrange [-1:1]"
        fi
        gnuplot <<GP
set datafile separator ","
set terminal pngcairo size 1500,1100 font "DejaVu Sans,11" noenhanced
set output "$png"
load "$tmp/colours.gp"
set multiplot layout 2,2 title "Ring faces at $(when_of "$deg") over the axial position (cf. study Figs. 13, 15, 16, there over the circumference too)\n$run\n$study$warn"
set grid
set key below horizontal
set xlabel "x, axial from the face centre [mm]"
set format y "%.3g"
set offsets graph 0.02, graph 0.02, graph 0.05, 0
set title "film pressure p"
set ylabel "p [MPa]"
plot $(pl 7)
set title "nominal film h (mean-plane gap; < 0: asperity contact)"
set ylabel "h [um]"
plot $(pl 8), 0 with lines dt 2 lc rgb "gray30" notitle
set title "asperity contact pressure p_asp"
set ylabel "p_asp [MPa]"
plot $(pl 10)
set title "elastic deformation v$vnote"
set ylabel "v [um]"
$vrange
plot $(pl 9)
unset multiplot
GP
        echo "$png"
    done
fi
