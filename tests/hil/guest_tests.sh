#!/bin/sh
# HIL tests on a SocketCAN vcan interface (run inside the QEMU guest by
# tests/hil/hil.sh, or directly on a host that has vcan).  POSIX sh / busybox.
#   guest_tests.sh IFACE BINDIR OUTDIR
# BINDIR holds ringwear-ecu, rw_hil and study_5ring.ini; can-utils are on PATH.
# Prints `ok NAME ...` / `FAIL NAME ...` per check, `RW_HIL_FILE_BEGIN name`
# ... `RW_HIL_FILE_END` blocks with the logs the host checks against the DBC,
# `RW_HIL_FIGURE key value` lines with the measured figures (reported, never
# asserted), and finally `RW_HIL_RESULT pass=N fail=M`.  The helpers ok / bad /
# ok_if / wait_until come from tests/sh/lib.sh (in BINDIR).
#
# Robust to a slow or loaded host (an emulated guest starved of CPU): a count is
# checked exactly only where the sender is paced by the receiver (--rate ecu,
# rw_hil sync), where every frame fits the receiving socket's queue, or where the
# kernel counts the drops and they are accounted for (received + dropped = sent:
# candump -d reports SO_RXQ_OVFL, /proc/net/softnet_stat the input backlog);
# times and rates are figures; every wait is for a condition (a socket listed
# by the kernel, a frame seen), bounded, never a fixed sleep that could be short.
IF=${1:-vcan0}
BIN=${2:-/hil}
OUT=${3:-/tmp/hil}
mkdir -p "$OUT"
ENG="$BIN/study_5ring.ini"
. "$BIN/lib.sh"
ECU_PID=
DUMP_PID=
DUMP_DROPPED=0
MARK=524D4B   # the payload of the marker frames ("RMK", 3 bytes: no frame of the tests has 3)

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
warn() { echo "RW_HIL_WARN $*"; }

# the raw CAN receivers the kernel has registered (one per filter of a bound socket)
raw_receivers() { cat /proc/net/can/rcvlist_* 2>/dev/null | grep -c ' raw$'; }
# frames dropped by the input backlog so far (all CPUs)
softnet_dropped() {
    _s=0
    while read -r _a _b _rest; do _s=$((_s + 0x$_b)); done < /proc/net/softnet_stat
    echo "$_s"
}
has_socket() { ls -l "/proc/$1/fd" 2>/dev/null | grep -q 'socket:'; }

# dump_start FILE CANDUMP-ARGS...: candump -d (with drop counts) in the background into FILE, its pid
# in DUMP_PID; returns once the kernel lists its filters (/proc/net/can/rcvlist_*, one per filter):
# from then on it sees every frame.  (A fixed 0.2-0.3 s sleep raced on a slow guest.)  A log that is
# replayed takes one interface argument with all its filters: one socket keeps the bus order, while
# candump reads several sockets in turns, one frame each, and a starved candump reorders them.
dump_start() {
    _f=$1
    shift
    _want=0
    for _a in "$@"; do
        case "$_a" in
            "$IF") _want=$((_want + 1)) ;;
            "$IF",*) _want=$((_want + $(echo "${_a#*,}" | tr ',' '\n' | grep -c .))) ;;
        esac
    done
    _before=$(raw_receivers)
    candump -d "$@" > "$_f" 2> "$_f.err" &
    DUMP_PID=$!
    if [ -r /proc/net/can/rcvlist_fil ]; then
        wait_until 60 '[ "$(raw_receivers)" -ge $((_before + _want)) ]' || warn "candump $*: filters not listed after 60 s"
    else
        wait_until 60 'has_socket $DUMP_PID' || warn "candump $*: no socket after 60 s"
        sleep 0.5
    fi
}
dump_has_all() { # dump_has_all FILE MARKER...: every marker is in FILE
    _g=$1
    shift
    for _h in "$@"; do grep -q "${_h}\$" "$_g" || return 1; done
}
# dump_stop PID FILE MARKER...: stop a candump of dump_start once it has taken everything sent before:
# wait until FILE stops growing (1 s, at most 120 s), send each MARKER (ID#DATA matching one of its
# filters, one per socket) and wait until all are in FILE (at most 60 s, then once more).  A marker
# queued after the others carries its socket's final drop count.  Removes the marker and DROPCOUNT
# lines from FILE; DUMP_DROPPED: the frames its sockets dropped (SO_RXQ_OVFL, all sockets), dropped
# markers not included.
dump_stop() {
    _pid=$1
    _f=$2
    shift 2
    _k=0
    _last=-1
    while [ $_k -lt 120 ]; do
        _sz=$(wc -c < "$_f")
        [ "$_sz" = "$_last" ] && break
        _last=$_sz
        sleep 1
        _k=$((_k + 1))
    done
    _sent=0
    _marks=$*
    for _try in 1 2; do
        for _m in "$@"; do
            grep -q "${_m}\$" "$_f" || { cansend "$IF" "$_m"; _sent=$((_sent + 1)); }
        done
        wait_until 60 'dump_has_all "$_f" $_marks' && break
        warn "dump_stop $_f: markers not seen after 60 s (try $_try)"
    done
    kill -TERM "$_pid" 2>/dev/null
    wait "$_pid" 2>/dev/null
    _seen=0
    for _m in "$@"; do _seen=$((_seen + $(grep -c "${_m}\$" "$_f"))); done
    _drops=$(awk -v q="'" '/^DROPCOUNT:/ { i = index($0, " on " q); s = substr($0, i + 5); j = index(s, q)
                                           k = index($0, "total drops "); last[substr(s, 1, j - 1)] = substr($0, k + 12) + 0 }
                           END { n = 0; for (x in last) n += last[x]; print n }' "$_f")
    DUMP_DROPPED=$((_drops - (_sent - _seen)))
    grep -v '^DROPCOUNT' "$_f" > "$_f.tmp"
    for _m in "$@"; do
        grep -v "${_m}\$" "$_f.tmp" > "$_f.tmp2"
        mv "$_f.tmp2" "$_f.tmp"
    done
    mv "$_f.tmp" "$_f"
}

# Determinism: the checks that compare counts must not depend on how fast the (emulated, possibly
# CPU-starved) guest runs.  They use flow control instead of wall-clock pacing: the bus player runs
# with --rate ecu (after every 64 frames it waits until the ECU's DIAG rx_frames counter has seen
# them all), canplayer replays in chunks of 64 frames with `rw_hil sync` in between, and the ECU runs
# with its input timeouts lengthened to 10 s ($LOSSLESS), since a guest starved for more than 50 ms
# would otherwise see the pressure / EEC1 go stale and drop samples (sample_nospeed, a gap, an
# incomplete cycle).  The real-time run is kept as a measured figure (RW_HIL_FIGURE), not a check;
# the stale-input detection itself is checked in test 8 (on the lengthened timeouts).
LOSSLESS="--timeouts 10000,10000,10000"
CHUNK=64
ecu_start() { # ecu_start NAME [ECU OPTIONS...]: returns once the ECU sends (its socket bound, filters set)
    _n=$1
    shift
    "$BIN/ringwear-ecu" --can "$IF" --quiet --cylinders "${ECU_CYL:-1}" "$@" > "$OUT/$_n.ecu" 2>&1 &
    ECU_PID=$!
    timeout 60 candump -n 1 "$IF,10FF23A0:1FFFFFFF" > /dev/null 2>&1 || warn "ecu $_n: no STATUS frame within 60 s"
}
# the bench build (make: build/hil/ringwear-ecu-bench, RW_APP_BENCH_BUILD) with the time check off:
# for the plays faster than real time (--rate ecu, chunked canplayer); the product is ringwear-ecu
ecu_start_bench() { # ecu_start_bench NAME [ECU OPTIONS...]
    _n=$1
    shift
    "$BIN/ringwear-ecu-bench" --can "$IF" --quiet --cylinders "${ECU_CYL:-1}" --bench 86400 "$@" > "$OUT/$_n.ecu" 2>&1 &
    ECU_PID=$!
    timeout 60 candump -n 1 "$IF,10FF23A0:1FFFFFFF" > /dev/null 2>&1 || warn "ecu $_n: no STATUS frame within 60 s"
}
ecu_stop() {
    if [ -n "$ECU_PID" ]; then
        kill -TERM "$ECU_PID" 2>/dev/null
        wait "$ECU_PID" 2>/dev/null
        ECU_PID=
    fi
}

# ---- 1. vcan itself: cangen sends 100k frames as fast as it can into candump.  cangen is not paced
# by the receiver (it waits for the transmit queue only), so a starved candump drops frames; the
# kernel counts each drop, in candump's socket queue (SO_RXQ_OVFL: candump -d) or in the input
# backlog (/proc/net/softnet_stat).  Exact: received + dropped = sent, every frame received once
# and in order (the payload is cangen's counter).  The time is a figure.
sn0=$(softnet_dropped)
dump_start "$OUT/rt.log" -r 16777216 -L "$IF,123:7FF"
RT=$DUMP_PID
t0=$(now_ms)
cangen "$IF" -g 0 -I 123 -L 8 -D i -n 100000 -p 10
cg=$?
t1=$(now_ms)
dump_stop $RT "$OUT/rt.log" "123#$MARK"
t2=$(now_ms)
bd=$(($(softnet_dropped) - sn0))
sd=$DUMP_DROPPED
n=$(grep -c '#' "$OUT/rt.log")
# frames out of order or repeated: the counter (little-endian, < 2^24) of each line against the last
disorder=$(awk -F'#' 'function h(x) { return index("0123456789ABCDEF", substr(x, 1, 1)) * 16 + index("0123456789ABCDEF", substr(x, 2, 1)) - 17 }
                      NF == 2 { d = $2; v = h(substr(d, 1, 2)) + 256 * h(substr(d, 3, 2)) + 65536 * h(substr(d, 5, 2))
                                if (NR > 1 && v <= last) bad++; last = v }
                      END { print bad + 0 }' "$OUT/rt.log")
figure roundtrip_100k "cangen sent 100000 frames in $((t1 - t0)) ms; candump took the last by $((t2 - t0)) ms; dropped $sd in the socket queue, $bd in the backlog"
ok_if vcan-roundtrip-100k '[ "$cg" -eq 0 ] && [ $((n + sd + bd)) -eq 100000 ] && [ "$disorder" -eq 0 ]' \
    "cangen exit $cg; received $n + dropped $sd (socket queue) + $bd (backlog) of 100000 sent, $disorder out of order"

# ---- 2. the ECU answers: STATUS every 100 ms (the 30 s bound is for a starved guest only)
ecu_start answer
t0=$(now_ms)
n=$(timeout 30 candump -n 3 "$IF,10FF23A0:1FFFFFFF" | wc -l)
figure status_3_frames_ms $(($(now_ms) - t0))
ok_if ecu-answers-status '[ "$n" -eq 3 ]' "$n STATUS frames of 3"
ecu_stop

# ---- 3. lossless play (paced by the ECU), classic layout, default (window) schedule; candump records
# both sides (its queue holds them all: a drop would be counted and accounted for)
ecu_start_bench play $LOSSLESS
dump_start "$OUT/ecu_out.log" -r 16777216 -L "$IF,000000A0:000000FF"
CD1=$DUMP_PID
dump_start "$OUT/player.log" -r 16777216 -L "$IF,08FF4000:1FFFFFFF,0CF00400:1FFFFFFF,18FEEE00:1FFFFFFF"
CD2=$DUMP_PID
"$BIN/rw_hil" play --can "$IF" --engine "$ENG" --cycles 20 --rate ecu --log "$OUT/play1.candump" > "$OUT/play1.txt" 2>&1
"$BIN/rw_hil" diag --can "$IF" > "$OUT/diag1.txt"
ecu_stop
dump_stop $CD1 "$OUT/ecu_out.log" "1FFFFFA0#$MARK"
dump_stop $CD2 "$OUT/player.log" "08FF4000#$MARK"
pdrop=$DUMP_DROPPED
cat "$OUT/play1.txt"
ok_if play-classic-cycles '[ "$(val $OUT/play1.txt est_cycles)" -eq 19 ]' "est_cycles=$(val $OUT/play1.txt est_cycles)"
ok_if play-classic-no-gaps '[ "$(val $OUT/play1.txt est_gaps)" -eq 0 ] && [ "$(val $OUT/play1.txt est_rej_order)" -eq 0 ]' \
    "gaps=$(val $OUT/play1.txt est_gaps) rej_order=$(val $OUT/play1.txt est_rej_order)"
ok_if play-classic-clean-e2e '[ "$(val $OUT/play1.txt e2e_error)" -eq 0 ] && [ "$(val $OUT/play1.txt e2e_lost)" -eq 0 ] && [ "$(val $OUT/play1.txt rx_overflow)" -eq 0 ]' \
    "e2e_error=$(val $OUT/play1.txt e2e_error) e2e_lost=$(val $OUT/play1.txt e2e_lost) rx_overflow=$(val $OUT/play1.txt rx_overflow)"
sent=$(field "$OUT/play1.txt" "play sent" pcyl)
ok_if play-classic-every-frame '[ "$(val $OUT/play1.txt pcyl_ok)" -eq "$sent" ]' "pcyl_ok=$(val $OUT/play1.txt pcyl_ok) sent=$sent"
samples=$(( $(val $OUT/play1.txt est_samples_ok) + $(val $OUT/play1.txt sample_nospeed) ))
ok_if play-classic-every-sample '[ "$(val $OUT/play1.txt est_samples_ok)" -eq $((176 * 20)) ] && [ "$(val $OUT/play1.txt sample_nospeed)" -eq 0 ]' \
    "accepted=$(val $OUT/play1.txt est_samples_ok) of $((176 * 20)), nospeed=$(val $OUT/play1.txt sample_nospeed)"
syncfail=$(field "$OUT/play1.txt" "play pace" failed)
senderr=$(field "$OUT/play1.txt" "play sent" send_errors)
ok_if play-classic-paced '[ "$syncfail" = 0 ] && [ "$senderr" = 0 ]' "$(grep '^play pace' "$OUT/play1.txt"), send_errors $senderr"
n=$(grep -c . "$OUT/player.log")
want=$(( $(field "$OUT/play1.txt" "play sent" sent) - $(field "$OUT/play1.txt" "play sent" requests) ))
ok_if candump-sees-player '[ $((n + pdrop)) -eq "$want" ]' "$n player frames recorded + $pdrop dropped (counted) of $want sent (requests excluded)"
emit "$OUT/ecu_out.log" ecu_out.log
emit "$OUT/diag1.txt" diag1.txt

# ---- 3c. the same lossless play through the loopback HAL (the ECU firmware in the player's process,
# the in-memory bus of hal/sim/loopback.c): the ECU over vcan gives the same per-ring outputs and wear table
"$BIN/rw_hil" play --can loopback --engine "$ENG" --cycles 20 --rate ecu --ecu-timeouts 10000,10000,10000 --ecu-bench \
    > "$OUT/play_lb.txt" 2>&1
grep -E '^play (ring|wear) ' "$OUT/play1.txt" > "$OUT/outputs_vcan.txt"
grep -E '^play (ring|wear) ' "$OUT/play_lb.txt" > "$OUT/outputs_lb.txt"
nr=$(grep -c '^play ring' "$OUT/outputs_vcan.txt")
nw=$(field "$OUT/play1.txt" "play wear_table" bins)
ok_if vcan-outputs-equal-loopback '[ "$nr" -eq 5 ] && [ "${nw:-0}" -gt 0 ] && cmp -s "$OUT/outputs_vcan.txt" "$OUT/outputs_lb.txt"' \
    "$nr RING lines, $nw liner bins, table digest vcan $(field "$OUT/play1.txt" "play wear_table" digest) loopback $(field "$OUT/play_lb.txt" "play wear_table" digest)"
ok_if loopback-same-samples '[ "$(val $OUT/play_lb.txt est_samples_ok)" -eq "$(val $OUT/play1.txt est_samples_ok)" ]' \
    "loopback $(val $OUT/play_lb.txt est_samples_ok) vcan $(val $OUT/play1.txt est_samples_ok)"

# ---- 3d. one sample per degree (full schedule) over vcan: the ECU's RING outputs, checked against
# the reference solver on the host (hil.sh, ringsim compare)
ecu_start_bench full $LOSSLESS
"$BIN/rw_hil" play --can "$IF" --engine "$ENG" --cycles 12 --rate ecu --schedule full > "$OUT/play_full.txt" 2>&1
ecu_stop
ok_if play-full-every-sample '[ "$(val $OUT/play_full.txt est_samples_ok)" -eq 8640 ] && [ "$(grep -c "^play ring" "$OUT/play_full.txt")" -eq 5 ]' \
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
ecu_start_bench replay $LOSSLESS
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
nchunks=$(ls "$OUT"/chunks | wc -l)
ok_if canplayer-chunks-synced '[ "$nchunks" -gt 0 ] && [ "$syncfail" -eq 0 ]' "$nchunks chunks of $CHUNK frames, $syncfail syncs failed"
"$BIN/rw_hil" diag --can "$IF" > "$OUT/diag_replay.txt"
ecu_stop
emit "$OUT/diag_replay.txt" diag_replay.txt
# both runs are lossless: accepted samples, cycles, frames, gaps and drops must be the same exactly
for k in est_samples_ok sample_nospeed est_cycles est_cycles_incomplete pcyl_ok est_gaps e2e_error e2e_lost rx_overflow; do
    a=$(val "$OUT/play1.txt" $k)
    b=$(val "$OUT/diag_replay.txt" $k)
    ok_if "canplayer-same-$k" '[ "$a" -eq "$b" ]' "play=$a canplayer=$b"
done
# the bus player reads the same log format
ecu_start_bench replay2 $LOSSLESS
"$BIN/rw_hil" play --can "$IF" --replay "$OUT/player.log" --rate ecu --wait-ms 300 > "$OUT/replay2.txt" 2>&1
ecu_stop
ok_if rs-play-replays-candump '[ "$(val $OUT/replay2.txt est_samples_ok)" -eq "$(val $OUT/play1.txt est_samples_ok)" ] && [ "$(val $OUT/replay2.txt est_gaps)" -eq "$(val $OUT/play1.txt est_gaps)" ] && [ "$(val $OUT/replay2.txt est_cycles)" -eq "$(val $OUT/play1.txt est_cycles)" ]' \
    "samples $(val $OUT/replay2.txt est_samples_ok) vs $(val $OUT/play1.txt est_samples_ok), gaps $(val $OUT/replay2.txt est_gaps) vs $(val $OUT/play1.txt est_gaps), cycles $(val $OUT/replay2.txt est_cycles) vs $(val $OUT/play1.txt est_cycles)"

# ---- 5. CAN FD layout, one sample per degree (lossless, paced by the ECU)
ecu_start_bench fd --fd $LOSSLESS
"$BIN/rw_hil" play --can "$IF" --engine "$ENG" --cycles 10 --layout fd --rate ecu > "$OUT/play_fd.txt" 2>&1
ecu_stop
cat "$OUT/play_fd.txt"
samples=$(( $(val $OUT/play_fd.txt est_samples_ok) + $(val $OUT/play_fd.txt sample_nospeed) ))
ok_if play-fd-every-sample '[ "$samples" -eq 7200 ] && [ "$(val $OUT/play_fd.txt est_gaps)" -eq 0 ] && [ "$(val $OUT/play_fd.txt e2e_error)" -eq 0 ]' \
    "accepted+nospeed=$samples of 7200, gaps=$(val $OUT/play_fd.txt est_gaps)"
ok_if play-fd-cycles '[ "$(val $OUT/play_fd.txt est_cycles)" -eq 9 ]' "est_cycles=$(val $OUT/play_fd.txt est_cycles)"
figure latency_fd_us_paced "$(grep '^play latency_us' "$OUT/play_fd.txt") (--rate ecu: a wrap frame may queue behind its burst)"

# ---- 5b. the product's time check (issue 14 finding 5): the production ECU, played 20 cycles as fast
# as the player can, credits no cycle; the dropped samples are counted (sample_time) and raise DM1
# SPN 520199 (= 0x7F007, FMI 2: "07 F0 E2")
ecu_start timecheck $LOSSLESS
timeout 60 candump -n 400 "$IF,18FECAA0:1FFFFFFF" > "$OUT/tc_dm1.txt" 2>&1 &
TCD=$!
"$BIN/rw_hil" play --can "$IF" --engine "$ENG" --cycles 20 --rate ecu > "$OUT/play_tc.txt" 2>&1
timeout 10 candump -n 3 "$IF,18FECAA0:1FFFFFFF" >> "$OUT/tc_dm1.txt" 2>&1
kill "$TCD" 2>/dev/null; wait "$TCD" 2>/dev/null
ecu_stop
ok_if time-check-no-cycles-faster-than-real-time '[ "$(val $OUT/play_tc.txt est_cycles)" -le 2 ] && [ "$(val $OUT/play_tc.txt sample_time)" -gt 1000 ] && grep -qi "07 F0 E2" "$OUT/tc_dm1.txt"' \
    "est_cycles=$(val $OUT/play_tc.txt est_cycles) (19 in bench mode), sample_time=$(val $OUT/play_tc.txt sample_time), DM1 520199 seen $(grep -ci '07 F0 E2' "$OUT/tc_dm1.txt")"

# ---- 5c. six cylinders (issue 17): the engine's pressure of cylinders 1..6 on CAN FD, one sample per
# degree, fired 120 deg apart, their loads spread by 4 %, each on its own PGN; the ECU over vcan
# estimates every one and reads each wear table back on request (rw_hil play requests every
# cylinder's at the end), equal to the same play through the in-process ECU (loopback); can-utils
# record every cylinder's WEAR frames and ask for cylinder 6's table themselves
ECU_CYL=6
ecu_start_bench cyl6 --fd $LOSSLESS
ECU_CYL=1
dump_start "$OUT/cyl6_wear.log" -r 16777216 -L "$IF,18FFA000:1FFFE000"
CD6=$DUMP_PID
"$BIN/rw_hil" play --can "$IF" --engine "$ENG" --cycles 10 --layout fd --rate ecu --cylinders 6 --spread 4 \
    > "$OUT/play_c6.txt" 2>&1
n6a=$(grep -c ' 18FFA5A0#' "$OUT/cyl6_wear.log")
cansend "$IF" 18EAA0F9#A5FF00 # can-utils: request cylinder 6's table (PGN 0xFFA5) as a burst
wait_until 30 '[ "$(grep -c " 18FFA5A0#" "$OUT/cyl6_wear.log")" -ge $((n6a + 69)) ]'
ecu_stop
dump_stop $CD6 "$OUT/cyl6_wear.log" "18FFBFF9#$MARK"
"$BIN/rw_hil" play --can loopback --engine "$ENG" --cycles 10 --layout fd --rate ecu --cylinders 6 --spread 4 \
    --ecu-timeouts 10000,10000,10000 --ecu-bench > "$OUT/play_c6_lb.txt" 2>&1
grep -E '^play (cyl [0-9]+ )?(ring|wear) ' "$OUT/play_c6.txt" > "$OUT/outputs_c6_vcan.txt"
grep -E '^play (cyl [0-9]+ )?(ring|wear) ' "$OUT/play_c6_lb.txt" > "$OUT/outputs_c6_lb.txt"
ndig=$(grep -E '^play (cyl [0-9]+ )?wear_table ' "$OUT/play_c6.txt" | awk '{print $NF}' | sort -u | wc -l)
nbins=$(grep -E '^play (cyl [0-9]+ )?wear_table ' "$OUT/play_c6.txt" | awk '{s += $(NF - 2)} END {print s + 0}')
ok_if cyl6-every-cylinder-read-back '[ "$ndig" -eq 6 ] && [ "$nbins" -eq $((6 * 64)) ] && [ "$(grep -c "ring" "$OUT/outputs_c6_vcan.txt")" -eq $((6 * 5 + 6 * 5)) ]' \
    "$ndig distinct tables of 6, $nbins liner bins of $((6 * 64)) read back over vcan"
ok_if cyl6-vcan-equals-loopback 'cmp -s "$OUT/outputs_c6_vcan.txt" "$OUT/outputs_c6_lb.txt"' \
    "$(wc -l < "$OUT/outputs_c6_vcan.txt") output lines vcan, $(wc -l < "$OUT/outputs_c6_lb.txt") loopback, $(paste -d '|' "$OUT/outputs_c6_vcan.txt" "$OUT/outputs_c6_lb.txt" | awk -F'|' '$1 != $2' | wc -l) differ"
wc6=""
few=0
for c in 0 1 2 3 4 5; do
    _n=$(grep -c " 18FFA${c}A0#" "$OUT/cyl6_wear.log")
    wc6="$wc6 $_n"
    [ "$_n" -ge 69 ] || few=$((few + 1))
done
n6b=$(grep -c ' 18FFA5A0#' "$OUT/cyl6_wear.log")
ok_if cyl6-candump-every-table '[ "$few" -eq 0 ] && [ "$n6b" -ge $((n6a + 69)) ]' \
    "WEAR frames per cylinder recorded by candump:$wc6; cylinder 6 after cansend's request $n6a -> $n6b"
samples=$(( $(val $OUT/play_c6.txt est_samples_ok) + $(val $OUT/play_c6.txt sample_nospeed) ))
ok_if cyl6-samples '[ "$samples" -eq 7200 ] && [ "$(val $OUT/play_c6.txt e2e_error)" -eq 0 ] && [ "$(val $OUT/play_c6.txt e2e_lost)" -eq 0 ] && [ "$(val $OUT/play_c6.txt tx_dropped)" -eq 0 ]' \
    "cylinder 1 accepted+nospeed $samples of 7200; e2e_error $(val $OUT/play_c6.txt e2e_error), e2e_lost $(val $OUT/play_c6.txt e2e_lost), the ECU's tx_dropped $(val $OUT/play_c6.txt tx_dropped)"

# ---- 6. throughput: one sample per degree in classic frames (3150 frames/s at 1050 rpm in real time)
ecu_start tp_play
dump_start "$OUT/tp.log" -r 16777216 -L "$IF,08FF4000:1FFFFFFF,0CF00400:1FFFFFFF"
CD=$DUMP_PID
"$BIN/rw_hil" play --can "$IF" --engine "$ENG" --cycles 40 --schedule full --rate max > "$OUT/tp_play.txt" 2>&1
ecu_stop
dump_stop $CD "$OUT/tp.log" "08FF4000#$MARK"
figure throughput_recorded "candump recorded $(grep -c '08FF4000#' "$OUT/tp.log") pressure frames, dropped $DUMP_DROPPED"
figure throughput_player "$(grep '^play duration_s' "$OUT/tp_play.txt"), ECU accepted $(val $OUT/tp_play.txt pcyl_ok) of $(field $OUT/tp_play.txt 'play sent' pcyl), rx_overflow $(val $OUT/tp_play.txt rx_overflow)"
# canplayer -t: the recorded frames back to back, faster than the bus player can make them
ecu_start tp_canplayer
n=$(grep -c '08FF4000#' "$OUT/tp.log")
t0=$(now_ms)
canplayer -t -I "$OUT/tp.log"
t1=$(now_ms)
# the ECU answers the DIAG request after every frame queued before it: no sleep needed
"$BIN/rw_hil" diag --can "$IF" > "$OUT/diag_tp.txt"
ecu_stop
okf=$(val "$OUT/diag_tp.txt" pcyl_ok)
lost=$(( $(val $OUT/diag_tp.txt rx_overflow) + $(val $OUT/diag_tp.txt e2e_lost) + $(val $OUT/diag_tp.txt e2e_wrong_seq) ))
dt=$((t1 - t0)); [ "$dt" -gt 0 ] || dt=1
figure throughput_canplayer "$n pressure frames in $dt ms = $((n * 1000 / dt)) frames/s offered; ECU accepted $okf, counted lost $lost (rx_overflow + e2e_lost + e2e_wrong_seq)"
emit "$OUT/diag_tp.txt" diag_tp.txt
ok_if throughput-no-silent-loss '[ "$n" -gt 0 ] && [ $((okf + lost)) -ge "$n" ]' "accepted $okf + counted lost $lost >= $n offered"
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
# the 604 frames fit the ECU's socket queue (4 MiB) however slowly it runs; the DIAG request is
# answered after all of them
"$BIN/rw_hil" diag --can "$IF" > "$OUT/diag_faults.txt"
alive=$(timeout 20 candump -n 2 "$IF,10FF23A0:1FFFFFFF" | wc -l)
ecu_stop
cat "$OUT/diag_faults.txt"
D="$OUT/diag_faults.txt"
ok_if fault-bad-crc '[ "$(val $D e2e_error)" -eq 100 ]' "e2e_error=$(val $D e2e_error) of 100"
ok_if fault-wrong-dlc '[ "$(val $D dlc_error)" -eq 100 ]' "dlc_error=$(val $D dlc_error) of 100"
ok_if fault-foreign-sa '[ "$(val $D foreign_sa)" -eq 100 ]' "foreign_sa=$(val $D foreign_sa) of 100"
ok_if fault-bad-field '[ "$(val $D field_error)" -eq 50 ]' "field_error=$(val $D field_error) of 50"
ok_if fault-repeated-counter '[ "$(val $D e2e_repeated)" -ge 49 ]' "e2e_repeated=$(val $D e2e_repeated) of 50 (the first syncs)"
ok_if fault-counter-jump '[ "$(val $D e2e_wrong_seq)" -ge 49 ]' "e2e_wrong_seq=$(val $D e2e_wrong_seq) of 50"
ok_if fault-sample-na '[ "$(val $D sample_na)" -eq 100 ]' "sample_na=$(val $D sample_na) of 100"
ok_if fault-error-frames '[ "$(val $D err_frames)" -eq 4 ] && [ "$(val $D bus_off)" -ge 1 ] && [ "$(val $D rx_overflow)" -ge 1 ] && [ "$(val $D bus_warning)" -ge 1 ]' \
    "err_frames=$(val $D err_frames) bus_off=$(val $D bus_off) rx_overflow=$(val $D rx_overflow) bus_warning=$(val $D bus_warning)"
ok_if fault-nothing-reached-estimator '[ "$(val $D est_samples_ok)" -eq 0 ] && [ "$(val $D est_rej_range)" -eq 0 ]' \
    "est_samples_ok=$(val $D est_samples_ok) est_rej_range=$(val $D est_rej_range)"
ok_if fault-ecu-still-answers '[ "$alive" -eq 2 ]' "$alive STATUS frames after the faults"
figure faults_injected "crc 100 dlc 100 foreign 100 badfield 50 repeat 50 jump 50 na 50 errframes 4"
figure faults_counted "$(tr '\n' ' ' < "$D")"

# ---- 8. cangen floods the input identifiers while the engine runs; then the pressure stops.  The
# engine is played paced by the ECU, whose input timeouts are 10 s ($LOSSLESS): how many cycles are
# estimated does not depend on how fast the guest runs.  Stale pressure and speed are waited for (the
# 10 s timeouts after the last frame), not slept for.
ecu_start_bench flood $LOSSLESS
"$BIN/rw_hil" play --can "$IF" --engine "$ENG" --cycles 30 --rate ecu > "$OUT/flood_play.txt" 2>&1 &
PL=$!
wait_until 60 'has_socket $PL' || warn "flood: the player opened no socket within 60 s"
cangen "$IF" -g 0 -p 10 -e -I 08FF4000 -L 8 -D r -n 5000
cangen "$IF" -g 0 -p 10 -e -I 08FF4000 -L r -D r -n 2000
cangen "$IF" -g 0 -p 10 -e -I 0CF004AA -L 8 -D r -n 2000    # EEC1 from a foreign node
wait $PL
t0=$(now_ms)
# stale now: a STATUS frame with neither STATUS_PcylFresh nor STATUS_SpeedFresh (bits 16, 17) set (a
# stale counter may have counted a pause of the player under load: the counters are no proof of now)
stale_now() {
    _st=$(timeout 20 candump -L -n 1 "$IF,10FF23A0:1FFFFFFF" | sed 's/.*#//')
    [ -n "$_st" ] && [ $((0x$(echo "$_st" | cut -c5-6) & 3)) -eq 0 ]
}
wait_until 60 stale_now || warn "flood: pressure and speed still fresh 60 s after the play"
figure flood_stale_after_ms "$(($(now_ms) - t0)) (input timeouts 10000 ms)"
"$BIN/rw_hil" diag --can "$IF" > "$OUT/diag_flood.txt"
alive=$(timeout 20 candump -n 2 "$IF,10FF23A0:1FFFFFFF" | wc -l)
kill -0 "$ECU_PID" 2>/dev/null && running=1 || running=0
ecu_stop
cat "$OUT/diag_flood.txt"
F="$OUT/diag_flood.txt"
ok_if flood-ecu-survives '[ "$running" -eq 1 ] && [ "$alive" -eq 2 ]' "running=$running, $alive STATUS frames after the flood"
# every flood frame is counted as some fault, or as lost in the socket queue (rx_overflow), or passed E2E
# by chance (CRC-8: 1/256, then the counter window: 3/15)
sum=$(( $(val $F e2e_error) + $(val $F e2e_repeated) + $(val $F e2e_wrong_seq) + $(val $F field_error) + $(val $F dlc_error) + $(val $F foreign_sa) + $(val $F rx_overflow) ))
ok_if flood-counted '[ "$sum" -ge 8900 ] && [ "$(val $F e2e_error)" -ge 1000 ] && [ "$(val $F dlc_error)" -ge 100 ] && [ "$(val $F foreign_sa)" -ge 100 ]' \
    "9000 flood frames: e2e_error=$(val $F e2e_error) wrong_seq=$(val $F e2e_wrong_seq) dlc_error=$(val $F dlc_error) foreign_sa=$(val $F foreign_sa) rx_overflow=$(val $F rx_overflow), sum $sum"
ok_if flood-engine-still-estimated '[ "$(val $F est_cycles)" -ge 20 ]' "est_cycles=$(val $F est_cycles) of 29"
ok_if flood-stale-pressure '[ "$(val $F pcyl_stale)" -ge 1 ] && [ "$(val $F speed_stale)" -ge 1 ]' \
    "pcyl_stale=$(val $F pcyl_stale) speed_stale=$(val $F speed_stale)"
grep -q '^state [0-9]* faults 0x[0-9a-f]*[13579bdf]$' "$OUT/flood.ecu" && stale_dm1=1 || stale_dm1=0
ok_if flood-dm1-stale-active '[ "$stale_dm1" -eq 1 ]' "$(grep '^state' "$OUT/flood.ecu")"
figure flood_counted "$(tr '\n' ' ' < "$F")"

# ---- 9. wear record and authenticated service
[ -f "$BIN/svc_tests.sh" ] && . "$BIN/svc_tests.sh"

# ---- 10. J1939 address claim (J1939-81, PGN 60928): two monitors of the same preferred address, then
# the kernel's J1939 stack (can-j1939) driven by can-utils' j1939acd as the contender the project did
# not write.  NAMEs: A identity 1, B identity 2, both arbitrary-address capable (NAME bit 63: the
# default), so A's is the lower (the winner); a NAME without bit 63 is lower than either.
candump -L "$IF,18EE0000:03FF0000" > "$OUT/claims.log" 2>&1 &
CLAIMS=$!
ecu_start ac_a --identity 1
"$BIN/ringwear-ecu" --can "$IF" --quiet --cylinders 1 --identity 2 > "$OUT/ac_b.ecu" 2>&1 &
B_PID=$!
timeout 20 candump -n 1 "$IF,10FF23A1:1FFFFFFF" > /dev/null 2>&1 && b_moved=1 || b_moved=0
timeout 20 candump -n 2 "$IF,10FF23A0:1FFFFFFF" > /dev/null 2>&1 && a_kept=1 || a_kept=0
ok_if claim-two-monitors '[ "$b_moved" -eq 1 ] && [ "$a_kept" -eq 1 ]' \
    "the second monitor (higher NAME) moved to 0xA1 (STATUS 10FF23A1: $b_moved), the first kept 0xA0 ($a_kept)"
kill -TERM "$B_PID" 2>/dev/null; wait "$B_PID" 2>/dev/null
# j1939acd claims 0xA0 (only that address) with the lowest NAME: the monitor must give it up and move on
# (0xA1 is taken by the stopped monitor's claim as far as it knows: 0xA2), and send nothing from 0xA0
j1939acd -r 160 0000000000000001 "$IF" > "$OUT/acd1.log" 2>&1 &
ACD1=$!
timeout 20 candump -n 1 "$IF,10FF23A2:1FFFFFFF" > /dev/null 2>&1 && a_moved=1 || a_moved=0
sleep 1
timeout 2 candump -L "$IF,10FF23A0:1FFFFFFF" > "$OUT/after_acd1.log" 2>&1
n_old=$(wc -l < "$OUT/after_acd1.log")
ok_if claim-j1939acd-wins '[ "$a_moved" -eq 1 ] && [ "$n_old" -eq 0 ]' \
    "j1939acd (NAME 1) took 0xA0: the monitor moved to 0xA2 ($a_moved), $n_old STATUS from 0xA0 after"
# j1939acd with a higher NAME and the monitor's new address first in its range: it asks for the
# claims on the bus first (a request for PGN 60928), the monitor answers with its claim of 0xA2, and
# the kernel's claimer takes the next address of its range (170); should it claim 0xA2 anyway, the
# monitor must have defended each such claim
j1939acd -r 162,170 FFFFFFFFFFFFFFF0 "$IF" > "$OUT/acd2.log" 2>&1 &
ACD2=$!
sleep 2
timeout 20 candump -n 2 "$IF,10FF23A2:1FFFFFFF" > /dev/null 2>&1 && a_kept2=1 || a_kept2=0
kill "$ACD1" "$ACD2" 2>/dev/null; wait "$ACD1" "$ACD2" 2>/dev/null
ecu_stop
kill "$CLAIMS" 2>/dev/null; wait "$CLAIMS" 2>/dev/null
# the claims as can-utils logged them: identifier 18EEFF<sa>, the NAME little-endian
acd2_170=$(grep -ci '18EEFFAA#F0FFFFFFFFFFFFFF' "$OUT/claims.log")
acd2_162=$(grep -ci '18EEFFA2#F0FFFFFFFFFFFFFF' "$OUT/claims.log")
a_defend=$(grep -ci '18EEFFA2#01000000' "$OUT/claims.log")
ok_if claim-kept-against-higher-name '[ "$a_kept2" -eq 1 ] && [ "$acd2_170" -ge 1 ] && [ "$a_defend" -ge $((2 + acd2_162)) ]' \
    "the monitor kept 0xA2 ($a_kept2) and claimed it $a_defend times (its move, then answers); j1939acd (higher NAME) claimed 0xA2 $acd2_162 times and took 170 ($acd2_170 claims)"
# the contention of the two monitors as logged: B's claim of 0xA0, A's claim again (the defence), B's of 0xA1
b_a0=$(grep -ci '18EEFFA0#0200000000FF00C0' "$OUT/claims.log")
a_a0=$(grep -ci '18EEFFA0#0100000000FF00C0' "$OUT/claims.log")
b_a1=$(grep -ci '18EEFFA1#0200000000FF00C0' "$OUT/claims.log")
ok_if claim-defence-logged '[ "$b_a0" -ge 1 ] && [ "$a_a0" -ge 2 ] && [ "$b_a1" -ge 1 ] && [ "$(grep -i -n "18EEFFA0#02" "$OUT/claims.log" | head -1 | cut -d: -f1)" -lt "$(grep -i -n "18EEFFA1#02" "$OUT/claims.log" | head -1 | cut -d: -f1)" ]' \
    "candump: B claimed 0xA0 $b_a0, A 0xA0 $a_a0 (first and defence), B 0xA1 $b_a1 (after)"
figure claims_log "$(tr '\n' ' ' < "$OUT/claims.log" | head -c 1500)"

echo "RW_HIL_RESULT pass=$pass fail=$fail"
