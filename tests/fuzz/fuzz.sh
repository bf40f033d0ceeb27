#!/usr/bin/env bash
# make fuzz: build the libFuzzer harness and run it for FUZZ_SECONDS
# (default 20) from the committed corpus (tests/fuzz/corpus; new inputs go
# to $BUILD/fuzz/corpus, never into the source tree).  A crash leaves the
# reproducer in $BUILD/fuzz/.  Last line: N passed, M failed.
set -uo pipefail
BUILD=${BUILD:-build}
SECS=${FUZZ_SECONDS:-20}
F="$BUILD/fuzz"
mkdir -p "$F/corpus"
CLANG=${CLANG:-clang}
# the whole firmware side (rw_app pulls in the estimator, the service and the record store)
read -r -a fw_src <<<"${FUZZ_SRC:?fuzz.sh is run by make fuzz}"
read -r -a inc <<<"${FUZZ_INC:?fuzz.sh is run by make fuzz}"
src=(tests/fuzz/fuzz_proto.c "${fw_src[@]}")
if ! "$CLANG" -std=c99 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
        "${inc[@]}" "${src[@]}" -o "$F/fuzz_proto" 2>"$F/build.log"; then
    cat "$F/build.log"; echo "0 passed, 1 failed"; exit 1
fi
"$F/fuzz_proto" -max_total_time="$SECS" -max_len=1024 -timeout=5 -rss_limit_mb=1024 \
    -artifact_prefix="$F/" -print_final_stats=1 "$F/corpus" tests/fuzz/corpus 2>&1 | tail -n 25
rc=${PIPESTATUS[0]}
if [ "$rc" -eq 0 ]; then echo "1 passed, 0 failed"; else echo "fuzz_proto failed (exit $rc); reproducer in $F/"; echo "0 passed, 1 failed"; fi
exit "$rc"
