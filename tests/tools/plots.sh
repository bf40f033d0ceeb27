#!/usr/bin/env bash
# make plots: render every plot the reference solver offers into out/plots/, on the
# default meshes (make demo draws the same figures from coarse runs, quickly).
set -euo pipefail
BUILD=${1:-build}
ENGINE=host_sim/engines/study_5ring.ini
OUT=out/plots
mkdir -p "$OUT"
"$BUILD/ringsim" gas --engine "$ENGINE" --out "$OUT" --quiet > "$OUT/gas_summary.json"
bash host_sim/plots/plot_gas.sh "$OUT/gas.csv" "$OUT"
# Figs. 11, 12, 14 (and the fields over x): the default cycle (nx 80, 1 deg, elastic, ny 1)
"$BUILD/ringsim" cycle --engine "$ENGINE" --out "$OUT/cycle" --quiet > /dev/null   # summary: $OUT/cycle/cycle.json
bash host_sim/plots/plot_cycle.sh "$OUT/cycle" "$OUT"
# Figs. 13, 15, 16 as maps: ny 8 resolves the gap; rigid, as the coupled 3D EHL run takes
# several minutes (docs/LUBRICATION.md)
"$BUILD/ringsim" cycle --engine "$ENGINE" --out "$OUT/cycle_gap" --ny 8 --rigid --quiet > /dev/null
bash host_sim/plots/plot_cycle.sh --fields-only "$OUT/cycle_gap" "$OUT"
# wear: 400 h warm on the default mesh (Table 2's hours; Figs. 17, 19, 20, 22) and a
# 150 s cold start (Fig. 21) on the coarser mesh of tests/sh/test_ringsim_wear.sh (run time)
"$BUILD/ringsim" wear --engine "$ENGINE" --hours 400 --ntheta 180 --out "$OUT/wear" --quiet > /dev/null   # 2-deg bins show the gaps; summary: $OUT/wear/wear.json
"$BUILD/ringsim" wear --engine "$ENGINE" --hours 1 --start cold --duration-s 150 --nx 40 --step-deg 2 --rigid \
    --out "$OUT/wear_cold" --quiet > /dev/null
bash host_sim/plots/plot_wear.sh "$OUT/wear" "$OUT" "$OUT/wear_cold"
ls -1 "$OUT"/*.png
