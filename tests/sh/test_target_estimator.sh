#!/usr/bin/env bash
# The estimator on the emulated Cortex-M4F against its host build: the same
# firmware sources over the recorded study trace (tests/target/est_run.c,
# build/gen/rw_trace_study.h), 12 cycles from power-on.
#  - the target run under `qemu-system-arm -M netduinoplus2 -icount shift=5`
#    is deterministic: two runs print identical results and SysTick counts;
#  - the target's per-ring outputs of the last cycle (minimum film, asperity
#    load, friction per step) and its wear table and ring totals agree with
#    the host build to 1e-4 relative (float32 rounding and FMA contraction
#    may differ; values below 1e-4 of their column's largest are compared
#    against that scale);
#  - the instruction count per step is reported (the budget is checked and
#    written by tests/tools/bench.sh).
# Usage: BUILD=build bash tests/sh/test_target_estimator.sh
set -u
BUILD=${BUILD:-build}
QEMU=${QEMU_ARM:-qemu-system-arm}
. tests/sh/lib.sh
lib_tmp
if ! make --no-print-directory BUILD="$BUILD" est-run > "$T/build.log" 2>&1; then
    tail -20 "$T/build.log"
    bad "make est-run"
    summary
    exit 1
fi
# the calibration image flashed into its own section (linker/: sector 11, 0x080E0000) apart from the
# code, as `ringsim calgen --out` writes one (build/gen/rw_cal_study.cal: the build's)
run_target() {
    timeout 600 "$QEMU" -M netduinoplus2 -icount shift=5 -nographic -monitor none -serial null \
        -semihosting-config enable=on,target=native -kernel "$BUILD/arm/est_run.elf" \
        -device loader,file="${2:-$BUILD/gen/rw_cal_study.cal}",addr=0x080E0000 > "$1" 2>&1
}
# a foreign file in the calibration section, or a corrupt image: refused at start
printf 'not a calibration' > "$T/bogus.cal"
run_target "$T/nocal.txt" "$T/bogus.cal"; rc=$?
[ $rc -ne 0 ] && grep -q '^C calibration refused: not a calibration image' "$T/nocal.txt" && ! grep -q '^done' "$T/nocal.txt" &&
    ok "target: no calibration in its section -> refused at start (exit $rc)" || bad "target: bogus calibration (rc $rc)" "$(head -3 "$T/nocal.txt")"
python3 -c "
import sys; b = bytearray(open(sys.argv[1], 'rb').read()); b[70000] ^= 1; open(sys.argv[2], 'wb').write(b)" \
    "$BUILD/gen/rw_cal_study.cal" "$T/flip.cal"
run_target "$T/flip.txt" "$T/flip.cal"; rc=$?
[ $rc -ne 0 ] && grep -q '^C calibration refused: CRC-32 mismatch' "$T/flip.txt" &&
    ok "target: a flipped calibration byte -> CRC refusal (exit $rc)" || bad "target: flipped calibration (rc $rc)" "$(head -3 "$T/flip.txt")"
# (accepted at all: the host generator's layout hash is the target build's, rw_cal_layout)
run_target "$T/t1.txt" && grep -q '^done' "$T/t1.txt" && ok "target run completes" || bad "target run"
run_target "$T/t2.txt"
# two completed runs (two failed runs would compare equal too)
grep -q '^done' "$T/t1.txt" && grep -q '^done' "$T/t2.txt" && cmp -s "$T/t1.txt" "$T/t2.txt" &&
    ok "target run deterministic (results and SysTick counts identical)" || bad "two target runs differ or did not complete"
"$BUILD/tests/est_run_host" > "$T/h.txt" && grep -q '^done' "$T/h.txt" && ok "host run completes" || bad "host run"
if python3 - "$T/t1.txt" "$T/h.txt" <<'PY'
import struct, sys
def load(p):
    rec = {}
    for line in open(p):
        f = line.split()
        if not f:
            continue
        if f[0] == "R":
            rec[("R", int(f[1]), int(f[2]))] = [struct.unpack(">f", bytes.fromhex(x))[0] for x in f[3:6]]
        elif f[0] in ("W", "T"):
            rec[(f[0], int(f[1]))] = [float(int(f[2], 16) << 32 | int(f[3], 16))]
        elif f[0] == "S":
            print("   target: %.6f instructions per SysTick tick; insn/step max %s (step %s), mean %s" % (int(f[1]) / 1e6, f[2], f[4], f[3]))
    return rec
t, h = load(sys.argv[1]), load(sys.argv[2])
assert set(t) == set(h) and len(t) == 720 * 5 + 200 + 5, (len(t), len(h))
scale = {}
for k, v in h.items():
    for i, x in enumerate(v):
        key = (k[0], k[1] if k[0] == "R" else 0, i)
        scale[key] = max(scale.get(key, 0.0), abs(x))
worst, at = 0.0, None
identical = 0
for k in h:
    for i, (a, b) in enumerate(zip(t[k], h[k])):
        s = scale[(k[0], k[1] if k[0] == "R" else 0, i)]
        d = abs(a - b) / max(abs(b), 1e-4 * s, 1e-300)
        identical += (a == b)
        if d > worst:
            worst, at = d, (k, i, a, b)
n = sum(len(v) for v in h.values())
print("   host vs target: %d of %d values bit-identical, worst relative difference %.3e %s" % (identical, n, worst, at if at else ""))
sys.exit(0 if worst <= 1e-4 else 1)
PY
then ok "host and target agree to 1e-4"; else bad "host and target differ by more than 1e-4"; fi
summary
exit $?
