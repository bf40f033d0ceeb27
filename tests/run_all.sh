#!/usr/bin/env bash
# make test: every test the project has.  Installs missing Debian packages
# first (tests/tools/ensure_deps.sh), builds, runs each suite, and ends with
# the wall time of the run and one line
#     N passed, M failed
# summed over the executed test cases of all suites (a suite's own
# `N passed, M failed` line counts its cases; a check without one counts as
# one case).  The package install and the builds are prerequisites, not
# tests: a failure of one is reported and counted as one failure, a success
# is not counted; the suites that need a failed build are skipped.  The host
# test programs run are exactly those the Makefile defines
# (`make print-host-tests`), never a leftover of an older build.
# Logs: $BUILD/test-logs/.
set -u
BUILD=${BUILD:-build}
export BUILD
LOGS=$BUILD/test-logs
mkdir -p "$LOGS"
rm -f "$LOGS"/*.log "$LOGS"/*.rc   # no suite may read a log of an earlier run
t_start=$SECONDS
total_pass=0
total_fail=0
failed_names=()

# prereq NAME CMD...: run and log a prerequisite; counted only when it fails; returns its status
prereq() {
    local name=$1; shift
    local log="$LOGS/$name.log"
    local t0=$SECONDS
    "$@" >"$log" 2>&1
    local rc=$?
    if [ "$rc" -ne 0 ]; then
        total_fail=$((total_fail + 1))
        failed_names+=("$name")
        printf 'FAIL %-28s prerequisite, exit %d (%ds) - last lines of %s:\n' "$name" "$rc" $((SECONDS - t0)) "$log"
        tail -n 25 "$log" | sed 's/^/    /'
    else
        printf 'ok   %-28s prerequisite, not counted (%ds)\n' "$name" $((SECONDS - t0))
    fi
    return "$rc"
}

# skip NAME WHY: a suite that cannot run (its prerequisite failed, already counted)
skip() {
    printf 'skip %-28s %s\n' "$1" "$2"
}

# run NAME CMD...: run, log, and add the counts
run() {
    local name=$1; shift
    local log="$LOGS/$name.log"
    local t0=$SECONDS
    "$@" >"$log" 2>&1
    tally "$name" "$log" $? $((SECONDS - t0)) ""
}

# run_bg NAME CMD...: start a suite in the background (it waits on emulated hardware most of
# the time); collect NAME adds its counts when it is done
run_bg() {
    local name=$1; shift
    local log="$LOGS/$name.log"
    ( t0=$SECONDS; "$@" >"$log" 2>&1; echo "$? $((SECONDS - t0))" >"$LOGS/$name.rc" ) &
    bg_pids+=("$!")
}
collect() {
    local name=$1 rc secs
    wait "${bg_pids[@]}" 2>/dev/null
    read -r rc secs <"$LOGS/$name.rc" || { rc=1; secs=0; }
    tally "$name" "$LOGS/$name.log" "$rc" "$secs" ", in the background"
}
bg_pids=()

# tally NAME LOG RC SECONDS NOTE: the counts of one finished suite
tally() {
    local name=$1 log=$2 rc=$3 secs=$4 how=$5
    local line p f
    line=$(grep -E '^([A-Za-z_-]+: )?[0-9]+ passed, [0-9]+ failed' "$log" | tail -n 1)
    if [ -n "$line" ]; then
        p=$(echo "$line" | sed -E 's/^([A-Za-z_-]+: )?([0-9]+) passed, ([0-9]+) failed.*/\2/')
        f=$(echo "$line" | sed -E 's/^([A-Za-z_-]+: )?([0-9]+) passed, ([0-9]+) failed.*/\3/')
        if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then f=1; fi       # crashed after its summary
        if [ "$p" -eq 0 ] && [ "$f" -eq 0 ]; then f=1; fi        # ran no case: proves nothing
    elif [ "$rc" -eq 0 ]; then
        p=1; f=0
    else
        p=0; f=1
    fi
    total_pass=$((total_pass + p))
    total_fail=$((total_fail + f))
    if [ "$f" -ne 0 ]; then
        failed_names+=("$name")
        printf 'FAIL %-28s %4d passed, %d failed (%ds%s) - last lines of %s:\n' "$name" "$p" "$f" "$secs" "$how" "$log"
        tail -n 25 "$log" | sed 's/^/    /'
    else
        printf 'ok   %-28s %4d passed (%ds%s)\n' "$name" "$p" "$secs" "$how"
    fi
    return 0
}

prereq deps bash tests/tools/ensure_deps.sh
hil_started=0
if prereq host-build make --no-print-directory -j2 BUILD="$BUILD" all &&
    host_tests=$(make -s --no-print-directory BUILD="$BUILD" print-host-tests) && [ -n "$host_tests" ]; then
    # the HIL guest (QEMU, TCG) beside the other suites: its checks are robust to a loaded host
    run_bg hil make --no-print-directory BUILD="$BUILD" hil
    hil_started=1
    run unit-host "$BUILD/tests/unit_host"
    for t in $host_tests; do
        run "host-$(basename "$t")" "$t"
    done
else
    skip "unit-host, host-test_*" "the host build failed"
fi
rm -f "$BUILD/arm/ringwear.elf"   # relink so the memory report is printed into the log
if prereq arm-build make --no-print-directory BUILD="$BUILD" arm; then
    run arm-memory-report bash -c "grep -q 'Memory region' '$LOGS/arm-build.log' && grep -qE '^ *FLASH:' '$LOGS/arm-build.log' && grep -qE '^ *RAM:' '$LOGS/arm-build.log'"
    run arm-no-undefined-symbols bash -c "out=\$(arm-none-eabi-nm -u '$BUILD/arm/ringwear.elf') && [ -z \"\$out\" ] || { echo \"undefined: \$out\"; exit 1; }"
    run arm-budgets bash tests/tools/check_budgets.sh "$BUILD"
else
    skip "arm-memory-report, arm-no-undefined-symbols, arm-budgets" "the ARM build failed"
fi
run target-test make --no-print-directory BUILD="$BUILD" target-test
# the same suites on both: the host's passed = the target's passed + its multi-cylinder tests that the
# target's one-cylinder build does not hold (RW_RUN_CYL), none failed
run target-counts-match-host bash tests/tools/counts_match.sh "$LOGS/unit-host.log" "$LOGS/target-test.log"
run lint make --no-print-directory BUILD="$BUILD" lint
run fuzz make --no-print-directory BUILD="$BUILD" fuzz
for t in tests/sh/test_*.sh; do
    [ -f "$t" ] || continue
    run "sh-$(basename "$t" .sh)" bash "$t"
done
if [ "$hil_started" -eq 1 ]; then
    collect hil
else
    skip hil "the host build failed"
fi

if [ ${#failed_names[@]} -ne 0 ]; then
    echo "failed suites: ${failed_names[*]}"
fi
wall=$((SECONDS - t_start))
printf 'wall time %dm%02ds\n' $((wall / 60)) $((wall % 60))
echo "$total_pass passed, $total_fail failed"
[ "$total_fail" -eq 0 ]
