#!/bin/sh
# HIL tests on a SocketCAN vcan interface (run inside the QEMU guest by
# tests/hil/hil.sh, or directly on a host that has vcan).  POSIX sh / busybox.
#   guest_tests.sh IFACE BINDIR OUTDIR
# BINDIR holds ringwear-ecu, rw_hil and study_5ring.ini; can-utils are on PATH.
# Prints `ok NAME ...` / `FAIL NAME ...` per check, `RW_HIL_FILE_BEGIN name`
# ... `RW_HIL_FILE_END` blocks with the logs the host checks against the DBC,
# `RW_HIL_FIGURE key value` lines with the measured figures, and finally
# `RW_HIL_RESULT pass=N fail=M`.
IF=${1:-vcan0}
BIN=${2:-/hil}
OUT=${3:-/tmp/hil}
mkdir -p "$OUT"
ENG="$BIN/study_5ring.ini"
pass=0
fail=0
ECU_PID=

ok() { echo "ok   $*"; pass=$((pass + 1)); }
bad() { echo "FAIL $*"; fail=$((fail + 1)); }
check() { # name condition-string detail
    if eval "$2"; then ok "$1: $3"; else bad "$1: $3 (wanted $2)"; fi
}
now_ms() { awk '{printf "%d\n", $1 * 1000}' /proc/uptime; }
val() { # val FILE NAME: the value of `play diag NAME V` or `diag [IDX] NAME V`
    awk -v n="$2" '($1 == "diag" && $2 == n) {v = $3} ($1 == "diag" && $3 == n) {v = $4}
                   ($1 == "play" && $2 == "diag" && $3 == n) {v = $4} END {print (v == "" ? -1 : v)}' "$1"
}
field() { # field FILE "play KEY" WORD: the word after WORD on the line starting with the key
    grep "^$2" "$1" | tail -n 1 | awk -v w="$3" '{for (i = 1; i < NF; i++) if ($i == w) {print $(i + 1); exit}}'
}
emit() { echo "RW_HIL_FILE_BEGIN $2"; cat "$1"; echo "RW_HIL_FILE_END"; }
figure() { echo "RW_HIL_FIGURE $*"; }

# Determinism: the checks that compare counts must not depend on how fast the (emulated, possibly
# CPU-starved) guest runs.  They use flow control instead of wall-clock pacing: the bus player runs
# with --rate ecu (after every 64 frames it waits until the ECU's DIAG rx_frames counter has seen
# them all), canplayer replays in chunks of 64 frames with `rw_hil sync` in between, and the ECU runs
# with its input timeouts lengthened to 10 s ($LOSSLESS), since a guest starved for more than 50 ms
# would otherwise see the pressure / EEC1 go stale and drop samples (sample_nospeed, a gap, an
# incomplete cycle).  The real-time run is kept as a measured figure (RW_HIL_FIGURE), not a check;
# the timeouts themselves are checked in test 8.
LOSSLESS="--timeouts 10000,10000,10000"
CHUNK=64
# listening PID...: wait (at most 5 s) until each process has opened a socket, then 0.1 s for its
# bind and filter.  A fixed sleep alone raced on a slow (TCG, loaded) guest: candump started after
# the first frames and the 100k round trip came up a few thousand short, at the 60 s timeout.
listening() {
    for _p in "$@"; do
        _i=0
        while [ $_i -lt 100 ] && ! ls -l "/proc/$_p/fd" 2>/dev/null | grep -q 'socket:'; do
            sleep 0.05
            _i=$((_i + 1))
        done
    done
    sleep 0.1
}
ecu_start() { # ecu_start NAME [ECU OPTIONS...]
    _n=$1; shift
    "$BIN/ringwear-ecu" --can "$IF" --quiet "$@" > "$OUT/$_n.ecu" 2>&1 &
    ECU_PID=$!
    sleep 0.3
}
ecu_stop() {
    if [ -n "$ECU_PID" ]; then
        kill -TERM "$ECU_PID" 2>/dev/null
        wait "$ECU_PID" 2>/dev/null
        ECU_PID=
    fi
}

# ---- 1. vcan itself: 100k frames cangen -> candump
timeout 60 candump -r 16777216 -n 100000 "$IF,123:7FF" > "$OUT/rt.log" &
CD=$!
listening $CD
t0=$(now_ms)
cangen "$IF" -g 0 -I 123 -L 8 -D i -n 100000 -p 10
wait $CD
t1=$(now_ms)
n=$(wc -l < "$OUT/rt.log")
figure roundtrip_100k_ms $((t1 - t0))
check vcan-roundtrip-100k '[ "$n" -eq 100000 ]' "$n frames received in $((t1 - t0)) ms"

# ---- 2. the ECU answers
ecu_start answer
n=$(timeout 3 candump -n 3 "$IF,10FF23A0:1FFFFFFF" | wc -l)
check ecu-answers-status '[ "$n" -eq 3 ]' "$n STATUS frames within 3 s"
ecu_stop

# ---- 3. lossless play (paced by the ECU), classic layout, default (window) schedule; candump records both sides
ecu_start play $LOSSLESS
candump -r 16777216 -L "$IF,000000A0:000000FF" > "$OUT/ecu_out.log" &
CD1=$!
candump -r 16777216 -L "$IF,08FF1000:1FFFFFFF" "$IF,0CF00400:1FFFFFFF" "$IF,18FEEE00:1FFFFFFF" > "$OUT/player.log" &
CD2=$!
listening $CD1 $CD2
"$BIN/rw_hil" play --can "$IF" --engine "$ENG" --cycles 20 --rate ecu --log "$OUT/play1.candump" > "$OUT/play1.txt" 2>&1
"$BIN/rw_hil" diag --can "$IF" > "$OUT/diag1.txt"
sleep 0.2
kill $CD1 $CD2 2>/dev/null
wait $CD1 $CD2 2>/dev/null
ecu_stop
cat "$OUT/play1.txt"
check play-classic-cycles '[ "$(val $OUT/play1.txt est_cycles)" -eq 19 ]' "est_cycles=$(val $OUT/play1.txt est_cycles)"
check play-classic-no-gaps '[ "$(val $OUT/play1.txt est_gaps)" -eq 0 ] && [ "$(val $OUT/play1.txt est_rej_order)" -eq 0 ]' \
    "gaps=$(val $OUT/play1.txt est_gaps) rej_order=$(val $OUT/play1.txt est_rej_order)"
check play-classic-clean-e2e '[ "$(val $OUT/play1.txt e2e_error)" -eq 0 ] && [ "$(val $OUT/play1.txt e2e_lost)" -eq 0 ] && [ "$(val $OUT/play1.txt rx_overflow)" -eq 0 ]' \
    "e2e_error=$(val $OUT/play1.txt e2e_error) e2e_lost=$(val $OUT/play1.txt e2e_lost) rx_overflow=$(val $OUT/play1.txt rx_overflow)"
sent=$(field "$OUT/play1.txt" "play sent" pcyl)
check play-classic-every-frame '[ "$(val $OUT/play1.txt pcyl_ok)" -eq "$sent" ]' "pcyl_ok=$(val $OUT/play1.txt pcyl_ok) sent=$sent"
samples=$(( $(val $OUT/play1.txt est_samples_ok) + $(val $OUT/play1.txt sample_nospeed) ))
check play-classic-every-sample '[ "$(val $OUT/play1.txt est_samples_ok)" -eq $((176 * 20)) ] && [ "$(val $OUT/play1.txt sample_nospeed)" -eq 0 ]' \
    "accepted=$(val $OUT/play1.txt est_samples_ok) of $((176 * 20)), nospeed=$(val $OUT/play1.txt sample_nospeed)"
syncfail=$(field "$OUT/play1.txt" "play pace" failed)
senderr=$(field "$OUT/play1.txt" "play sent" send_errors)
check play-classic-paced '[ "$syncfail" = 0 ] && [ "$senderr" = 0 ]' "$(grep '^play pace' "$OUT/play1.txt"), send_errors $senderr"
n=$(grep -c . "$OUT/player.log")
want=$(( $(field "$OUT/play1.txt" "play sent" sent) - $(field "$OUT/play1.txt" "play sent" requests) ))
check candump-sees-player '[ "$n" -eq "$want" ]' "$n player frames recorded of $want sent (requests excluded)"
emit "$OUT/ecu_out.log" ecu_out.log
emit "$OUT/diag1.txt" diag1.txt

# ---- 3c. the same lossless play through the loopback HAL (the ECU firmware in the player's process,
# the in-memory bus of hal/sim/loopback.c): the ECU over vcan gives the same per-ring outputs and wear table
"$BIN/rw_hil" play --can loopback --engine "$ENG" --cycles 20 --rate ecu --ecu-timeouts 10000,10000,10000 \
    > "$OUT/play_lb.txt" 2>&1
grep -E '^play (ring|wear) ' "$OUT/play1.txt" > "$OUT/outputs_vcan.txt"
grep -E '^play (ring|wear) ' "$OUT/play_lb.txt" > "$OUT/outputs_lb.txt"
nr=$(grep -c '^play ring' "$OUT/outputs_vcan.txt")
nw=$(field "$OUT/play1.txt" "play wear_table" bins)
check vcan-outputs-equal-loopback '[ "$nr" -eq 5 ] && [ "${nw:-0}" -gt 0 ] && cmp -s "$OUT/outputs_vcan.txt" "$OUT/outputs_lb.txt"' \
    "$nr RING lines, $nw liner bins, table digest vcan $(field "$OUT/play1.txt" "play wear_table" digest) loopback $(field "$OUT/play_lb.txt" "play wear_table" digest)"
check loopback-same-samples '[ "$(val $OUT/play_lb.txt est_samples_ok)" -eq "$(val $OUT/play1.txt est_samples_ok)" ]' \
    "loopback $(val $OUT/play_lb.txt est_samples_ok) vcan $(val $OUT/play1.txt est_samples_ok)"

# ---- 3d. one sample per degree (full schedule) over vcan: the ECU's RING outputs, checked against
# the reference solver on the host (hil.sh, ringsim compare)
ecu_start full $LOSSLESS
"$BIN/rw_hil" play --can "$IF" --engine "$ENG" --cycles 12 --rate ecu --schedule full > "$OUT/play_full.txt" 2>&1
ecu_stop
check play-full-every-sample '[ "$(val $OUT/play_full.txt est_samples_ok)" -eq 8640 ] && [ "$(grep -c "^play ring" "$OUT/play_full.txt")" -eq 5 ]' \
    "accepted=$(val $OUT/play_full.txt est_samples_ok) of 8640, $(grep -c '^play ring' "$OUT/play_full.txt") RING lines"
emit "$OUT/play_full.txt" play_full.txt

# ---- 3b. the same play in real time against the ECU's default timeouts: a measured figure only
# (under CPU starvation samples arrive with a stale speed and cycles get gaps; not an assertion)
ecu_start play_rt
"$BIN/rw_hil" play --can "$IF" --engine "$ENG" --cycles 20 > "$OUT/play_rt.txt" 2>&1
ecu_stop
R="$OUT/play_rt.txt"
figure realtime_classic "$(grep '^play duration_s' "$R"), pcyl_ok $(val $R pcyl_ok) of $(field $R 'play sent' pcyl), est_samples_ok $(val $R est_samples_ok) of $((176 * 20)), sample_nospeed $(val $R sample_nospeed), est_gaps $(val $R est_gaps), est_cycles_incomplete $(val $R est_cycles_incomplete), speed_stale $(val $R speed_stale), pcyl_stale $(val $R pcyl_stale), rx_overflow $(val $R rx_overflow)"
figure latency_classic_us "$(grep '^play latency_us' "$R")"

# ---- 4. canplayer replays the candump log of the player: same accepted samples and cycles.  canplayer
# has no flow control: it replays chunks of $CHUNK frames, and `rw_hil sync` waits until the ECU has
# taken each chunk (and the sync requests) off its queue before the next.
ecu_start replay $LOSSLESS
rm -rf "$OUT/chunks" && mkdir -p "$OUT/chunks"
awk -v d="$OUT/chunks" -v c=$CHUNK 'NR % c == 1 {if (f != "") close(f); f = sprintf("%s/c%05d.log", d, ++k)} {print > f}' "$OUT/player.log"
nrx=0
syncfail=0
for c in "$OUT"/chunks/c*.log; do
    canplayer -I "$c" 2>&1
    nrx=$((nrx + $(grep -c . "$c")))
    "$BIN/rw_hil" sync --can "$IF" "$nrx" > "$OUT/sync.txt" || { syncfail=$((syncfail + 1)); cat "$OUT/sync.txt"; }
    nrx=$((nrx + $(awk '{print $NF}' "$OUT/sync.txt")))
done
check canplayer-chunks-synced '[ "$syncfail" -eq 0 ]' "$(ls "$OUT"/chunks | wc -l) chunks of $CHUNK frames, $syncfail syncs failed"
"$BIN/rw_hil" diag --can "$IF" > "$OUT/diag_replay.txt"
ecu_stop
emit "$OUT/diag_replay.txt" diag_replay.txt
# both runs are lossless: accepted samples, cycles, frames, gaps and drops must be the same exactly
for k in est_samples_ok sample_nospeed est_cycles est_cycles_incomplete pcyl_ok est_gaps e2e_error e2e_lost rx_overflow; do
    a=$(val "$OUT/play1.txt" $k)
    b=$(val "$OUT/diag_replay.txt" $k)
    check "canplayer-same-$k" '[ "$a" -eq "$b" ]' "play=$a canplayer=$b"
done
# the bus player reads the same log format
ecu_start replay2 $LOSSLESS
"$BIN/rw_hil" play --can "$IF" --replay "$OUT/player.log" --rate ecu --wait-ms 300 > "$OUT/replay2.txt" 2>&1
ecu_stop
check rs-play-replays-candump '[ "$(val $OUT/replay2.txt est_samples_ok)" -eq "$(val $OUT/play1.txt est_samples_ok)" ] && [ "$(val $OUT/replay2.txt est_gaps)" -eq "$(val $OUT/play1.txt est_gaps)" ] && [ "$(val $OUT/replay2.txt est_cycles)" -eq "$(val $OUT/play1.txt est_cycles)" ]' \
    "samples $(val $OUT/replay2.txt est_samples_ok) vs $(val $OUT/play1.txt est_samples_ok), gaps $(val $OUT/replay2.txt est_gaps) vs $(val $OUT/play1.txt est_gaps), cycles $(val $OUT/replay2.txt est_cycles) vs $(val $OUT/play1.txt est_cycles)"

# ---- 5. CAN FD layout, one sample per degree (lossless, paced by the ECU)
ecu_start fd --fd $LOSSLESS
"$BIN/rw_hil" play --can "$IF" --engine "$ENG" --cycles 10 --layout fd --rate ecu > "$OUT/play_fd.txt" 2>&1
ecu_stop
cat "$OUT/play_fd.txt"
samples=$(( $(val $OUT/play_fd.txt est_samples_ok) + $(val $OUT/play_fd.txt sample_nospeed) ))
check play-fd-every-sample '[ "$samples" -eq 7200 ] && [ "$(val $OUT/play_fd.txt est_gaps)" -eq 0 ] && [ "$(val $OUT/play_fd.txt e2e_error)" -eq 0 ]' \
    "accepted+nospeed=$samples of 7200, gaps=$(val $OUT/play_fd.txt est_gaps)"
check play-fd-cycles '[ "$(val $OUT/play_fd.txt est_cycles)" -eq 9 ]' "est_cycles=$(val $OUT/play_fd.txt est_cycles)"
figure latency_fd_us_paced "$(grep '^play latency_us' "$OUT/play_fd.txt") (--rate ecu: a wrap frame may queue behind its burst)"

# ---- 6. throughput: one sample per degree in classic frames (3150 frames/s at 1050 rpm in real time)
ecu_start tp_play
candump -L "$IF,08FF1000:1FFFFFFF" "$IF,0CF00400:1FFFFFFF" > "$OUT/tp.log" &
CD=$!
listening $CD
"$BIN/rw_hil" play --can "$IF" --engine "$ENG" --cycles 40 --schedule full --rate max > "$OUT/tp_play.txt" 2>&1
kill $CD 2>/dev/null; wait $CD 2>/dev/null
ecu_stop
figure throughput_player "$(grep '^play duration_s' "$OUT/tp_play.txt"), ECU accepted $(val $OUT/tp_play.txt pcyl_ok) of $(field $OUT/tp_play.txt 'play sent' pcyl), rx_overflow $(val $OUT/tp_play.txt rx_overflow)"
# canplayer -t: the recorded frames back to back, faster than the bus player can make them
ecu_start tp_canplayer
n=$(grep -c '08FF1000#' "$OUT/tp.log")
t0=$(now_ms)
canplayer -t -I "$OUT/tp.log"
t1=$(now_ms)
sleep 1
"$BIN/rw_hil" diag --can "$IF" > "$OUT/diag_tp.txt"
ecu_stop
okf=$(val "$OUT/diag_tp.txt" pcyl_ok)
lost=$(( $(val $OUT/diag_tp.txt rx_overflow) + $(val $OUT/diag_tp.txt e2e_lost) + $(val $OUT/diag_tp.txt e2e_wrong_seq) ))
dt=$((t1 - t0)); [ "$dt" -gt 0 ] || dt=1
figure throughput_canplayer "$n pressure frames in $dt ms = $((n * 1000 / dt)) frames/s offered; ECU accepted $okf, counted lost $lost (rx_overflow + e2e_lost + e2e_wrong_seq)"
emit "$OUT/diag_tp.txt" diag_tp.txt
check throughput-no-silent-loss '[ $((okf + lost)) -ge "$n" ]' "accepted $okf + counted lost $lost >= $n offered"
# the rate is a figure (speed is for benchmarks, not tests): real time needs 3150 frames/s
figure throughput_canplayer_accepted_per_s "$((okf * 1000 / dt)) (real time needs 3150; accepted all: $([ "$okf" -eq "$n" ] && echo yes || echo no))"

# ---- 7. fault injection, no engine running: exact counts, nothing reaches the estimator
ecu_start faults
for k in crc:100 dlc:100 foreign:100 badfield:50 repeat:50 jump:50 na:50; do
    "$BIN/rw_hil" inject --can "$IF" "${k%%:*}" "${k##*:}" > /dev/null
done
cansend "$IF" 20000040#0000000000000000   # bus-off
cansend "$IF" 20000004#0001000000000000   # controller: rx overflow
cansend "$IF" 20000004#0010000000000000   # controller: rx error passive
cansend "$IF" 20000008#0000000000000000   # protocol violation
sleep 0.3
"$BIN/rw_hil" diag --can "$IF" > "$OUT/diag_faults.txt"
alive=$(timeout 2 candump -n 2 "$IF,10FF23A0:1FFFFFFF" | wc -l)
ecu_stop
cat "$OUT/diag_faults.txt"
D="$OUT/diag_faults.txt"
check fault-bad-crc '[ "$(val $D e2e_error)" -eq 100 ]' "e2e_error=$(val $D e2e_error) of 100"
check fault-wrong-dlc '[ "$(val $D dlc_error)" -eq 100 ]' "dlc_error=$(val $D dlc_error) of 100"
check fault-foreign-sa '[ "$(val $D foreign_sa)" -eq 100 ]' "foreign_sa=$(val $D foreign_sa) of 100"
check fault-bad-field '[ "$(val $D field_error)" -eq 50 ]' "field_error=$(val $D field_error) of 50"
check fault-repeated-counter '[ "$(val $D e2e_repeated)" -ge 49 ]' "e2e_repeated=$(val $D e2e_repeated) of 50 (the first syncs)"
check fault-counter-jump '[ "$(val $D e2e_wrong_seq)" -ge 49 ]' "e2e_wrong_seq=$(val $D e2e_wrong_seq) of 50"
check fault-sample-na '[ "$(val $D sample_na)" -eq 100 ]' "sample_na=$(val $D sample_na) of 100"
check fault-error-frames '[ "$(val $D err_frames)" -eq 4 ] && [ "$(val $D bus_off)" -ge 1 ] && [ "$(val $D rx_overflow)" -ge 1 ] && [ "$(val $D bus_warning)" -ge 1 ]' \
    "err_frames=$(val $D err_frames) bus_off=$(val $D bus_off) rx_overflow=$(val $D rx_overflow) bus_warning=$(val $D bus_warning)"
check fault-nothing-reached-estimator '[ "$(val $D est_samples_ok)" -eq 0 ] && [ "$(val $D est_rej_range)" -eq 0 ]' \
    "est_samples_ok=$(val $D est_samples_ok) est_rej_range=$(val $D est_rej_range)"
check fault-ecu-still-answers '[ "$alive" -eq 2 ]' "$alive STATUS frames after the faults"
figure faults_injected "crc 100 dlc 100 foreign 100 badfield 50 repeat 50 jump 50 na 50 errframes 4"
figure faults_counted "$(tr '\n' ' ' < "$D")"

# ---- 8. cangen floods the input identifiers while the engine runs; then the pressure stops
ecu_start flood
"$BIN/rw_hil" play --can "$IF" --engine "$ENG" --cycles 30 > "$OUT/flood_play.txt" 2>&1 &
PL=$!
sleep 0.5
cangen "$IF" -g 0 -p 10 -e -I 08FF1000 -L 8 -D r -n 5000
cangen "$IF" -g 0 -p 10 -e -I 08FF1000 -L r -D r -n 2000
cangen "$IF" -g 0 -p 10 -e -I 0CF004AA -L 8 -D r -n 2000    # EEC1 from a foreign node
wait $PL
sleep 0.4   # pressure and speed stop: stale
"$BIN/rw_hil" diag --can "$IF" > "$OUT/diag_flood.txt"
alive=$(timeout 2 candump -n 2 "$IF,10FF23A0:1FFFFFFF" | wc -l)
kill -0 "$ECU_PID" 2>/dev/null && running=1 || running=0
ecu_stop
cat "$OUT/diag_flood.txt"
F="$OUT/diag_flood.txt"
check flood-ecu-survives '[ "$running" -eq 1 ] && [ "$alive" -eq 2 ]' "running=$running, $alive STATUS frames after the flood"
# every flood frame is counted as some fault, or as lost in the socket queue (rx_overflow), or passed E2E
# by chance (CRC-8: 1/256, then the counter window: 3/15)
sum=$(( $(val $F e2e_error) + $(val $F e2e_repeated) + $(val $F e2e_wrong_seq) + $(val $F field_error) + $(val $F dlc_error) + $(val $F foreign_sa) + $(val $F rx_overflow) ))
check flood-counted '[ "$sum" -ge 8900 ] && [ "$(val $F e2e_error)" -ge 1000 ] && [ "$(val $F dlc_error)" -ge 100 ] && [ "$(val $F foreign_sa)" -ge 100 ]' \
    "9000 flood frames: e2e_error=$(val $F e2e_error) wrong_seq=$(val $F e2e_wrong_seq) dlc_error=$(val $F dlc_error) foreign_sa=$(val $F foreign_sa) rx_overflow=$(val $F rx_overflow), sum $sum"
check flood-engine-still-estimated '[ "$(val $F est_cycles)" -ge 20 ]' "est_cycles=$(val $F est_cycles) of 29"
check flood-stale-pressure '[ "$(val $F pcyl_stale)" -ge 1 ] && [ "$(val $F speed_stale)" -ge 1 ]' \
    "pcyl_stale=$(val $F pcyl_stale) speed_stale=$(val $F speed_stale)"
grep -q '^state [0-9]* faults 0x[0-9a-f]*[13579bdf]$' "$OUT/flood.ecu" && stale_dm1=1 || stale_dm1=0
check flood-dm1-stale-active '[ "$stale_dm1" -eq 1 ]' "$(grep '^state' "$OUT/flood.ecu")"
figure flood_counted "$(tr '\n' ' ' < "$F")"

# ---- 9. wear record and authenticated service (issue 8)
[ -f "$BIN/svc_tests.sh" ] && . "$BIN/svc_tests.sh"

echo "RW_HIL_RESULT pass=$pass fail=$fail"
