#!/usr/bin/env bash
# `ringsim log` (docs/LOGS.md): help and usage errors, the CSV of a scenario read back by rs_log
# (ringsim log --read) byte for byte, and the candump -L output taken by can-utils, the independent
# peer: log2asc and log2long parse every line offline (can-utils' own lib.c parse_canframe), and
# the log that asc2log writes back from log2asc's ASC decodes (rs_log) to the same samples.
# Usage: BUILD=build bash tests/sh/test_ringsim_log.sh   (from the repository root)
set -u
BUILD=${BUILD:-build}
RS="$BUILD/ringsim"
ENGINE=host_sim/engines/study_5ring.ini
EPOCH=1700000000
. tests/sh/lib.sh
lib_tmp

require_exe "ringsim built" "$RS"

# ---- help, usage errors (exit 2, one line), bad input (exit 1, FILE:LINE), I/O (exit 3)
if "$RS" log --help >"$T/out" 2>"$T/err" && grep -q "^usage: ringsim log" "$T/out" && grep -q "nanrun" "$T/out" &&
    grep -q "exit status" "$T/out" && [ ! -s "$T/err" ]; then
    ok "log --help"
else
    bad "log --help" "$(head -c 200 "$T/err")"
fi
expect "unknown option" 2 "ringsim log: unknown option '--bogus'" "$RS" log --engine "$ENGINE" --scenario steady --bogus
expect "missing engine" 2 "missing --engine FILE" "$RS" log --scenario steady
expect "missing scenario" 2 "missing --scenario NAME" "$RS" log --engine "$ENGINE"
expect "unknown scenario" 2 "--scenario" "$RS" log --engine "$ENGINE" --scenario sideways
expect "cycles out of range" 2 "--cycles: expected an integer" "$RS" log --engine "$ENGINE" --scenario steady --cycles 0
expect "fd without candump" 2 "need --format candump" "$RS" log --engine "$ENGINE" --scenario steady --fd
expect "noise twice" 2 "exclude each other" "$RS" log --engine "$ENGINE" --scenario noise --noise 0.1 --noise-abs-pa 1e4
expect "scenario with read" 2 "not with --read" "$RS" log --read x.csv --scenario steady
EXPECT_ABSENT="$T/never.csv" expect "fault needs 4 cycles" 1 "scenario dead: --cycles: expected an integer in \[4, " \
    "$RS" log --engine "$ENGINE" --scenario dead --cycles 3 --out "$T/never.csv"
EXPECT_ABSENT="$T/never.log" expect "candump crank grid" 1 "not on the 0.02 deg grid of PCYL" \
    "$RS" log --engine "$ENGINE" --scenario steady --cycles 1 --step 0.01 --format candump --out "$T/never.log"
expect "missing engine file" 3 "cannot open" "$RS" log --engine "$T/nope.ini" --scenario steady
expect "missing log file" 3 "nope.csv: cannot open" "$RS" log --read "$T/nope.csv"
printf 'time_s,crank_deg,p_cyl_pa,speed_rpm\n0,0,1e5,1000\n0,1,1e5,1000\n' >"$T/bad.csv"
expect "bad log" 1 "bad.csv:3: field 'time_s': expected > 0 \(strictly increasing\)" "$RS" log --read "$T/bad.csv"

# ---- CSV: the header, one line a sample, read back by rs_log to the same bytes
"$RS" log --engine "$ENGINE" --scenario misfire --cycles 4 --out "$T/m.csv" 2>"$T/m.err"
hdr=$(head -1 "$T/m.csv")
nl=$(wc -l <"$T/m.csv")
ok_if "csv header and samples" "[ '$hdr' = time_s,crank_deg,p_cyl_pa,speed_rpm,t_oil_k,t_coolant_k ] && [ $nl -eq 2881 ]" "$nl lines"
"$RS" log --engine "$ENGINE" --scenario misfire --cycles 4 >"$T/m_stdout.csv" 2>/dev/null
check "stdout = --out" cmp "$T/m.csv" "$T/m_stdout.csv"
"$RS" log --read "$T/m.csv" --out "$T/m_back.csv" 2>"$T/back.err"
check "csv read back (rs_log) and rewritten byte-identical" cmp "$T/m.csv" "$T/m_back.csv"
check "read-back summary" grep -qE 'csv, 2880 samples, 4 cycles' "$T/back.err"
note "$(cat "$T/m.err")"

# ---- candump -L through can-utils
have_cu=1
for tool in log2asc log2long asc2log; do
    command -v "$tool" >/dev/null 2>&1 || have_cu=0
done
if [ "$have_cu" -eq 0 ]; then
    bad "can-utils installed (log2asc, log2long, asc2log)" "run bash tests/tools/ensure_deps.sh"
    summary
    exit $?
fi
for lay in classic fd; do
    fdopt=""
    [ "$lay" = fd ] && fdopt="--fd"
    "$RS" log --engine "$ENGINE" --scenario nanrun --cycles 4 --format candump $fdopt --epoch-s $EPOCH \
        --iface vcan0 --out "$T/$lay.log" 2>/dev/null
    n=$(wc -l <"$T/$lay.log")
    npcyl=$(grep -c " vcan0 08FF[46]000#" "$T/$lay.log")
    nodd=$(grep -cvE '^\(1700000000\.[0-9]{6}\) vcan0 [0-9A-F]{8}#(#1)?[0-9A-F]+$' "$T/$lay.log")
    first=$(head -1 "$T/$lay.log" | grep -c '^(1700000000.000000) vcan0 0CF00400#')
    ok_if "$lay: candump -L lines" "[ $n -gt 100 ] && [ $nodd -eq 0 ] && [ $first -eq 1 ]" \
        "$n lines, $npcyl pressure frames, $nodd not in candump's spelling"
    # log2asc: every frame a line of the ASC body (classic: "Rx   d 8", FD: "CANFD"), nothing refused
    log2asc -I "$T/$lay.log" vcan0 >"$T/$lay.asc" 2>"$T/$lay.asc.err"
    nasc=$(grep -cE " Rx +d [0-9] | CANFD +[0-9]+ Rx " "$T/$lay.asc")
    nfd=$(grep -c " CANFD " "$T/$lay.asc")
    if [ "$lay" = fd ]; then want_fd=$npcyl; else want_fd=0; fi
    ok_if "$lay: log2asc takes every frame" "[ $nasc -eq $n ] && [ $nfd -eq $want_fd ]" "$nasc of $n frames, $nfd CANFD"
    # log2long: the id and the payload of each frame as can-utils' parser reads them
    log2long <"$T/$lay.log" >"$T/$lay.long" 2>/dev/null
    nlong=$(wc -l <"$T/$lay.long")
    nlp=$(grep -c ' 08FF[46]000 ' "$T/$lay.long")
    ok_if "$lay: log2long takes every frame" "[ $nlong -eq $n ] && [ $nlp -eq $npcyl ]" "$nlong lines, $nlp pressure frames"
    # asc2log: the ASC back to a candump -L log written by can-utils (its own time base: now), read by
    # rs_log: the same samples as our log's, times shifted by one constant
    asc2log -I "$T/$lay.asc" -O "$T/$lay.cu.log" >/dev/null 2>&1
    "$RS" log --read "$T/$lay.log" --out "$T/$lay.ours.csv" 2>/dev/null
    "$RS" log --read "$T/$lay.cu.log" --out "$T/$lay.cu.csv" 2>"$T/$lay.cu.err"
    cmpres=$(paste -d, "$T/$lay.ours.csv" "$T/$lay.cu.csv" | awk -F, '
        NR == 1 { next }
        { for (k = 2; k <= 6; ++k) if ($k != $(k + 6)) { bad++; break }
          d = $7 - $1; if (NR == 2) d0 = d; if (d - d0 > 2e-6 || d0 - d > 2e-6) badt++ }
        END { printf "%d %d %d", NR - 1, bad + 0, badt + 0 }')
    set -- $cmpres
    ok_if "$lay: asc2log's candump log decodes to the same samples" "[ $1 -eq 2880 ] && [ $2 -eq 0 ] && [ $3 -eq 0 ]" \
        "$1 samples, $2 differ, $3 times off; $(head -c 200 "$T/$lay.cu.err")"
done
ncu=$(grep -c ',nan,' "$T/fd.cu.csv")
nours=$(grep -c ',nan,' "$T/fd.ours.csv")
ok_if "fd: the NaN run kept through can-utils" "[ $ncu -eq $nours ] && [ $nours -ge 19 ]" "$ncu NaN samples"

summary
exit $?
