#!/usr/bin/env bash
# Deterministic cost of the estimator on the emulated Cortex-M4F -> $BUILD/bench/target.json:
#  insn_per_step_max / insn_per_step_mean: instructions per rw_est_push_sample (all five rings,
#    gas network, wear) over 12 cycles of the recorded study trace at 1050 rpm, one sample per
#    crank degree, under `qemu-system-arm -M netduinoplus2 -icount shift=5` (SysTick before and
#    after each step, 5.376 ticks per instruction: exact counts; the image measures its
#    instructions per tick on a loop of known length);
#  ram_bytes / flash_bytes: the ECU image build/arm/ringwear.elf (estimator code and tables,
#    wear table, buffers, stack reserve) as linked against linker/stm32f405_ringwear.ld;
#  cal_section_bytes: the calibration image in its own flash section (sector 11), not in flash_bytes;
#  stack_bytes_worst: deepest call chain from -fstack-usage / -fcallgraph-info (stack_report.py).
#  insn_per_cycle_per_cylinder_*: one cylinder's estimator per engine cycle at one sample per degree
#    and on the default bus schedule (build/arm/est_run_window.elf), and how many cylinders that lets
#    one core carry (docs/PROTOCOL.md "Cylinders");
# Budget: 25 % of a 168 MHz core at 1050 rpm, 360 samples per revolution, one instruction per
# cycle assumed: 168e6 * 0.25 / (1050 / 60 * 360) = 6667 instructions per sample.
set -euo pipefail
BUILD=${1:-build}
QEMU=${QEMU_ARM:-qemu-system-arm}
mkdir -p "$BUILD/bench"
out=$(timeout 600 "$QEMU" -M netduinoplus2 -icount shift=5 -nographic -monitor none -serial null \
      -semihosting-config enable=on,target=native -kernel "$BUILD/arm/est_run.elf" \
      -device loader,file="$BUILD/gen/rw_cal_study.cal",addr=0x080E0000 2>&1 | grep -E '^[SY] ')
set -- $(echo "$out" | grep '^S ')
ipt=$2; imax=$3; imean=$4; istep=$5; iwarm=$7
set -- $(echo "$out" | grep '^Y ')
ycyc=$2; yn=$3
# one cylinder on the default bus schedule's samples (176 a cycle): the cost a cylinder adds to an
# ECU that estimates several (build/arm/est_run_window.elf)
wout=$(timeout 900 "$QEMU" -M netduinoplus2 -icount shift=5 -nographic -monitor none -serial null \
      -semihosting-config enable=on,target=native -kernel "$BUILD/arm/est_run_window.elf" \
      -device loader,file="$BUILD/gen/rw_cal_study.cal",addr=0x080E0000 2>&1 | grep -E '^[SY] ')
set -- $(echo "$wout" | grep '^S ')
wmax=$3; wmean=$4; wwarm=$7
set -- $(echo "$wout" | grep '^Y ')
wcyc=$2; wn=$3
read -r text data bss < <(arm-none-eabi-size "$BUILD/arm/ringwear.elf" | awk 'NR==2 {print $1, $2, $3}')
stack=$(sed -n 's/^worst-case stack from [^:]*: \([0-9]*\) bytes.*/\1/p' "$BUILD/arm/ringwear.stack")
reserve=$(awk '$1==".stack" {print $2}' "$BUILD/arm/ringwear.size")
cal=$(stat -c %s "$BUILD/gen/rw_cal_study.cal")
python3 - "$BUILD/bench/target.json" "$ipt" "$imax" "$imean" "$istep" "$text" "$data" "$bss" "$stack" "$reserve" "$iwarm" "$cal" \
    "$ycyc" "$yn" "$wmax" "$wmean" "$wwarm" "$wcyc" "$wn" <<'PY'
import json, sys
p, ipt, imax, imean, istep, text, data, bss, stack, reserve, iwarm, cal, ycyc, yn, wmax, wmean, wwarm, wcyc, wn = sys.argv[1:]
budget = 168e6 * 0.25 / (1050 / 60 * 360)
cyc_budget = 168e6 * 0.25 / (1050 / 60 / 2)  # instructions per engine cycle in the 25 % budget
core = 168e6 / (1050 / 60 / 2)                # the whole core per engine cycle
d = {
    "insn_per_step_max": int(imax),
    "insn_per_step_mean": int(imean),
    "insn_per_step_max_at_step": int(istep),
    "insn_per_step_max_after_first_cycle": int(iwarm),
    "insn_per_systick_tick": int(ipt) / 1e6,
    "insn_budget_per_step": round(budget),
    "insn_budget_assumption": "168 MHz, 25 % of the core, 1050 rpm, 1 sample/deg, 1 instruction per cycle",
    "max_within_budget": int(imax) <= budget,
    "mean_within_budget": int(imean) <= budget,
    "flash_bytes": int(text) + int(data),
    "ram_bytes": int(data) + int(bss),
    "ram_bytes_static_without_stack_reserve": int(data) + int(bss) - int(reserve),
    "stack_reserve_bytes": int(reserve),
    "stack_bytes_worst": int(stack),
    "flash_budget_bytes": 128 * 1024,
    "cal_section_bytes": int(cal),
    "cal_section_budget_bytes": 128 * 1024,
    "cal_section": "flash sector 11 at 0x080E0000, the calibration image (ringsim calgen), flashed apart from the code",
    "ram_budget_bytes": 32 * 1024,
    # every cylinder (issue 17): one cylinder's estimator per engine cycle (each cylinder has its own;
    # the ECU's frame handling, rw_app, is not in this image: issue 19)
    "insn_per_cycle_per_cylinder_1deg": int(ycyc),
    "samples_per_cycle_1deg": int(yn),
    "insn_per_cycle_per_cylinder_window": int(wcyc),
    "samples_per_cycle_window": int(wn),
    "insn_per_step_window_max": int(wmax),
    "insn_per_step_window_mean": int(wmean),
    "insn_per_step_window_max_after_first_cycle": int(wwarm),
    "cylinders_in_budget_1deg": int(cyc_budget // int(ycyc)),
    "cylinders_in_budget_window": int(cyc_budget // int(wcyc)),
    "cylinders_whole_core_1deg": int(core // int(ycyc)),
    "cylinders_whole_core_window": int(core // int(wcyc)),
    "cylinders_assumption": "1050 rpm, 168 MHz, 1 instruction per cycle; the budget is 25 % of the core",
}
json.dump(d, open(p, "w"), indent=1)
print(json.dumps(d, indent=1))
PY
