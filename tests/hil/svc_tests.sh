#!/bin/sh
# HIL tests of the wear record and the authenticated service, sourced by
# tests/hil/guest_tests.sh (uses its IF, BIN, OUT, ecu_start/ecu_stop, dump_start/dump_stop and the
# ok / ok_if of tests/sh/lib.sh).  The sleeps wait out the ECU's own timers (failure delay, lockout):
# each is at least the time the ECU must let pass, so a slow guest only makes them longer than needed.
# The ECU keeps its record in a file (--nvm) and holds the key (--key-file); the tester is
# `rw_hil service` (host_sim/bus/rs_service.c) and cansend from can-utils the independent replayer.
# Checks: the right key writes; a wrong key, a replayed response (cansend, and against a fresh
# challenge) and a burst of guesses all fail, the burst locks the service out (across an ECU
# restart too) and the table read back over CAN is unchanged throughout; after the lockout the
# right key clears it and the event log shows the clear, over CAN and after a restart; a kill -9
# right after an operation loses nothing; a truncated NVM file boots to an empty table with DM1
# SPN 520196, and the reset stays reported (DM1 SPN 520198) over a restart until a service ack.
# Every record is started explicitly (--nvm-init on the first start).
SK="$OUT/svc.key"
SB="$OUT/svc_bad.key"
NVM="$OUT/svc.nvm"
printf '000102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1f\n' > "$SK"
printf '000102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1e\n' > "$SB"
chmod 600 "$SK" "$SB"   # the tools refuse a key file others may write
rm -f "$NVM"
# failure delay 300 ms (doubling), lockout 5 s, no challenge gap: short enough for a test
SVC="--nvm $NVM --key-file $SK --svc-times 300,5000,0"
svc() { "$BIN/rw_hil" service --can "$IF" "$@"; }
sval() { # sval FILE NAME: `service counter NAME V`
    awk -v n="$2" '$1 == "service" && $2 == "counter" && $3 == n {v = $4} END {print (v == "" ? -1 : v)}' "$1"
}
tsum() { awk '$1 == "service" && $2 == "table" {print $6 ":" $8}' "$1"; }   # nonzero:sum_pm
# tcover NEW OLD: every liner / ring entry of NEW at least OLD's (`service liner|ring I V` lines)
tcover() {
    awk 'NR == FNR { if ($1 == "service" && ($2 == "liner" || $2 == "ring")) a[$2 " " $3] = $4; next }
         $1 == "service" && ($2 == "liner" || $2 == "ring") { b[$2 " " $3] = $4 }
         END { n = 0; for (k in a) { n++; if (!(k in b) || b[k] + 0 < a[k] + 0) exit 1 } exit (n > 0 ? 0 : 1) }' "$2" "$1"
}
sres() { awk '$1 == "service" && $2 == "result" {v = $3} END {print (v == "" ? "none" : v)}' "$1"; }
sread() { svc read > "$OUT/$1.txt" 2>&1; }

dump_start "$OUT/svc_out.log" -r 16777216 -L "$IF,000000A0:000000FF"   # the ECU's frames, for the DBC check
SCD=$DUMP_PID
ecu_start svc1 $SVC --nvm-init
svc --key-file "$SK" write liner 5 1234 --save "$OUT/svc_write.frames" > "$OUT/svc_w1.txt" 2>&1; rc1=$?
svc --key-file "$SK" write ring 2 777 > "$OUT/svc_w2.txt" 2>&1; rc2=$?
sread svc_r0
ok_if svc-right-key-writes '[ $rc1 -eq 0 ] && [ $rc2 -eq 0 ] && [ "$(tsum $OUT/svc_r0.txt)" = "2:2011" ]' \
    "write liner 5 = 1234 pm: $(sres $OUT/svc_w1.txt), ring 2 = 777 pm: $(sres $OUT/svc_w2.txt); table read back nonzero:sum $(tsum $OUT/svc_r0.txt)"
T0=$(tsum "$OUT/svc_r0.txt")

# 1. a wrong key
svc --key-file "$SB" clear > "$OUT/svc_bad.txt" 2>&1; rc=$?
sread svc_r1
ok_if svc-wrong-key-fails '[ $rc -eq 1 ] && [ "$(sres $OUT/svc_bad.txt)" = bad_mac ] && [ "$(tsum $OUT/svc_r1.txt)" = "$T0" ]' \
    "clear with a wrong key: $(sres $OUT/svc_bad.txt), table $(tsum $OUT/svc_r1.txt)"

# 2. a replayed response: the recorded frames of the write, by cansend with no challenge, then
#    against a fresh challenge for the same write
sleep 0.5
sed -n '2,4p' "$OUT/svc_write.frames" | while read -r fr; do cansend "$IF" "$fr"; done
sread svc_r2   # the read request is handled after the replayed frames
ok_if svc-replay-cansend-fails '[ "$(sval $OUT/svc_r2.txt no_challenge)" -eq 1 ] && [ "$(sval $OUT/svc_r2.txt auth_fail)" -eq 2 ] && [ "$(tsum $OUT/svc_r2.txt)" = "$T0" ]' \
    "no_challenge $(sval $OUT/svc_r2.txt no_challenge), auth_fail $(sval $OUT/svc_r2.txt auth_fail), table $(tsum $OUT/svc_r2.txt)"
sleep 0.8
svc replay "$OUT/svc_write.frames" --challenge > "$OUT/svc_replay.txt" 2>&1; rc=$?
sread svc_r3
ok_if svc-replay-fresh-challenge-fails '[ $rc -eq 1 ] && [ "$(sres $OUT/svc_replay.txt)" = bad_mac ] && [ "$(tsum $OUT/svc_r3.txt)" = "$T0" ]' \
    "old response to a new challenge: $(sres $OUT/svc_replay.txt), table $(tsum $OUT/svc_r3.txt)"

# 3. a burst of guesses: lockout; even the right key is refused; an ECU restart keeps it
sleep 1.5
svc guess 20 > "$OUT/svc_guess.txt" 2>&1; rc=$?
svc --key-file "$SK" clear > "$OUT/svc_locked.txt" 2>&1; rcl=$?
sread svc_r4
G=$(cat "$OUT/svc_guess.txt")
ok_if svc-burst-locks-out '[ $rc -eq 1 ] && grep -q " ok 0 " "$OUT/svc_guess.txt" && grep -q "status .* locked 1" "$OUT/svc_r4.txt" && [ "$(sval $OUT/svc_r4.txt lockouts)" -eq 1 ]' \
    "$G; lockouts $(sval $OUT/svc_r4.txt lockouts)"
ok_if svc-right-key-refused-while-locked '[ $rcl -eq 1 ] && [ "$(sres $OUT/svc_locked.txt)" = locked ] && [ "$(tsum $OUT/svc_r4.txt)" = "$T0" ]' \
    "right key during the lockout: $(sres $OUT/svc_locked.txt), table $(tsum $OUT/svc_r4.txt)"
ecu_stop
ecu_start svc2 $SVC
svc --key-file "$SK" clear > "$OUT/svc_locked2.txt" 2>&1
sread svc_r5
ok_if svc-lockout-survives-restart '[ "$(sres $OUT/svc_locked2.txt)" = locked ] && [ "$(tsum $OUT/svc_r5.txt)" = "$T0" ] && [ "$(sval $OUT/svc_r5.txt boots)" -eq 2 ]' \
    "after a restart: $(sres $OUT/svc_locked2.txt), table $(tsum $OUT/svc_r5.txt) (persisted), boots $(sval $OUT/svc_r5.txt boots)"

# 4. the lockout ends; the right key clears; the log shows it (over CAN, and after a restart)
sleep 5.5
svc --key-file "$SK" clear > "$OUT/svc_clear.txt" 2>&1; rc=$?
sread svc_r6
ok_if svc-right-key-clears '[ $rc -eq 0 ] && [ "$(sres $OUT/svc_clear.txt)" = ok ] && [ "$(tsum $OUT/svc_r6.txt)" = "0:0" ]' \
    "clear after the lockout: $(sres $OUT/svc_clear.txt), table $(tsum $OUT/svc_r6.txt)"
# events: init, the two writes, the lockout, the clear (newest first)
ok_if svc-log-shows-clear 'grep -q "^service event age 0 seq 5 kind service what clear .* entries 5 unacked 5$" "$OUT/svc_r6.txt" && grep -q "^service event age 1 seq 4 kind fault what lockout .* boot 1 " "$OUT/svc_r6.txt"' \
    "$(grep '^service event age [01] ' "$OUT/svc_r6.txt" | tr '\n' ';')"
ecu_stop
ok_if svc-shutdown-commit 'grep -q "^nvm record_seq" "$OUT/svc2.ecu" && grep -q "commit_errors 0 " "$OUT/svc2.ecu"' \
    "$(grep '^nvm' "$OUT/svc2.ecu")"
ecu_start svc3 $SVC
sread svc_r7
ok_if svc-clear-persisted '[ "$(tsum $OUT/svc_r7.txt)" = "0:0" ] && grep -q "^service event age 0 seq 5 kind service what clear .* boot 2 " "$OUT/svc_r7.txt" && grep -q "^service event age 3 seq 2 kind service what write/liner index 5 value 1234 boot 1 " "$OUT/svc_r7.txt" && grep -q "^service event age 4 seq 1 kind init " "$OUT/svc_r7.txt"' \
    "after a restart: table $(tsum $OUT/svc_r7.txt), $(grep -c '^service event age' "$OUT/svc_r7.txt") events"

# 5. power cut (kill -9) right after a write: the write was committed before its RESULT
svc --key-file "$SK" write liner 9 4242 > "$OUT/svc_w3.txt" 2>&1
kill -KILL "$ECU_PID" 2>/dev/null; wait "$ECU_PID" 2>/dev/null; ECU_PID=
ecu_start svc4 $SVC
sread svc_r8
ecu_stop
ok_if svc-kill9-keeps-write '[ "$(sres $OUT/svc_w3.txt)" = ok ] && grep -q "^service liner 9 4242$" "$OUT/svc_r8.txt" && [ "$(tsum $OUT/svc_r8.txt)" = "1:4242" ]' \
    "write then kill -9: $(sres $OUT/svc_w3.txt), after restart table $(tsum $OUT/svc_r8.txt)"

# 6. a truncated NVM file: empty table, NVM fault in STATUS and DM1 (SPN 520196 = 0x7F004, FMI 12),
#    and the reset in the event log (DM1 SPN 520198 = 0x7F006, FMI 31): still reported after a
#    restart, until the service acknowledges it
truncate -s 100 "$NVM"
ecu_start svc5 $SVC
timeout 30 candump -n 9 "$IF,18FECAA0:1FFFFFFF" > "$OUT/svc_dm1.txt" 2>&1   # DM1 every 1 s, faults rotate
sread svc_r9
ecu_stop
ok_if svc-truncated-nvm-fault 'grep -q "status .* nvm_fault 1" "$OUT/svc_r9.txt" && [ "$(tsum $OUT/svc_r9.txt)" = "0:0" ] && grep -qi "04 F0 EC" "$OUT/svc_dm1.txt"' \
    "$(grep '^service status' "$OUT/svc_r9.txt"); DM1 520196 seen $(grep -ci '04 F0 EC' "$OUT/svc_dm1.txt") of $(grep -c . "$OUT/svc_dm1.txt") DM1 frames"
ecu_start svc6 $SVC
timeout 30 candump -n 3 "$IF,18FECAA0:1FFFFFFF" > "$OUT/svc_dm1b.txt" 2>&1
sread svc_r10
svc --key-file "$SK" ack > "$OUT/svc_ack.txt" 2>&1; rca=$?
sread svc_r11
ecu_stop
ecu_start svc7 $SVC
sread svc_r12
ecu_stop
ok_if svc-reset-reported-until-ack 'grep -q "^service event age 0 seq 1 kind reset what corrupt .* boot 1 .* unacked 1$" "$OUT/svc_r10.txt" && grep -q "events_unacked 1" "$OUT/svc_r10.txt" && grep -qi "06 F0 FF" "$OUT/svc_dm1b.txt" && [ $rca -eq 0 ] && grep -q "events_unacked 0" "$OUT/svc_r11.txt" && grep -q "events_unacked 0" "$OUT/svc_r12.txt" && grep -q "^service event age 0 seq 2 kind service what ack .* value 1 boot 2 " "$OUT/svc_r12.txt"' \
    "after the restart: $(grep '^service event age 0' "$OUT/svc_r10.txt"); DM1 520198 $(grep -ci '06 F0 FF' "$OUT/svc_dm1b.txt") of $(grep -c . "$OUT/svc_dm1b.txt"); ack: $(sres $OUT/svc_ack.txt); after ack + restart: $(grep '^service status' "$OUT/svc_r12.txt")"
# 7. the estimator's wear goes into the record: the engine played for 20 cycles (the first 4 after
#    power-on earn no wear: START, SETTLE, docs/ESTIMATOR.md "Plausibility"; the deposit into the
#    table trails the verdicts by up to ~28 cycles), a shutdown
#    (SIGTERM: the deferred wear deposited, then the commit), a restart: the table read back holds
#    at least what was read before the shutdown in every bin (plus the deposits the table had not
#    caught up with: nothing lost), and 10 more cycles (4 of them settling again) add to it
EN="$OUT/svc_est.nvm"
rm -f "$EN"
ecu_start est1 --nvm "$EN" --nvm-init --key-file "$SK" $LOSSLESS
# the play is faster than real time (--rate ecu): the product's ECU takes it only in bench mode,
# which an authenticated service operation switches on (RAM only: each power-up needs it again)
svc --key-file "$SK" bench 600 > "$OUT/svc_bench1.txt" 2>&1; rcb1=$?
"$BIN/rw_hil" play --can "$IF" --engine "$ENG" --cycles 20 --rate ecu --schedule full > "$OUT/est_p1.txt" 2>&1
sread est_r1
ecu_stop
ecu_start est2 --nvm "$EN" --key-file "$SK" $LOSSLESS
svc --key-file "$SK" bench 600 > "$OUT/svc_bench2.txt" 2>&1; rcb2=$?
sread est_r2
"$BIN/rw_hil" play --can "$IF" --engine "$ENG" --cycles 10 --rate ecu --schedule full > "$OUT/est_p2.txt" 2>&1
sread est_r3
ecu_stop
n1=$(tsum "$OUT/est_r1.txt" | cut -d: -f1); s1=$(tsum "$OUT/est_r1.txt" | cut -d: -f2); s3=$(tsum "$OUT/est_r3.txt" | cut -d: -f2)
s2=$(tsum "$OUT/est_r2.txt" | cut -d: -f2)
ok_if svc-bench-mode-by-service '[ $rcb1 -eq 0 ] && [ $rcb2 -eq 0 ] && [ "$(val $OUT/est_p1.txt sample_bench)" -gt 1000 ] && [ "$(val $OUT/est_p1.txt sample_time)" -eq 0 ] && [ "$(val $OUT/est_p1.txt est_cycles)" -eq 19 ]' \
    "bench 600: $(sres $OUT/svc_bench1.txt), $(sres $OUT/svc_bench2.txt); play --rate ecu: est_cycles $(val $OUT/est_p1.txt est_cycles), sample_bench $(val $OUT/est_p1.txt sample_bench), sample_time $(val $OUT/est_p1.txt sample_time)"
ok_if svc-estimator-wear-persists '[ "${n1:-0}" -gt 10 ] && tcover "$OUT/est_r2.txt" "$OUT/est_r1.txt" && [ "${s2:-0}" -gt "${s1:-0}" ] && [ "${s3:-0}" -gt "${s2:-0}" ]' \
    "after 20 cycles nonzero:sum $(tsum $OUT/est_r1.txt) pm, after a restart $(tsum $OUT/est_r2.txt), after 10 more cycles $(tsum $OUT/est_r3.txt)"

dump_stop $SCD "$OUT/svc_out.log" "1FFFFFA0#$MARK"
emit "$OUT/svc_out.log" svc_out.log
figure svc_counters_end "$(grep '^service counter' "$OUT/svc_r8.txt" | awk '{printf "%s %s ", $3, $4}')"
