# Shared helpers of the shell tests (tests/sh/test_*.sh, tests/hil/*.sh).
# Source it from the repository root:   . tests/sh/lib.sh
#
#   ok NAME                  count a passed case, print "ok   NAME"
#   bad NAME [DETAIL]        count a failed case, print "FAIL NAME" (and DETAIL indented)
#   check NAME CMD...        run CMD; ok when it exits 0, bad (with its last output lines) otherwise
#   expect NAME RC PATTERN CMD...
#                            CMD exits RC and writes exactly one stderr line matching PATTERN
#   require_exe NAME PATH    bad + summary + exit 1 when PATH is not an executable (nothing to test)
#   lib_tmp                  a private temporary folder in $T, removed on exit
#   summary                  print "N passed, M failed" and return non-zero when any failed
#
# Every case is counted once; a script ends with `summary; exit $?` so that the
# runner (tests/run_all.sh) reads its closing line.  POSIX sh and bash both work
# (the HIL guest has busybox sh only).
pass=0
fail=0
T=${T:-}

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
    else
        ok "$_name"
    fi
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
