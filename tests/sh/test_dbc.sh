#!/usr/bin/env bash
# ringwear.dbc read by an implementation the project did not write: npm's candied (2.2.0,
# installed into $BUILD/npm from the npm registry on first use).  Every message and every signal
# of the file must come through with the factor, offset, range and unit the file states (as read
# by tests/hil/dbc_check.py, the HIL's decoder); numbers in plain decimals (candied, like several
# other tools, drops a signal whose factor, offset or range is in exponent notation: it lost 81 of
# 194 signals, among them every pressure sample, RING_MinFilm, WEAR_Depth and the DIAG counters;
# issue 17).
# Usage: BUILD=build bash tests/sh/test_dbc.sh
set -u
BUILD=${BUILD:-build}
DBC=${DBC:-ringwear.dbc}
. tests/sh/lib.sh
lib_tmp

# 1. no exponent notation in any number of a signal line
n_exp=$(grep -E '^ SG_ ' "$DBC" | grep -cE '[0-9.][eE][-+]?[0-9]')
ok_if "DBC: numbers in plain decimals" '[ "$n_exp" -eq 0 ]' "$n_exp signal lines in exponent notation"

# the file is the template's expansion (host_sim/tools/gen_dbc.py: every per-cylinder message once
# per cylinder); `make dbc` rewrites it
if [ "$DBC" = ringwear.dbc ]; then
    python3 host_sim/tools/gen_dbc.py host_sim/tools/ringwear.dbc.in "$T/gen.dbc" 20
    ok_if "DBC: ringwear.dbc is host_sim/tools/ringwear.dbc.in expanded (make dbc)" 'cmp -s "$T/gen.dbc" ringwear.dbc' \
        "$(diff "$T/gen.dbc" ringwear.dbc | head -3)"
fi

# 2. candied
NPM_DIR="$BUILD/npm"
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
    bad "candied parses the DBC" "node / npm missing (tests/tools/ensure_deps.sh installs nodejs, npm)"
    summary
    exit $?
fi
if [ ! -d "$NPM_DIR/node_modules/candied" ]; then
    mkdir -p "$NPM_DIR"
    if ! npm install --prefix "$NPM_DIR" --no-audit --no-fund --silent candied@2.2.0 >"$T/npm.log" 2>&1; then
        bad "candied installed from the npm registry" "$(tail -3 "$T/npm.log")"
        summary
        exit $?
    fi
fi
NODE_PATH="$NPM_DIR/node_modules" node - "$DBC" >"$T/candied.json" 2>"$T/candied.err" <<'JS'
const fs = require('fs');
const { Dbc } = require('candied');
const data = new Dbc().load(fs.readFileSync(process.argv[2], 'utf8'));
const out = {};
for (const [name, msg] of data.messages) {
    const sigs = {};
    for (const [sn, s] of msg.signals) {
        sigs[sn] = { start: s.startBit, length: s.length, factor: s.factor, offset: s.offset, min: s.min,
                     max: s.max, unit: s.unit, multiplex: s.multiplex, multiplexer: s.multiplexer,
                     values: s.valueTable ? Object.fromEntries(s.valueTable) : {},
                     spn: (s.attributes && s.attributes.get && s.attributes.get('SPN')) ? s.attributes.get('SPN').value : null };
    }
    out[name] = { id: msg.id, dlc: msg.dlc, signals: sigs };
}
console.log(JSON.stringify(out));
JS
if [ -s "$T/candied.json" ]; then
    ok "candied parses the DBC"
else
    bad "candied parses the DBC" "$(head -3 "$T/candied.err")"
fi
if out=$(python3 - "$DBC" "$T/candied.json" <<'PY'
import json, re, sys
dbc, cj = sys.argv[1], json.load(open(sys.argv[2]))
bo = re.compile(r'^BO_ (\d+) (\w+): (\d+) (\w+)')
sg = re.compile(r'^ SG_ (\w+)(?: (M|m\d+))? : (\d+)\|(\d+)@([01])([+-]) \(([^,]+),([^)]+)\) \[([^|]+)\|([^\]]+)\] "([^"]*)"')
want, cur, n_sig = {}, None, 0
for line in open(dbc, encoding="ascii"):
    m = bo.match(line)
    if m:
        cur = m.group(2)
        want[cur] = {"id": int(m.group(1)), "dlc": int(m.group(3)), "signals": {}}
        continue
    m = sg.match(line)
    if m and cur is not None:
        n_sig += 1
        want[cur]["signals"][m.group(1)] = dict(start=int(m.group(3)), length=int(m.group(4)), factor=float(m.group(7)),
                                              offset=float(m.group(8)), min=float(m.group(9)), max=float(m.group(10)),
                                              unit=m.group(11))
errs = []
if set(cj) != set(want):
    errs.append("messages: candied %d, the file %d: %s" % (len(cj), len(want), sorted(set(want) ^ set(cj))))
n_got = 0
for name, w in want.items():
    c = cj.get(name)
    if c is None:
        continue
    # candied 2.2.0 reads a CAN FD length (BO_ ... : 64) by its first digit: the classic lengths only
    if c["dlc"] != w["dlc"] and w["dlc"] <= 8:
        errs.append("%s: dlc %s, want %s" % (name, c["dlc"], w["dlc"]))
    for sn, ws in w["signals"].items():
        cs = c["signals"].get(sn)
        if cs is None:
            errs.append("%s.%s: dropped" % (name, sn))
            continue
        n_got += 1
        for k in ("start", "length", "factor", "offset", "min", "max", "unit"):
            a, b = cs[k], ws[k]
            same = a == b if k in ("start", "length", "unit") else abs(float(a) - b) <= 1e-12 * max(1.0, abs(b))
            if not same:
                errs.append("%s.%s %s: candied %r, the file %r" % (name, sn, k, a, b))
# the not-available raw values of docs/PROTOCOL.md, as the tools see them (VAL_ tables): a value
# table a tool shows instead of 0xFFFF x factor (STATUS_Crank 0xFFFF is not 1310.7 deg)
NCYL = 20  # RW_PROTO_MAX_CYL: every per-cylinder message once per cylinder (docs/PROTOCOL.md "Cylinders")
na = {"STATUS": ["STATUS_Crank"]}
for c in range(1, NCYL + 1):
    na["PCYL_C%d" % c] = ["PCYL_Crank0", "PCYL_P0", "PCYL_P1"]
    na["PCYL_FD_C%d" % c] = ["PCYLFD_Crank0"] + ["PCYLFD_P%d" % k for k in range(30)]
    na["RING_C%d" % c] = ["RING_%s_R%d" % (q, r) for r in range(1, 6) for q in ("MinFilm", "PeakAsperityLoad", "MeanFrictionPower")]
# each cylinder's message on its own identifier: cylinder 1's + (c - 1) x 256 (the PGN's PS byte)
for base, first in (("PCYL", 0x88FF4000), ("PCYL_FD", 0x88FF6000), ("RING", 0x98FF80A0), ("WEAR", 0x98FFA0A0),
                    ("CYCLE", 0x98FFC0A0)):
    for c in range(1, NCYL + 1):
        got = cj.get("%s_C%d" % (base, c), {}).get("id")
        if got is None or (int(got) | 0x80000000) != first + (c - 1) * 256:
            errs.append("%s_C%d: id %r, want 0x%08X" % (base, c, got, first + (c - 1) * 256))
n_na = 0
for msg, names in na.items():
    for sn in names:
        v = cj.get(msg, {}).get("signals", {}).get(sn, {}).get("values", {})
        if "65535" not in v:
            errs.append("%s.%s: no value table entry for 0xFFFF (not available)" % (msg, sn))
        else:
            n_na += 1
# the units tools show: pressures kPa, films and wear depths um (the codec's SI scaled)
for msg, sn, unit in (("PCYL_C1", "PCYL_P0", "kPa"), ("CYCLE_C7", "CYCLE_PeakPressure", "kPa"), ("RING_C20", "RING_MinFilm_R1", "um"),
                      ("WEAR_C3", "WEAR_Depth", "um")):
    got = cj.get(msg, {}).get("signals", {}).get(sn, {}).get("unit")
    if got != unit:
        errs.append("%s.%s unit %r, want %r" % (msg, sn, got, unit))
if abs(cj.get("RING_C1", {}).get("signals", {}).get("RING_MinFilm_R5", {}).get("factor", 0) - 0.01) > 1e-15:
    errs.append("RING_MinFilm_R5: not 0.01 um/bit")
# RING multiplexed by the ring index: the index the multiplexer, each ring's signals on their value
for c in range(1, NCYL + 1):
    rs = cj.get("RING_C%d" % c, {}).get("signals", {})
    if not rs.get("RING_Index", {}).get("multiplexer"):
        errs.append("RING_C%d.RING_Index: not the multiplexer" % c)
    for r in range(1, 6):
        if rs.get("RING_MinFilm_R%d" % r, {}).get("multiplex") != "m%d" % (r - 1):
            errs.append("RING_C%d.RING_MinFilm_R%d: multiplexed on %r, want %d" % (c, r, rs.get("RING_MinFilm_R%d" % r, {}).get("multiplex"), r - 1))
# the J1939 signals carry their SPN (the SPN attribute, BA_ "SPN" SG_): what a J1939 tool names them by
for msg, sn, spn in (("EEC1", "EngineSpeed", 190), ("IC1", "BoostPressure", 102), ("ET1", "EngineCoolantTemp", 110),
                     ("ET1", "EngineOilTemp1", 175), ("STATUS", "STATUS_EngineSpeed", 190)):
    got = cj.get(msg, {}).get("signals", {}).get(sn, {}).get("spn")
    if got is None or int(got) != spn:
        errs.append("%s.%s: SPN attribute %r, want %d" % (msg, sn, got, spn))
if cj.get("DIAG", {}).get("signals", {}).get("DIAG_Cylinder", {}).get("values", {}).get("255") is None:
    errs.append("DIAG_Cylinder: no value table entry for 255 (the ECU's counters)")
# the active-fault count reaches every fault kind of the application
nf = [int(m.group(1)) for m in re.finditer(r"RW_FAULT_N = (\d+)", open("firmware/app/rw_app.h").read())]
af = cj.get("STATUS", {}).get("signals", {}).get("STATUS_ActiveFaults", {})
if not nf or af.get("max") != nf[0]:
    errs.append("STATUS_ActiveFaults max %s, the application has %s fault kinds" % (af.get("max"), nf))
if errs:
    print("; ".join(errs[:8]) + (" ... (%d)" % len(errs) if len(errs) > 8 else ""))
    sys.exit(1)
print("%d messages, %d of %d signals, factor / offset / range / unit as written; 0xFFFF not available on %d; "
      "active faults to %d; SPN attributes of the J1939 signals" % (len(cj), n_got, n_sig, n_na, nf[0]))
PY
); then
    ok "candied: every message and signal of the DBC, as written: $out"
else
    bad "candied: every message and signal of the DBC" "$out"
fi
# 3. a recorded bus log decoded by candied, against what the ECU sent: `ringsim play --can loopback`
# (the ECU firmware in process, 20 cycles in real time, six cylinders fired 120 deg apart on CAN FD,
# their loads spread by 4 %) logs the bus in candump -L and prints the last values it received
# (decoded by the project's codec, rw_proto); candied decodes the log's frames of the monitor and
# its last RING per cylinder and ring index, DIAG per counter and cylinder, CYCLE per cylinder,
# STATUS, every cylinder's whole WEAR table (read back by a request per cylinder) and DM1 must
# agree with them.  (candied 2.2.0 decodes every multiplexed signal of a frame whatever the
# multiplexer's value: the one of the frame's own index is taken.)
RS="$BUILD/ringsim"
if "$RS" play --can loopback --engine host_sim/engines/study_5ring.ini --cycles 20 --cylinders 6 --layout fd --spread 4 \
    --log "$T/bus.log" > "$T/play.txt" 2> "$T/play.err"; then
    ok "play --can loopback: a bus log of 20 cycles of 6 cylinders ($(wc -l < "$T/bus.log") frames)"
else
    bad "play --can loopback" "$(tail -2 "$T/play.err")"
fi
NODE_PATH="$NPM_DIR/node_modules" node - "$DBC" "$T/bus.log" >"$T/decoded.json" 2>"$T/decode.err" <<'JS'
const fs = require('fs');
const { Dbc, Can } = require('candied');
const can = new Can();
can.database = new Dbc().load(fs.readFileSync(process.argv[2], 'utf8'));
const last = {};
let n = 0, unknown = 0;
for (const line of fs.readFileSync(process.argv[3], 'utf8').split('\n')) {
    const m = /^\(\d+\.\d+\) \S+ ([0-9A-F]{8})#([0-9A-F]*)$/i.exec(line.trim());
    if (!m || (parseInt(m[1], 16) & 0xFF) !== 0xA0) continue;
    const bytes = m[2].match(/../g).map(h => parseInt(h, 16));
    const msg = can.decode(can.createFrame((parseInt(m[1], 16) | 0x80000000) >>> 0, bytes));
    n++;
    if (!msg) { unknown++; continue; }
    // the multiplexer's value, then only the signals of that value (and the plain ones)
    let mux = null;
    for (const [, bs] of msg.boundSignals) if (bs.boundData.signal.multiplexer) mux = bs.rawValue;
    const v = {};
    for (const [sn, bs] of msg.boundSignals) {
        const mx = bs.boundData.signal.multiplex;
        if (mx && mx !== 'M' && mx !== 'm' + mux) continue;
        v[sn] = bs.value;
    }
    let key = msg.name;
    if (msg.name.startsWith('RING_C')) key += ':' + v.RING_Index;
    if (msg.name === 'DIAG') key += ':' + v.DIAG_Index + ':' + v.DIAG_Cylinder;
    if (msg.name.startsWith('WEAR_C')) key += ':' + v.WEAR_Table + ':' + v.WEAR_Index;
    last[key] = v;
}
console.log(JSON.stringify({ frames: n, unknown: unknown, last: last }));
JS
if out=$(python3 - "$T/decoded.json" "$T/play.txt" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
last, errs, n = d["last"], [], 0
per_cyl = {}
play = [l.split() for l in open(sys.argv[2])]
def near(a, b, lsb):
    return abs(a - b) <= 0.5 * lsb + 1e-9 * max(1.0, abs(b))
if d["frames"] == 0 or d["unknown"] != 0:
    errs.append("%d frames of the monitor, %d unknown to the DBC" % (d["frames"], d["unknown"]))
for f in play:
    # a line of cylinder c: "play cyl C ..." (without: cylinder 1, and the ECU's own)
    cyl = 1
    if f[:2] == ["play", "cyl"]:
        cyl, f = int(f[2]), ["play"] + f[3:]
    if f[:2] in (["play", "ring"], ["play", "wear"], ["play", "cycle"]) and len(f) >= 4:
        per_cyl[cyl] = per_cyl.get(cyl, 0) + 1
    if f[:2] == ["play", "ring"]:
        k = int(f[2])
        v = last.get("RING_C%d:%d" % (cyl, k - 1), {})
        for sig, val, lsb in (("MinFilm", float(f[4]) * 1e6, 0.01), ("PeakAsperityLoad", float(f[6]), 2.0),
                              ("MeanFrictionPower", float(f[8]), 1.0)):
            got = v.get("RING_%s_R%d" % (sig, k))
            n += 1
            if got is None or not near(got, val, lsb):
                errs.append("ring %d %s: candied %r, the ECU %r" % (k, sig, got, val))
    elif f[:2] == ["play", "diag"] and len(f) == 4:
        # the last DIAG frame of this counter's index (the only one that carries DIAG_<name>)
        # (a cylinder's counters: DIAG_Cylinder its index; the ECU's: 255)
        vals = [v["DIAG_" + f[2]] for key, v in last.items() if key.startswith("DIAG:") and ("DIAG_" + f[2]) in v and
                int(v.get("DIAG_Cylinder", -1)) in (cyl - 1, 255)]
        n += 1
        if len(vals) != 1 or int(vals[0]) != int(f[3]):
            errs.append("diag %s: candied %r, the ECU %s" % (f[2], vals, f[3]))
    elif f[:2] == ["play", "cycle"]:
        v = last.get("CYCLE_C%d" % cyl, {})
        for sig, val, lsb in (("CYCLE_Number", float(f[3]), 1.0), ("CYCLE_PeakPressure", float(f[5]) / 1e3, 0.5),
                              ("CYCLE_PeakCrank", float(f[7]), 0.02)):
            n += 1
            if v.get(sig) is None or not near(v[sig], val, lsb):
                errs.append("%s: candied %r, the ECU %r" % (sig, v.get(sig), val))
    elif f[:2] == ["play", "status"]:
        v = last.get("STATUS", {})
        for sig, val, lsb in (("STATUS_State", float(f[3]), 1.0), ("STATUS_EngineSpeed", float(f[9]), 0.125)):
            n += 1
            if v.get(sig) is None or not near(v[sig], val, lsb):
                errs.append("%s: candied %r, the ECU %r" % (sig, v.get(sig), val))
    elif f[:2] == ["play", "wear"] and len(f) == 6:
        # the wear table (PROTOCOL.md WEAR: table 0 liner bins from 0, 1 ring totals; play's ring
        # numbers from 1): the last entry of each, depth [um] against the ECU's [pm]
        tab, idx = (0, int(f[3])) if f[2] == "liner" else (1, int(f[3]) - 1)
        v = last.get("WEAR_C%d:%d:%d" % (cyl, tab, idx), {})
        n += 1
        if v.get("WEAR_Depth") is None or not near(v["WEAR_Depth"] * 1e6, float(f[5]), 1.0):
            errs.append("wear %s %s: candied %r um, the ECU %s pm" % (f[2], f[3], v.get("WEAR_Depth"), f[5]))
    elif f[:2] == ["play", "dm1"]:
        v = last.get("DM1", {})
        n += 1
        spn = int(v.get("DM1_SPN_Low16", -1)) + (int(v.get("DM1_SPN_High3", 0)) << 16)
        if (spn, v.get("DM1_FMI"), v.get("DM1_OccurrenceCount")) != (int(f[3]), int(f[5]), int(f[7])):
            errs.append("DM1: candied spn %d fmi %r oc %r, the ECU %s" % (spn, v.get("DM1_FMI"), v.get("DM1_OccurrenceCount"), f[3:]))
if n < 5 * 3 + 50:
    errs.append("only %d values compared" % n)
# every cylinder: its 5 rings, its cycle and its whole wear table (64 liner bins + 5 rings)
for c in range(1, 7):
    if per_cyl.get(c, 0) < 5 + 1 + 64 + 5:
        errs.append("cylinder %d: %d values (rings, cycle, wear table) in the ECU's output" % (c, per_cyl.get(c, 0)))
# the cylinders differ (their loads spread): a table read back under another cylinder's PGN would not
dig = sorted(set(l.split()[-1] for l in open(sys.argv[2]) if "wear_table" in l))
if len(dig) != 6:
    errs.append("wear tables of the 6 cylinders: %d distinct digests" % len(dig))
if errs:
    print("; ".join(errs[:6]) + (" ... (%d)" % len(errs) if len(errs) > 6 else ""))
    sys.exit(1)
print("%d frames of the monitor, %d values (6 cylinders x (5 rings x 3, their DIAG counters, CYCLE, the whole wear table), "
      "the ECU's counters, STATUS, DM1) as the ECU sent them" % (d["frames"], n))
PY
); then
    ok "candied decodes the bus log to the values sent: $out"
else
    bad "candied decodes the bus log to the values sent" "$out $(head -c 300 "$T/decode.err")"
fi
summary
exit $?
