#!/usr/bin/env bash
# make hil: hardware-in-the-loop tests of the ringwear ECU on a SocketCAN
# vcan bus.  Uses the host's vcan when the kernel has it; otherwise boots a
# QEMU x86_64 guest: Debian's stock kernel (linux-image-amd64, fetched with
# apt-get download) with its can, can-raw, can-dev and vcan modules, and a
# busybox-static initramfs holding the test binaries and can-utils with
# their shared libraries.  The guest runs tests/hil/guest_tests.sh and
# reports on the serial console; the host then decodes the ECU's frames
# with ringwear.dbc (tests/hil/dbc_check.py).  The guest scripts use the
# helpers of tests/sh/lib.sh, copied beside them.  The guest's figures (times,
# rates, drops) are printed as `note:` lines, never asserted.  Last line:
# N passed, M failed.
#   BUILD=build bash tests/hil/hil.sh        (make hil)
set -uo pipefail
BUILD=${BUILD:-build}
H="$BUILD/hil"
mkdir -p "$H"
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root" || exit 1
BOOT_TIMEOUT=${RW_HIL_TIMEOUT:-900}
. tests/sh/lib.sh

# stop: count a failure that ends the run before any test ran
stop() {
    bad "$1" "${2:-}"
    summary
    exit 1
}

make --no-print-directory BUILD="$BUILD" "$BUILD/ringwear-ecu" "$H/ringwear-ecu-bench" "$H/rw_hil" >"$H/build.log" 2>&1 || {
    tail -20 "$H/build.log"; stop "hil build"; }
mkdir -p "$H/bin"
cp "$BUILD/ringwear-ecu" "$H/ringwear-ecu-bench" "$H/rw_hil" host_sim/engines/study_5ring.ini tests/hil/svc_tests.sh tests/sh/lib.sh "$H/bin/"

tally() { # tally FILE: count its ok / FAIL lines as cases
    local p f
    p=$(grep -c '^ok ' "$1"); f=$(grep -c '^FAIL ' "$1")
    pass=$((pass + p)); fail=$((fail + f))
}

split_console() { # extract RW_HIL_FILE blocks of $1 into directory $2
    awk -v dir="$2" '/^RW_HIL_FILE_BEGIN /{f = dir "/" $2; printf "" > f; next}
                     /^RW_HIL_FILE_END/{close(f); f = ""; next}
                     f != "" {print >> f}' "$1"
}

if ip link add dev rwhil0 type vcan 2>/dev/null; then
    # ---------------------------------------------------------------- host vcan
    note "host kernel has vcan: testing on rwhil0 directly"
    ip link set rwhil0 mtu 72 && ip link set rwhil0 up
    PATH="$PATH" sh tests/hil/guest_tests.sh rwhil0 "$H/bin" "$H/run" >"$H/console.log" 2>&1
    ip link del rwhil0
    mode=host
else
    # ---------------------------------------------------------------- QEMU guest
    mode=guest
    note "host kernel has no vcan: booting a QEMU x86_64 guest"
    K="$H/kernel"
    mkdir -p "$K"
    pkg=$(apt-cache depends linux-image-amd64 2>/dev/null | awk '/Depends: linux-image-[0-9]/{print $2; exit}')
    if [ -z "$pkg" ]; then
        apt-get update -qq >/dev/null 2>&1
        pkg=$(apt-cache depends linux-image-amd64 2>/dev/null | awk '/Depends: linux-image-[0-9]/{print $2; exit}')
    fi
    if [ -z "$pkg" ]; then stop "guest kernel" "no linux-image-amd64 package known to apt"; fi
    if [ ! -f "$K/$pkg/done" ]; then
        rm -rf "$K/$pkg" && mkdir -p "$K/$pkg"
        (cd "$K/$pkg" && apt-get download "$pkg" >download.log 2>&1) || {
            cat "$K/$pkg/download.log"; stop "guest kernel" "apt-get download $pkg failed"; }
        dpkg-deb -x "$K/$pkg"/*.deb "$K/$pkg/x" && rm -f "$K/$pkg"/*.deb && touch "$K/$pkg/done"
    fi
    X="$K/$pkg/x"
    vmlinuz=$(ls "$X"/boot/vmlinuz-* | head -n 1)
    R="$H/initramfs"
    rm -rf "$R" && mkdir -p "$R"/{bin,sbin,lib,lib64,proc,sys,dev,tmp,mod,hil,etc}
    # modules and their dependencies (depends= in each .ko's modinfo), loaded deepest first
    order=()
    add_mod() {
        local name=$1 f dep
        for m in "${order[@]}"; do [ "$m" = "$name" ] && return; done
        f=$(find "$X/lib/modules" -name "$name.ko*" -o -name "${name//-/_}.ko*" | head -n 1)
        [ -n "$f" ] || { note "module $name not found in $pkg"; return 1; }
        case "$f" in
            *.ko.xz) xz -dc "$f" >"$R/mod/$name.ko" ;;
            *.ko.zst) zstd -qdc "$f" >"$R/mod/$name.ko" ;;
            *.ko.gz) gzip -dc "$f" >"$R/mod/$name.ko" ;;
            *) cp "$f" "$R/mod/$name.ko" ;;
        esac
        for dep in $(grep -a -o 'depends=[^[:cntrl:]]*' "$R/mod/$name.ko" | head -n 1 | sed 's/^depends=//; s/,/ /g'); do
            add_mod "$dep" || return 1
        done
        order+=("$name")
    }
    for m in can can-raw can-dev vcan can-j1939; do add_mod "$m" || stop "guest modules" "module $m"; done
    # binaries with their shared libraries
    add_bin() {
        local src=$1 lib
        cp "$src" "$R/bin/"
        for lib in $(ldd "$src" 2>/dev/null | grep -o '/[^ ]*'); do
            [ -e "$R$lib" ] || { mkdir -p "$R$(dirname "$lib")"; cp -L "$lib" "$R$lib"; }
        done
    }
    add_bin /bin/busybox
    for a in $("$R/bin/busybox" --list); do [ -e "$R/bin/$a" ] || ln -s busybox "$R/bin/$a"; done
    for b in candump cangen cansend canplayer j1939acd; do add_bin "$(command -v $b)"; done
    rm -f "$R/bin/ip" && add_bin "$(command -v ip)"   # iproute2: busybox's ip cannot create vcan links
    cp "$H/bin/"* "$R/hil/" && cp tests/hil/guest_tests.sh "$R/hil/"   # lib.sh is in $H/bin
    for l in "$R/hil/ringwear-ecu" "$R/hil/ringwear-ecu-bench" "$R/hil/rw_hil"; do
        for lib in $(ldd "$l" 2>/dev/null | grep -o '/[^ ]*'); do
            [ -e "$R$lib" ] || { mkdir -p "$R$(dirname "$lib")"; cp -L "$lib" "$R$lib"; }
        done
    done
    {
        echo '#!/bin/sh'
        echo 'export PATH=/bin:/sbin'
        echo 'mount -t proc proc /proc; mount -t sysfs sys /sys; mount -t devtmpfs dev /dev; mount -t tmpfs tmp /tmp'
        for m in "${order[@]}"; do echo "insmod /mod/$m.ko || echo 'RW_HIL_ERROR insmod $m'"; done
        echo 'ip link add dev vcan0 type vcan && ip link set vcan0 mtu 72 && ip link set vcan0 up || echo RW_HIL_ERROR vcan'
        echo 'echo "RW_HIL_BOOTED uptime $(cat /proc/uptime)"'
        echo 'sh /hil/guest_tests.sh vcan0 /hil /tmp/hil 2>&1'
        echo 'echo "RW_HIL_DONE uptime $(cat /proc/uptime)"'
        echo 'poweroff -f'
    } >"$R/init"
    chmod +x "$R/init"
    if command -v cpio >/dev/null; then
        (cd "$R" && find . | cpio -o -H newc --quiet | gzip -1) >"$H/initrd.gz"
    else
        (cd "$R" && find . | busybox cpio -o -H newc 2>/dev/null | gzip -1) >"$H/initrd.gz"
    fi
    # TCG by default: on this workplace's machines /dev/kvm exists but a KVM guest hangs before
    # its init runs (no console output in 10 min), while TCG boots in ~3 s.  RW_HIL_ACCEL=kvm
    # opts in where KVM works.
    accel=${RW_HIL_ACCEL:-tcg}
    note "kernel $(basename "$vmlinuz"), modules: ${order[*]}, initramfs $(du -k "$H/initrd.gz" | cut -f1) KiB, accel $accel"
    # boot ACCEL: run the guest to its end; qemu's status, or 125 when a KVM guest (RW_HIL_ACCEL=kvm)
    # printed nothing within 120 s (a /dev/kvm that cannot run it, as on some nested hosts)
    boot() {
        : >"$H/console.log"
        timeout "$BOOT_TIMEOUT" qemu-system-x86_64 -accel "$1" -m 1024 -smp 2 -cpu max -display none -no-reboot \
            -monitor none -serial "file:$H/console.log" -kernel "$vmlinuz" -initrd "$H/initrd.gz" \
            -append "console=ttyS0 quiet loglevel=3 panic=-1" >"$H/qemu.log" 2>&1 &
        local qpid=$!
        if [ "$1" = kvm ] && ! wait_until 120 'grep -q "^RW_HIL_BOOTED" "$H/console.log" || ! kill -0 $qpid 2>/dev/null'; then
            kill "$qpid" 2>/dev/null
            wait "$qpid" 2>/dev/null
            return 125
        fi
        wait "$qpid"
    }
    t0=$(date +%s.%N)
    boot "$accel"
    rc=$?
    if [ $rc -eq 125 ]; then
        note "the KVM guest printed nothing in 120 s: booting it again under TCG"
        accel=tcg
        t0=$(date +%s.%N)
        boot tcg
        rc=$?
    fi
    t1=$(date +%s.%N)
    tr -d '\r' <"$H/console.log" >"$H/console.txt" && mv "$H/console.txt" "$H/console.log"
    [ $rc -eq 0 ] || note "qemu exit status $rc (124 = timeout after ${BOOT_TIMEOUT}s)"
    booted=$(grep -m1 '^RW_HIL_BOOTED' "$H/console.log" | awk '{print $3}')
    note "guest ($accel): booted to tests at ${booted:-?} s guest uptime; qemu ran $(awk -v a="$t0" -v b="$t1" 'BEGIN{printf "%.1f", b - a}') s wall in total"
    echo "RW_HIL_FIGURE guest_boot_s ${booted:-?}" >>"$H/console.log"
    if grep '^RW_HIL_ERROR' "$H/console.log"; then bad "guest setup" "$(grep '^RW_HIL_ERROR' "$H/console.log" | tr '\n' ' ')"; fi
fi

grep -E '^(ok |FAIL |RW_HIL_WARN|play )' "$H/console.log"
sed -n 's/^RW_HIL_FIGURE /note: /p' "$H/console.log"
g_pass=$(grep -c '^ok ' "$H/console.log")
g_fail=$(grep -c '^FAIL ' "$H/console.log")
tally "$H/console.log"
# the guest's own count must be what came through the console (no line lost or garbled on the way)
result=$(grep '^RW_HIL_RESULT' "$H/console.log" | tail -n 1)
if [ -z "$result" ]; then
    bad "guest finished" "no RW_HIL_RESULT line: the tests did not finish"
elif [ "$result" != "RW_HIL_RESULT pass=$g_pass fail=$g_fail" ]; then
    bad "guest count" "guest says '$result', the console shows $g_pass ok and $g_fail FAIL lines"
fi

# the ECU's frames, recorded by candump in the guest, decoded with the DBC on the host
rm -rf "$H/out" && mkdir -p "$H/out"
if [ "$mode" = host ]; then cp "$H/run/ecu_out.log" "$H/run/diag1.txt" "$H/run/svc_out.log" "$H/run/play_full.txt" "$H/out/" 2>/dev/null; else split_console "$H/console.log" "$H/out"; fi
# the ECU's per-ring outputs over vcan (1 sample/deg, 12 cycles) against the reference solver on the
# same synthetic engine (the reference's default physics, face deformation included, as the ECU's
# calibration), within the estimator's tolerance for the cycle minimum film (5 %, plus the frame's
# 0.01 um resolution)
if [ -s "$H/out/play_full.txt" ] && "${BUILD:-build}/ringsim" compare --engine host_sim/engines/study_5ring.ini --quiet \
        >"$H/compare.json" 2>"$H/compare.err"; then
    python3 - "$H/out/play_full.txt" "$H/compare.json" >"$H/ref_check.log" 2>&1 <<'PYEOF'
import json, sys
ecu = {}
for line in open(sys.argv[1]):
    w = line.split()
    if len(w) >= 4 and w[0] == "play" and w[1] == "ring":
        ecu[int(w[2])] = float(w[4])
d = json.load(open(sys.argv[2]))
for r in d["rings"]:
    n = r["ring"]; ref = r["h_min_m"]["ref"]; est = r["h_min_m"]["est"]
    if n not in ecu:
        print("FAIL ecu-vs-reference-ring%d: no RING frame" % n); continue
    err = abs(ecu[n] - ref) / abs(ref)
    tol = 0.05 + 1e-8 / abs(ref)
    print("%s ecu-vs-reference-ring%d: h_min ECU %.3e m, host estimator %.3e m, reference %.3e m, error %.2f %% (tolerance %.2f %%)"
          % ("ok  " if err <= tol else "FAIL", n, ecu[n], est, ref, 100 * err, 100 * tol))
PYEOF
    cat "$H/ref_check.log"
    tally "$H/ref_check.log"
else
    bad "ecu-vs-reference" "no full-schedule play output or ringsim compare failed: $(head -c 300 "$H/compare.err" 2>/dev/null)"
fi
if [ -s "$H/out/ecu_out.log" ]; then
    python3 tests/hil/dbc_check.py ringwear.dbc "$H/out/ecu_out.log" --diag "$H/out/diag1.txt" \
        --expect-rpm 1050 --expect-peak-pa 13.3e6 >"$H/dbc_check.log" 2>&1
    cat "$H/dbc_check.log"
    tally "$H/dbc_check.log"
else
    bad "dbc-check" "no ECU output log came back"
fi
# the service frames (tests/hil/svc_tests.sh) decoded with the DBC too
if [ -s "$H/out/svc_out.log" ]; then
    python3 tests/hil/dbc_check.py ringwear.dbc "$H/out/svc_out.log" >"$H/dbc_check_svc.log" 2>&1
    sed 's/^\(ok\|FAIL\) */&svc-/' "$H/dbc_check_svc.log"
    tally "$H/dbc_check_svc.log"
else
    bad "dbc-check-svc" "no service output log came back"
fi
summary
exit $?
