#!/usr/bin/env python3
"""Writes a man page from a roff template and the programs' own --help texts.

    make_manpage.py TEMPLATE OUT VERSION PROGRAM=PATH...

TEMPLATE is roff with two kinds of placeholders:
  @VERSION@                          the version
  .\\" @help PROGRAM [ARGS...]        replaced by `PATH ARGS... --help` as roff (PATH from
                                     the PROGRAM=PATH arguments)
                                     (its usage line, its description, its options as a list)
So the options in the man pages are always those of the programs that are installed with them.
OUT is written gzip-compressed (-9, no timestamp) when it ends in .gz.
"""
import gzip
import os
import re
import subprocess
import sys


def esc(text):
    """Roff-escapes a line of plain text (backslashes, hyphens of options, leading dots)."""
    text = text.replace("\\", "\\e").replace("-", "\\-")
    if text.startswith((".", "'")):
        text = "\\&" + text
    return text


def help_to_roff(binary, args):
    command = [binary] if not binary.endswith(".py") else [sys.executable, binary]
    env = dict(os.environ, LC_ALL="C", QT_QPA_PLATFORM="offscreen")
    env.pop("DISPLAY", None)
    run = subprocess.run(command + args + ["--help"], capture_output=True, text=True, env=env, timeout=60)
    if run.returncode != 0 or not run.stdout.strip():
        sys.exit(f"make_manpage: {binary} {' '.join(args)} --help failed ({run.returncode}): {run.stderr.strip()}")
    out, in_list, para = [], False, []

    def flush():
        if para:
            out.append(".PP")
            out.extend(esc(p) for p in para)
            para.clear()

    for line in run.stdout.splitlines():
        if line.startswith("Usage:"):
            flush()
            out.append(".PP")
            out.append("\\fB" + esc(line[len("Usage:"):].strip()) + "\\fR")
            continue
        if not line.strip():
            flush()
            in_list = False
            continue
        item = re.match(r"^ {1,4}(\S.*?)(?: {2,}|\t)(\S.*)$", line)
        if line.rstrip().endswith(":") and not line.startswith(" "):
            flush()
            out.append(".PP")
            out.append("\\fI" + esc(line.strip()) + "\\fR")
            in_list = True
            continue
        if item and (in_list or item.group(1).startswith("-")):
            flush()
            out.append(".TP")
            out.append("\\fB" + esc(item.group(1).strip()) + "\\fR")
            out.append(esc(item.group(2).strip()))
            in_list = True
            continue
        if in_list and line.startswith("   ") and out:
            out.append(esc(line.strip()))  # the continuation of an item's text
            continue
        para.append(line.strip())
    flush()
    return out


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    template, target, version = sys.argv[1:4]
    programs = dict(a.split("=", 1) for a in sys.argv[4:])
    lines = []
    with open(template, encoding="utf-8") as f:
        for line in f.read().splitlines():
            m = re.match(r'^\.\\" @help (\S+)(.*)$', line)
            if m:
                if m.group(1) not in programs:
                    sys.exit(f"make_manpage: {template} needs {m.group(1)}=PATH")
                lines.extend(help_to_roff(programs[m.group(1)], m.group(2).split()))
            else:
                lines.append(line.replace("@VERSION@", version))
    data = ("\n".join(lines) + "\n").encode("utf-8")
    tmp = target + ".tmp"
    if target.endswith(".gz"):
        with open(tmp, "wb") as raw, gzip.GzipFile(filename="", mode="wb", fileobj=raw, compresslevel=9, mtime=0) as gz:
            gz.write(data)
    else:
        with open(tmp, "wb") as f:
            f.write(data)
    os.replace(tmp, target)


if __name__ == "__main__":
    main()
