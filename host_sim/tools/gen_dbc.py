#!/usr/bin/env python3
"""Expand the DBC template host_sim/tools/ringwear.dbc.in into ringwear.dbc.

The template writes each per-cylinder message once, for cylinder 1, with '@' in its name where the
cylinder number goes (PCYL_C@).  The protocol gives each cylinder's frame its own PGN: the block's
first plus the cylinder index in the PS byte's low 5 bits (docs/PROTOCOL.md "Cylinders",
firmware/can/rw_proto.h RW_PGN_CYL), so cylinder c's identifier is cylinder 1's + (c - 1) * 256.
Every line of such a message (BO_ and its SG_) and every CM_ / BA_ / VAL_ line naming its
identifier is repeated for cylinders 1 .. N with '%C%' replaced by the number.

usage: gen_dbc.py [TEMPLATE [OUT [N]]]   (defaults: the template beside this script, ringwear.dbc,
20 = RW_PROTO_MAX_CYL).  Deterministic: `make dbc` writes it, tests/sh/test_dbc.sh checks that the
committed file is what this script makes.
"""
import os
import re
import sys


def expand(text, n_cyl):
    lines = text.split("\n")
    per_cyl = {}  # template identifier -> 1
    for ln in lines:
        m = re.match(r"^BO_ (\d+) (\w*%C%\w*):", ln)
        if m:
            per_cyl[int(m.group(1))] = 1
    out = []
    i = 0
    while i < len(lines):
        ln = lines[i]
        m = re.match(r"^BO_ (\d+) ", ln)
        if m and int(m.group(1)) in per_cyl:
            block = [ln]
            i += 1
            while i < len(lines) and lines[i].startswith(" SG_"):
                block.append(lines[i])
                i += 1
            base = int(m.group(1))
            for c in range(1, n_cyl + 1):
                for b in block:
                    b = b.replace("%C%", str(c))
                    if b.startswith("BO_ "):
                        b = "BO_ %d %s" % (base + (c - 1) * 256, b.split(" ", 2)[2])
                    out.append(b)
                out.append("")
            # the template's blank line after the block
            if i < len(lines) and lines[i] == "":
                i += 1
            continue
        m = re.match(r"^(CM_ BO_|BA_ \"\w+\" BO_|VAL_) (\d+) ", ln)
        if m and int(m.group(2)) in per_cyl:
            base = int(m.group(2))
            head = m.group(1)
            rest = ln[len(m.group(0)):]
            for c in range(1, n_cyl + 1):
                out.append("%s %d %s" % (head, base + (c - 1) * 256, rest.replace("%C%", str(c))))
            i += 1
            continue
        out.append(ln)
        i += 1
    return "\n".join(out)


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    tmpl = argv[1] if len(argv) > 1 else os.path.join(here, "ringwear.dbc.in")
    dst = argv[2] if len(argv) > 2 else os.path.join(here, "..", "..", "ringwear.dbc")
    n = int(argv[3]) if len(argv) > 3 else 20
    with open(tmpl, encoding="ascii") as f:
        text = f.read()
    res = expand(text, n)
    with open(dst, "w", encoding="ascii") as f:
        f.write(res)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
