#!/usr/bin/env bash
# The unit suites ran the same on the host and on the target: the host's passed count is the
# target's plus the multi-cylinder tests the target's one-cylinder build does not hold (RW_RUN_CYL,
# tests/rw_test.h), those are as many as the host ran, and nothing failed on either.
# Usage: counts_match.sh HOST_LOG TARGET_LOG
set -u
h=$(grep -E '^[0-9]+ passed, [0-9]+ failed' "$1" | tail -1)
t=$(grep -E '^[0-9]+ passed, [0-9]+ failed' "$2" | tail -1)
hc=$(grep -E '^multi-cylinder ' "$1" | tail -1)
tc=$(grep -E '^multi-cylinder ' "$2" | tail -1)
echo "host=[$h; $hc] target=[$t; $tc]"
read -r hp _ hf _ <<<"$h"
read -r tp _ tf _ <<<"$t"
hr=$(echo "$hc" | sed -n 's/^multi-cylinder \([0-9]*\) run, \([0-9]*\) not.*/\1/p')
ts=$(echo "$tc" | sed -n 's/^multi-cylinder \([0-9]*\) run, \([0-9]*\) not.*/\2/p')
[ -n "$h" ] && [ -n "$t" ] && [ "${hf:-1}" = 0 ] && [ "${tf:-1}" = 0 ] &&
    [ "$hp" -eq $((tp + ${ts:-0})) ] && [ "${hr:-0}" -eq "${ts:-0}" ]
