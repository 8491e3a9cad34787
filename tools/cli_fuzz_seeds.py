#!/usr/bin/env python3
"""The command-line fuzz target's seeds: every `texmap ...` command line in README.md.

Each seed file is one command's words after the program name, joined by NUL bytes (the input
format of tests/fuzz/cli_args_fuzz.cpp), named readme-<first 12 hex digits of its SHA-1>.

  tools/cli_fuzz_seeds.py            write the seeds into tests/fuzz/corpus/cli/ and remove
                                     readme-* files no command of the README makes any more
  tools/cli_fuzz_seeds.py --check    exit 1 (naming the difference) if the committed seeds are not
                                     exactly those of the README (ctest CliFuzzSeeds.MatchTheReadme)

A command is found wherever the README has the word texmap (or build/texmap) followed by a
command name, in code blocks and in inline code alike, and runs to the end of its backticks or
line; a usage line's trailing comment (three spaces, then "(") and a shell line's continuation
(a trailing backslash) are handled. Placeholders such as SCENE or [--size WxH] stay as words:
the parser must refuse them cleanly too.
"""
import hashlib
import pathlib
import re
import shlex
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
README = ROOT / "README.md"
SEEDS = ROOT / "tests" / "fuzz" / "corpus" / "cli"

COMMANDS = "render|reference|compare|explain|view|devices|bench|--help|-h"
START = re.compile(r"(?<![\w/.-])(?:build/)?texmap\s+(?=(?:" + COMMANDS + r")\b)")


def logical_lines(text):
    """The README's lines, with backslash continuations joined."""
    pending = ""
    for line in text.splitlines():
        if line.endswith("\\"):
            pending += line[:-1] + " "
            continue
        yield pending + line
        pending = ""
    if pending:
        yield pending


def commands(text):
    """The argument lists (after the program name) of every texmap command in `text`."""
    for line in logical_lines(text):
        for match in START.finditer(line):
            rest = line[match.end():]
            for stop in ("`", "   (", "'"):  # inline code's end, a usage comment, a quoted script
                cut = rest.find(stop)
                if cut >= 0:
                    rest = rest[:cut]
            rest = rest.strip().rstrip(".,;:)")
            try:
                words = shlex.split(rest)
            except ValueError:  # unbalanced quotes: plain words
                words = rest.split()
            for i, word in enumerate(words):
                if word in ("&&", "||", ";", ">", "2>&1"):  # the next shell command
                    words = words[:i]
                    break
            if words:
                yield words


def seeds():
    out = {}
    for words in commands(README.read_text(encoding="utf-8")):
        data = b"\0".join(w.encode("utf-8") for w in words)
        out["readme-" + hashlib.sha1(data).hexdigest()[:12]] = data
    return out


def main():
    check = sys.argv[1:] == ["--check"]
    if sys.argv[1:] and not check:
        sys.exit(__doc__)
    wanted = seeds()
    present = {p.name: p.read_bytes() for p in SEEDS.glob("readme-*")}
    if check:
        missing = sorted(set(wanted) - set(present))
        stale = sorted(set(present) - set(wanted))
        for name in missing:
            print("missing seed", name, ":", wanted[name].replace(b"\0", b" ").decode())
        for name in stale:
            print("stale seed", name, ":", present[name].replace(b"\0", b" ").decode())
        if missing or stale:
            print("the README's texmap commands changed: run tools/cli_fuzz_seeds.py and commit "
                  "tests/fuzz/corpus/cli/")
            sys.exit(1)
        print(len(wanted), "seeds match the README's texmap commands")
        return
    SEEDS.mkdir(parents=True, exist_ok=True)
    for name in set(present) - set(wanted):
        (SEEDS / name).unlink()
    for name, data in wanted.items():
        (SEEDS / name).write_bytes(data)
    print(len(wanted), "seeds in", SEEDS.relative_to(ROOT))


if __name__ == "__main__":
    main()
