#!/usr/bin/env bash
# make lint: static checks.  Usage: lint.sh BUILD FW_SRC... -- HOST_SRC...
#  1. firmware side (model/, firmware/, firmware-side hal/): freestanding
#     headers only, no heap, no stdio, no VLAs (compile with -Wvla), no
#     recursion (clang-tidy misc-no-recursion; make arm also checks the
#     call graph);
#  2. cppcheck and clang-tidy clean on all C sources.
# Prints one line per finding and exits non-zero when there is any.
set -uo pipefail
build=$1; shift
fw=(); host=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do fw+=("$1"); shift; done
[ $# -gt 0 ] && shift
host=("$@")
fail=0
root=$(cd "$(dirname "$0")/../.." && pwd)
# include paths from the Makefile (every header folder; the firmware side without host_sim/, hal/posix/)
read -r -a inc_fw <<<"${LINT_INC_FW:-$(make -s --no-print-directory BUILD="$build" print-inc-fw)}"
read -r -a inc_host <<<"${LINT_INC_HOST:-$(make -s --no-print-directory BUILD="$build" print-inc-host)}"

fw_all=("${fw[@]}" $(ls model/*/*.h firmware/*/*.h hal/*.h hal/sim/*.h hal/arm/*.h 2>/dev/null))

# 1a. only freestanding headers (C99 4p6: float, iso646, limits, stdarg, stdbool, stddef, stdint)
if grep -nE '^\s*#\s*include\s*<' "${fw_all[@]}" | grep -vE '<(float|iso646|limits|stdarg|stdbool|stddef|stdint)\.h>'; then
    echo "lint: firmware side includes a hosted header (above)"; fail=1
fi
# 1b. no heap, no stdio, no libm calls (comments stripped first)
for f in "${fw_all[@]}"; do
    if sed -e 's://.*$::' "$f" | perl -0pe 's:/\*.*?\*/::gs' |
        grep -nE '\b(malloc|calloc|realloc|free|alloca|printf|fprintf|sprintf|snprintf|puts|fputs|fopen|exit|abort|setjmp|longjmp)\s*\(' ; then
        echo "lint: $f uses a heap/stdio/libc function (above)"; fail=1
    fi
done
# 1c. compiles with the strict firmware flags incl. -Wvla (syntax only, host compiler)
for f in "${fw[@]}"; do
    case "$f" in firmware/arm/*|hal/arm/*) continue;; esac
    gcc -std=c99 -pedantic -Wall -Wextra -Werror -Wvla -Wconversion -Wdouble-promotion -Wshadow -Wundef \
        -ffreestanding -fno-math-errno -fsyntax-only "${inc_fw[@]}" "$f" || { echo "lint: $f fails the firmware flags"; fail=1; }
done

# 2a. cppcheck (one process, $jobs threads)
jobs_n=${LINT_JOBS:-$(nproc 2>/dev/null || echo 2)}
if ! cppcheck --quiet --std=c99 --enable=warning,style,performance,portability --error-exitcode=1 \
        --inline-suppr --suppress=missingIncludeSystem --suppress=unusedFunction \
        --suppress=variableScope --suppress=constParameter --suppress=constParameterPointer \
        -j "$jobs_n" -D__GNUC__ "${inc_host[@]}" "${fw[@]}" "${host[@]}" 2>&1; then
    echo "lint: cppcheck found problems (above)"; fail=1
fi

# 2b. clang-tidy (firmware side with the freestanding flags, host side hosted), one file per
# process, $jobs_n at a time; each file's findings are printed in the order of the arguments
tdir=$(mktemp -d)
trap 'rm -rf "$tdir"' EXIT
tidy() { # tidy INDEX FILE -- FLAGS...
    local idx=$1 f=$2 out
    shift 2
    if ! out=$(clang-tidy --quiet --config-file="$root/.clang-tidy" "$f" "$@" 2>&1); then
        { echo "$out" | grep -v -e '^[0-9]* warnings* generated'; echo "lint: clang-tidy: $f"; } >"$tdir/$idx.out"
    fi
}
n=0
for f in "${fw[@]}" "${host[@]}"; do
    if [ $n -lt ${#fw[@]} ]; then
        case "$f" in firmware/arm/*|hal/arm/*) flags=(--target=arm-none-eabi -mcpu=cortex-m4 -mfloat-abi=hard -mfpu=fpv4-sp-d16 -mthumb);; *) flags=();; esac
        tidy "$n" "$f" -- -std=c99 -ffreestanding -fno-math-errno "${flags[@]}" "${inc_fw[@]}" &
    else
        tidy "$n" "$f" -- -std=c99 -D_POSIX_C_SOURCE=200809L "${inc_host[@]}" &
    fi
    n=$((n + 1))
    while [ "$(jobs -rp | wc -l)" -ge "$jobs_n" ]; do wait -n; done
done
wait
for ((i = 0; i < n; ++i)); do
    if [ -f "$tdir/$i.out" ]; then cat "$tdir/$i.out"; fail=1; fi
done

if [ $fail -eq 0 ]; then
    echo "lint: clean (${#fw[@]} firmware-side and ${#host[@]} host files)"
fi
exit $fail
