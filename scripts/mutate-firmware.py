#!/usr/bin/env python3
"""Mutation testing of the firmware's host-side logic (docs/testing.md, `make mutation-firmware`).

No C mutation tool fits this project: Debian packages none (mull is not in it), and PyPI's
universalmutator mutates by regular expression over the raw text, about 370 mutants for the
56 lines of serial_rx.c, most of them types and comments that do not compile, each needing a
build on a shared 2-core machine. This script applies the classic operators (PIT's defaults, in
C) to code tokens only, never to comments, strings, #-lines or declarations' types:

  relational  <  <=  >  >=  (boundary: < to <=, ...) and == to != (negation)
  arithmetic  + to -, - to +, * to /, / to *, % to *
  logical     && to ||, || to &&; ! removed
  bitwise     | to &, & to |;  increments ++ to --, -- to ++
  constants   an integer literal n to n+1 (0 to 1)
  returns     'return EXPR;' to 'return 0;' (and a return of 0, or of a macro defined as 0, to 1)
  calls       a statement that is only a call, removed

Each mutant is one change in one of the files in FILES. It is compiled into the host unit tests
and the fuzzer exactly as `make -C firmware test` builds them (same flags, sanitizers on), then
the unit tests run and, if they pass, the fuzzer for FUZZ_SECONDS on its fixed seed. A mutant is
killed when either fails, crashes or exceeds TIMEOUT_S; it is stillborn when it does not compile
(-Werror, like the real build) and is not counted. Survivors are printed with file:line and the
change, and written with every result to build/mutation/firmware.csv.

usage: mutate-firmware.py [--jobs N] [--fuzz-seconds S] [FILE...]
"""
import argparse
import concurrent.futures
import csv
import os
import re
import shutil
import subprocess
import sys
import tempfile

FIRMWARE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "firmware")
FILES = ["parser.c", "settings.c", "motion.c", "serial_rx.c"]
# As firmware/Makefile's HOST_CFLAGS; the two programs as its unit-tests and fuzz rules build them.
CFLAGS = ["-std=gnu11", "-O1", "-g", "-Wall", "-Wextra", "-Werror", "-I.",
          "-fsanitize=address,undefined", "-fno-sanitize-recover=all"]
FUZZ_SEED = "20261213"
TIMEOUT_S = 60

TOKEN = re.compile(r"""
    (?P<comment>/\*.*?\*/|//[^\n]*)
  | (?P<string>"(?:\\.|[^"\\\n])*"|'(?:\\.|[^'\\\n])*')
  | (?P<number>\b(?:0[xX][0-9a-fA-F]+|\d+)[uUlL]*\b)
  | (?P<op>&&|\|\||<<=|>>=|<<|>>|<=|>=|==|!=|->|\+\+|--|[-+*/%<>!=&|^~?:;,(){}\[\].])
  | (?P<word>[A-Za-z_]\w*)
  | (?P<space>\s+)
  | (?P<other>.)
""", re.S | re.X)

RELATIONAL = {"<": "<=", "<=": "<", ">": ">=", ">=": ">"}
EQUALITY = {"==": "!=", "!=": "=="}
ARITHMETIC = {"+": "-", "-": "+", "*": "/", "/": "*", "%": "*"}
LOGICAL = {"&&": "||", "||": "&&"}
BITWISE = {"|": "&", "&": "|"}
INCREMENT = {"++": "--", "--": "++"}


def tokens(text):
    """(kind, start, end, text) of every token; #-lines are one 'directive' token each."""
    out = []
    pos = 0
    line_start = True
    while pos < len(text):
        if line_start:
            m = re.match(r"[ \t]*#[^\n]*(?:\\\n[^\n]*)*", text[pos:])
            if m:
                out.append(("directive", pos, pos + m.end(), m.group(0)))
                pos += m.end()
                continue
        m = TOKEN.match(text, pos)
        kind = m.lastgroup
        out.append((kind, m.start(), m.end(), m.group(0)))
        line_start = kind == "space" and "\n" in m.group(0) or (line_start and kind == "space")
        pos = m.end()
    return out


def code_tokens(text):
    return [t for t in tokens(text) if t[0] not in ("comment", "space", "directive")]


def is_binary(toks, i):
    """An operator between two operands (not unary minus, not a pointer star)."""
    if i == 0:
        return False
    prev = toks[i - 1]
    return prev[0] in ("number", "word") and prev[3] not in ("return", "case", "sizeof") or prev[3] in (")", "]")


def zero_macros():
    """Names the firmware's headers #define as 0, e.g. STATUS_OK: 'return STATUS_OK' is 'return 0'."""
    names = {"false"}
    for header in os.listdir(FIRMWARE):
        if header.endswith(".h"):
            with open(os.path.join(FIRMWARE, header)) as f:
                for m in re.finditer(r"^#define\s+(\w+)\s+\(?0[uUlL]*\)?\s*(?://.*|/\*.*)?$", f.read(), re.M):
                    names.add(m.group(1))
    return names


ZERO = zero_macros()


def mutants(text):
    """(start, end, replacement, description) for every mutant of one file."""
    toks = code_tokens(text)
    depth = 0  # brace depth: only code inside function bodies is mutated
    out = []
    for i, (kind, start, end, tok) in enumerate(toks):
        if tok == "{":
            depth += 1
        elif tok == "}":
            depth -= 1
        if depth == 0:
            continue
        if kind == "op":
            if tok in RELATIONAL:
                out.append((start, end, RELATIONAL[tok], f"{tok} to {RELATIONAL[tok]}"))
            elif tok in EQUALITY:
                out.append((start, end, EQUALITY[tok], f"{tok} to {EQUALITY[tok]}"))
            elif tok in LOGICAL:
                out.append((start, end, LOGICAL[tok], f"{tok} to {LOGICAL[tok]}"))
            elif tok in ARITHMETIC and is_binary(toks, i):
                out.append((start, end, ARITHMETIC[tok], f"{tok} to {ARITHMETIC[tok]}"))
            elif tok in BITWISE and is_binary(toks, i):
                out.append((start, end, BITWISE[tok], f"{tok} to {BITWISE[tok]}"))
            elif tok in INCREMENT:
                out.append((start, end, INCREMENT[tok], f"{tok} to {INCREMENT[tok]}"))
            elif tok == "!" and i + 1 < len(toks) and toks[i + 1][3] != "=":
                out.append((start, end, "", "! removed"))
        elif kind == "number":
            digits = re.match(r"(0[xX][0-9a-fA-F]+|\d+)", tok).group(1)
            suffix = tok[len(digits):]
            value = int(digits, 0)
            # Array sizes and bit widths in declarations are not logic: only values in statements.
            if i > 0 and toks[i - 1][3] == "[" and i + 2 < len(toks) and toks[i + 1][3] == "]" \
                    and toks[i + 2][3] in (";", "=", "["):
                continue
            out.append((start, end, f"{value + 1}{suffix}", f"{tok} to {value + 1}{suffix}"))
        elif kind == "word" and tok == "return" and i + 1 < len(toks) and toks[i + 1][3] != ";":
            j = i + 1
            while j < len(toks) and toks[j][3] != ";":
                j += 1
            expr_start, expr_end = toks[i + 1][1], toks[j - 1][2]
            expr = text[expr_start:expr_end]
            replacement = "1" if expr.strip() == "0" or expr.strip() in ZERO else "0"
            out.append((expr_start, expr_end, replacement, f"return {expr} to return {replacement}"))
        elif kind == "word" and i + 1 < len(toks) and toks[i + 1][3] == "(" and i > 0 \
                and toks[i - 1][3] in (";", "{", "}", ")") and tok not in ("if", "while", "for", "switch", "return", "sizeof"):
            # A statement that is a call alone: from the name to its ';' at paren depth 0.
            j, parens = i + 1, 0
            while j < len(toks):
                if toks[j][3] == "(":
                    parens += 1
                elif toks[j][3] == ")":
                    parens -= 1
                elif toks[j][3] == ";" and parens == 0:
                    break
                j += 1
            if j < len(toks) and toks[j - 1][3] == ")" and toks[i - 1][3] != ")":
                out.append((start, toks[j][2], ";", f"call {tok}(...) removed"))
    return out


def line_of(text, offset):
    return text.count("\n", 0, offset) + 1


def compile_object(work, source):
    """Compiles work/source to work/build-objects/source.o; False when it does not compile."""
    obj = os.path.join("build-objects", source.replace("/", "_") + ".o")
    os.makedirs(os.path.join(work, "build-objects"), exist_ok=True)
    cmd = ["gcc", *CFLAGS, "-c", "-o", obj, source]
    return subprocess.run(cmd, cwd=work, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode == 0


def compiles(work, program, main):
    """Links program from the objects in work/build-objects, which hold the one mutated file
    compiled afresh and every other file compiled once, unmutated, before the run."""
    objects = [os.path.join("build-objects", f.replace("/", "_") + ".o") for f in (main, "test/nvm_fake.c", *FILES)]
    cmd = ["gcc", *CFLAGS, "-o", program, *objects]
    return subprocess.run(cmd, cwd=work, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode == 0


def passes(work, argv, timeout_s):
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=0")
    try:
        return subprocess.run(argv, cwd=work, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                              timeout=timeout_s, env=env).returncode == 0
    except subprocess.TimeoutExpired:
        return False


def build_and_run(work, fuzz_seconds):
    """'killed' or 'survived' or 'stillborn' for the sources now in work. The fuzzer is built
    and run only for a mutant the unit tests let through: most die there, for a third of the CPU."""
    if not compiles(work, "unit-tests", "test/unit_tests.c"):
        return "stillborn"
    if not passes(work, ["./unit-tests"], TIMEOUT_S):
        return "killed"
    if not compiles(work, "fuzz", "test/fuzz.c"):
        return "stillborn"
    if not passes(work, ["./fuzz", FUZZ_SEED, str(fuzz_seconds)], TIMEOUT_S + fuzz_seconds):
        return "killed"
    return "survived"


def run_one(job):
    name, original, start, end, replacement, description, fuzz_seconds, base = job
    with tempfile.TemporaryDirectory(prefix="glovearm-mutant-") as work:
        shutil.copytree(base, work, dirs_exist_ok=True)
        with open(os.path.join(work, name), "w") as f:
            f.write(original[:start] + replacement + original[end:])
        result = build_and_run(work, fuzz_seconds) if compile_object(work, name) else "stillborn"
    return name, line_of(original, start), description, result


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--fuzz-seconds", type=int, default=2)
    parser.add_argument("files", nargs="*", default=FILES)
    args = parser.parse_args()

    base_dir = tempfile.TemporaryDirectory(prefix="glovearm-mutation-base-")
    base = base_dir.name
    shutil.copytree(FIRMWARE, base, dirs_exist_ok=True, ignore=shutil.ignore_patterns("build"))
    for source in ("test/unit_tests.c", "test/fuzz.c", "test/nvm_fake.c", *FILES):
        if not compile_object(base, source):
            sys.exit(f"firmware/{source} does not compile unmutated")
    if build_and_run(base, args.fuzz_seconds) != "survived":
        sys.exit("the unmutated firmware does not pass its own tests; fix that first")

    jobs = []
    for name in args.files:
        with open(os.path.join(FIRMWARE, name)) as f:
            original = f.read()
        for start, end, replacement, description in mutants(original):
            jobs.append((name, original, start, end, replacement, description, args.fuzz_seconds, base))
    print(f"{len(jobs)} mutants of {', '.join(args.files)}", flush=True)

    results = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for result in pool.map(run_one, jobs):
            results.append(result)
            if result[3] == "survived":
                print(f"  survived: firmware/{result[0]}:{result[1]}: {result[2]}", flush=True)
            if len(results) % 50 == 0:
                print(f"  {len(results)}/{len(jobs)}", flush=True)

    base_dir.cleanup()
    out_dir = os.path.join(FIRMWARE, "build", "mutation")
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, "firmware.csv"), "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["file", "line", "mutation", "result"])
        writer.writerows(results)

    print("file           mutants  killed  survived  stillborn")
    for name in args.files + ["total"]:
        mine = [r for r in results if name == "total" or r[0] == name]
        counts = {k: sum(1 for r in mine if r[3] == k) for k in ("killed", "survived", "stillborn")}
        live = counts["killed"] + counts["survived"]
        score = 100.0 * counts["killed"] / live if live else 100.0
        print(f"{name:14} {live:7} {counts['killed']:7} {counts['survived']:9} {counts['stillborn']:10}"
              f"   {score:5.1f}% killed")
    for name, line, description, result in results:
        if result == "survived":
            print(f"SURVIVED firmware/{name}:{line}: {description}")


if __name__ == "__main__":
    main()
