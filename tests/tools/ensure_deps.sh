#!/usr/bin/env bash
# Install the Debian packages the build and tests need, when missing.
# Idempotent: does nothing (and needs no network) when all are present.
#   ensure_deps.sh demo   what make demo / make plots run: the compiler, gnuplot, python3
#   ensure_deps.sh [all]  everything make test needs
set -euo pipefail
profile=${1:-all}
need=()
have() { command -v "$1" >/dev/null 2>&1; }
have cc || need+=(gcc)
have make || need+=(make)
have gnuplot || need+=(gnuplot-nox)
have python3 || need+=(python3)
if [ "$profile" = all ]; then
    have arm-none-eabi-gcc || need+=(gcc-arm-none-eabi)
    [ -d /usr/lib/arm-none-eabi/newlib ] || need+=(libnewlib-arm-none-eabi)
    have qemu-system-arm || need+=(qemu-system-arm)
    have cppcheck || need+=(cppcheck)
    have clang-tidy || need+=(clang-tidy)
    have valgrind || need+=(valgrind)
    # CAN: libFuzzer (clang), the QEMU x86_64 guest of make hil and what goes into it
    have clang || need+=(clang)
    have qemu-system-x86_64 || need+=(qemu-system-x86)
    have candump || need+=(can-utils)
    { [ -x /bin/busybox ] && ! ldd /bin/busybox >/dev/null 2>&1; } || need+=(busybox-static)
    have cpio || need+=(cpio)
    have ip || need+=(iproute2)
    # the DBC's independent parser (npm's candied, tests/sh/test_dbc.sh)
    have node || need+=(nodejs)
    have npm || need+=(npm)
fi
if [ ${#need[@]} -eq 0 ]; then
    exit 0
fi
echo "ensure_deps: installing ${need[*]}" >&2
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq >&2
$SUDO apt-get install -y -qq --no-install-recommends "${need[@]}" >&2
