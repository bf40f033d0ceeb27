# Shared helpers of the shell tests (tests/sh/test_*.sh, tests/hil/*.sh).
# Source it from the repository root:   . tests/sh/lib.sh
#
#   ok NAME                  count a passed case, print "ok   NAME"
#   bad NAME [DETAIL]        count a failed case, print "FAIL NAME" (and DETAIL indented)
#   check NAME CMD...        run CMD; ok when it exits 0, bad (with its last output lines) otherwise
#   check_fails NAME PATTERN CMD...
#                            CMD exits non-zero and its output matches PATTERN (grep -E): a checker
#                            that must catch what it is fed
#   ok_if NAME CONDITION [DETAIL]
#                            eval CONDITION (a shell test on figures gathered before); one line
#                            "ok   NAME: DETAIL", or "FAIL NAME: DETAIL (wanted CONDITION)"
#   expect NAME RC PATTERN CMD...
#                            CMD exits RC and writes exactly one stderr line matching PATTERN; with
#                            EXPECT_ABSENT=PATH set, PATH must not exist afterwards either (a refused
#                            command wrote nothing)
#   require_exe NAME PATH    bad + summary + exit 1 when PATH is not an executable (nothing to test)
#   wait_until SECONDS CONDITION
#                            evaluate CONDITION every 0.05 s until it holds (status 0) or SECONDS
#                            of wall time have passed (status 1, /proc/uptime): a readiness wait
#                            instead of a fixed sleep
#   note TEXT                print "note: TEXT" (a measured figure: reported, never asserted)
#   lib_tmp                  a private temporary folder in $T, removed on exit
#   summary                  print "N passed, M failed" and return non-zero when any failed
#
# Every case is counted once; a script ends with `summary; exit $?` so that the
# runner (tests/run_all.sh) reads its closing line.  POSIX sh and bash both work
# (the HIL guest has busybox sh only).
pass=0
fail=0
T=${T:-}
EXPECT_ABSENT=${EXPECT_ABSENT:-}

ok() {
    pass=$((pass + 1))
    echo "ok   $1"
}

bad() {
    fail=$((fail + 1))
    echo "FAIL $1"
    if [ -n "${2:-}" ]; then echo "     $2"; fi
}

lib_tmp() {
    T=$(mktemp -d)
    # shellcheck disable=SC2064
    trap "rm -rf '$T'" EXIT
}

check() {
    _name=$1
    shift
    [ -n "$T" ] || lib_tmp
    if "$@" >"$T/lib_check.out" 2>&1; then
        ok "$_name"
    else
        bad "$_name" "exit $?: $(tail -n 5 "$T/lib_check.out" | tr '\n' ' ' | head -c 400)"
    fi
}

expect() {
    _name=$1
    _rc=$2
    _pat=$3
    shift 3
    [ -n "$T" ] || lib_tmp
    "$@" >"$T/out" 2>"$T/err"
    _got=$?
    _n=$(wc -l <"$T/err")
    if [ "$_got" -ne "$_rc" ]; then
        bad "$_name" "exit $_got, want $_rc; stderr: $(head -c 300 "$T/err")"
    elif [ "$_n" -ne 1 ]; then
        bad "$_name" "stderr has $_n lines, want 1: $(head -c 300 "$T/err")"
    elif ! grep -qE -- "$_pat" "$T/err"; then
        bad "$_name" "stderr does not match '$_pat': $(cat "$T/err")"
    elif [ -n "$EXPECT_ABSENT" ] && [ -e "$EXPECT_ABSENT" ]; then
        bad "$_name" "$EXPECT_ABSENT was written"
    else
        ok "$_name"
    fi
}

check_fails() {
    _name=$1
    _pat=$2
    shift 2
    [ -n "$T" ] || lib_tmp
    if "$@" >"$T/lib_check.out" 2>&1; then
        bad "$_name" "exit 0, wanted a failure matching '$_pat': $(tail -n 5 "$T/lib_check.out" | tr '\n' ' ' | head -c 400)"
    elif grep -qE -- "$_pat" "$T/lib_check.out"; then
        ok "$_name"
    else
        bad "$_name" "failed without '$_pat': $(tail -n 5 "$T/lib_check.out" | tr '\n' ' ' | head -c 400)"
    fi
}

ok_if() {
    if eval "$2"; then
        ok "$1${3:+: $3}"
    else
        bad "$1${3:+: $3} (wanted $2)"
    fi
}

wait_until() {
    read -r _wu_now _wu_rest < /proc/uptime
    _wu_end=$((${_wu_now%.*} + $1 + 1))
    while ! eval "$2"; do
        read -r _wu_now _wu_rest < /proc/uptime
        [ "${_wu_now%.*}" -lt "$_wu_end" ] || return 1
        sleep 0.05
    done
}

note() {
    echo "note: $*"
}

require_exe() {
    if [ ! -x "$2" ]; then
        bad "$1" "$2 not built"
        summary
        exit 1
    fi
}

summary() {
    echo "$pass passed, $fail failed"
    [ "$fail" -eq 0 ]
}
