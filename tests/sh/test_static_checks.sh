#!/usr/bin/env bash
# The static checks can fail: feed make lint's checker and the stack
# analysis code that breaks each rule and expect each to be caught.
set -u
BUILD=${BUILD:-build}
. tests/sh/lib.sh
lib_tmp
tmp=$T
mkdir -p "$tmp/model"
cat > "$tmp/model/heap.c" <<'C'
#include <stddef.h>
void *rw_bad_alloc(size_t n);
void *rw_bad_alloc(size_t n) { return malloc(n); }
C
cat > "$tmp/model/stdio.c" <<'C'
#include <stdio.h>
int rw_bad_print(void);
int rw_bad_print(void) { return 0; }
C
cat > "$tmp/model/vla.c" <<'C'
int rw_bad_vla(int n);
int rw_bad_vla(int n) { int a[n]; a[0] = n; return a[0]; }
C
cat > "$tmp/model/recur.c" <<'C'
int rw_bad_fact(int n);
int rw_bad_fact(int n) { return n <= 1 ? 1 : n * rw_bad_fact(n - 1); }
C
check_fails lint-catches-heap "heap/stdio/libc function" bash tests/tools/lint.sh "$BUILD" "$tmp/model/heap.c" --
check_fails lint-catches-hosted-header "hosted header" bash tests/tools/lint.sh "$BUILD" "$tmp/model/stdio.c" --
check_fails lint-catches-vla "variable length array" bash tests/tools/lint.sh "$BUILD" "$tmp/model/vla.c" --
check_fails lint-catches-recursion "misc-no-recursion" bash tests/tools/lint.sh "$BUILD" "$tmp/model/recur.c" --
arm-none-eabi-gcc -mcpu=cortex-m4 -mthumb -O0 -fstack-usage -fcallgraph-info=su -c "$tmp/model/recur.c" -o "$tmp/recur.o" 2>/dev/null
check_fails stack-report-catches-recursion "call cycle" python3 tests/tools/stack_report.py --root rw_bad_fact "$tmp/recur.ci"
cat > "$tmp/indirect.c" <<'C'
int rw_bad_ind(int (*f)(void));
int rw_bad_ind(int (*f)(void)) { return f() + 1; }
C
arm-none-eabi-gcc -mcpu=cortex-m4 -mthumb -O2 -fstack-usage -fcallgraph-info=su -c "$tmp/indirect.c" -o "$tmp/indirect.o" 2>/dev/null
check_fails stack-report-catches-indirect-call "indirect call" python3 tests/tools/stack_report.py --root rw_bad_ind "$tmp/indirect.ci"
summary
exit $?
