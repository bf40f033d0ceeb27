#!/usr/bin/env bash
# Regression of the reference solver's results across a refactoring:
#   tests/tools/output_regress.sh RINGSIM_BEFORE RINGSIM_AFTER [WORKDIR]
# runs trace, gas, cycle, compare and wear (warm and cold, coarse mesh) with both
# programs on the study engine and diffs every output file (CSV, JSON), with the
# run-time fields and the output directory names masked.  Prints the diff; exit 0
# when the results are byte-identical.  About 1 min per program here.
set -euo pipefail
a=$1; b=$2; w=${3:-$(mktemp -d)}
E=host_sim/engines/study_5ring.ini
run() { # run RINGSIM DIR
    local rs=$1 o=$2
    mkdir -p "$o"
    "$rs" trace --engine $E > "$o/trace.csv" 2>/dev/null
    "$rs" gas --engine $E --trace "$o/trace.csv" --out "$o/gas" > "$o/gas.json" 2>/dev/null
    "$rs" cycle --engine $E --trace "$o/trace.csv" --out "$o/cycle" --quiet > "$o/cycle.json"
    "$rs" compare --engine $E --trace "$o/trace.csv" --out "$o/compare" --quiet > "$o/compare.json"
    "$rs" wear --engine $E --hours 10 --nx 40 --step-deg 2 --rigid --out "$o/wear" --quiet > "$o/wear.json"
    "$rs" wear --engine $E --hours 1 --start cold --duration-s 20 --nx 40 --step-deg 2 --rigid \
        --out "$o/wear_cold" --quiet > "$o/wear_cold.json"
    # mask what differs by construction: run times and the output folder's name
    find "$o" -type f -name '*.json' -exec sed -i -E \
        -e 's/"run_time_s":[0-9.eE+-]+/"run_time_s":T/g' -e "s|$o|OUT|g" {} +
}
run "$a" "$w/before"
run "$b" "$w/after"
n=$(find "$w/before" -type f | wc -l)
if diff -r "$w/before" "$w/after"; then
    echo "output_regress: $n files byte-identical (run times and folder names masked) in $w"
else
    echo "output_regress: results differ (above)"; exit 1
fi
