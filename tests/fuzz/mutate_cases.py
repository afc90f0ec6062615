#!/usr/bin/env python3
"""Mutation fuzzing of the shipped cases: bad input must never panic.

Each round takes a shipped case (not the calibration file), mutates it
(one to three numbers replaced by an extreme or ill-typed value, a line
deleted, or two lines swapped) and runs `solve --format json`,
`build --no-pdf` and, for a case with `uncertainty:` (its draws cut to
50), `uncertainty --format csv`. A round fails when a command panics or
dies of a signal (any exit code but 0, 1 and 2), times out, prints NaN or
an infinity, or, for `solve`, refuses the case without naming a line. A
failing mutant is kept in the report folder for rerunning by hand.

Rerun (after `cargo build --release`):

    python3 tests/fuzz/mutate_cases.py --seed 1 --rounds 300

Not part of `cargo test`: it takes minutes and its mutants are random;
the regressions it finds belong in `tests/it/robustness.rs`.
"""
import argparse
import glob
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
NUMBER = re.compile(r"(?<![\w.])-?\d+(\.\d+)?(e-?\d+)?")
REPLACEMENTS = ["0", "-0", "1e308", "-1e308", "1e-308", "nan", ".nan", ".inf",
                "-.inf", "1e999", "0.0000001", "-1", "999999", "3", "''", "null",
                "[]", "{}", "[1, 2]", "[2, 1]", "[0, 0]"]
NOT_FINITE = re.compile(r"\b(nan|inf|infinity)\b", re.IGNORECASE)


def mutate(text, rng):
    lines = text.split("\n")
    kind = rng.random()
    if kind < 0.5:
        for _ in range(rng.choice([1, 1, 2, 3])):
            m = rng.choice(list(NUMBER.finditer(text)))
            text = text[:m.start()] + rng.choice(REPLACEMENTS) + text[m.end():]
        return text
    if kind < 0.75:
        del lines[rng.randrange(len(lines))]
    else:
        i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
        lines[i], lines[j] = lines[j], lines[i]
    return "\n".join(lines)


def problem_of(command, done):
    if done.returncode not in (0, 1, 2):
        return f"exit code {done.returncode}"
    if NOT_FINITE.search(done.stdout):
        return "NaN or infinity in the output"
    if command == "solve" and done.returncode != 0 and not re.search(r"line \d+|:\d+:\d+", done.stderr):
        return "refused without a line"
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--rounds", type=int, default=300)
    parser.add_argument("--binary", default=os.path.join(REPO, "target/release/ejreport"))
    parser.add_argument("--timeout", type=float, default=120)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    work = tempfile.mkdtemp(prefix="ejreport-fuzz-")
    # A copy of cases/, so that a mutant finds the files its case names.
    cases_dir = os.path.join(work, "cases")
    shutil.copytree(os.path.join(REPO, "cases"), cases_dir)
    cases = sorted(c for c in glob.glob(os.path.join(cases_dir, "*.yaml")) if "calibration" not in c)
    failures = 0
    for round_ in range(args.rounds):
        case = rng.choice(cases)
        with open(case) as f:
            text = re.sub(r"draws: \d+", "draws: 50", mutate(f.read(), rng))
        mutant = os.path.join(cases_dir, "mutant.yaml")
        with open(mutant, "w") as f:
            f.write(text)
        commands = [["solve", mutant, "--format", "json"],
                    ["build", mutant, "--no-pdf", "-o", os.path.join(work, "out")]]
        if re.search(r"^uncertainty:", text, re.MULTILINE) and "draws: 50" in text:
            commands.append(["uncertainty", mutant, "--format", "csv"])
        for command in commands:
            try:
                done = subprocess.run([args.binary] + command, capture_output=True, text=True,
                                      timeout=args.timeout)
                problem = problem_of(command[0], done)
            except subprocess.TimeoutExpired:
                done, problem = None, f"no answer in {args.timeout:.0f} s"
            if problem:
                failures += 1
                kept = os.path.join(work, f"failure-{round_}.yaml")
                shutil.copy(mutant, kept)
                stderr = done.stderr.strip().splitlines()[:3] if done else []
                print(f"round {round_}: {command[0]} of a mutant of {os.path.basename(case)}: "
                      f"{problem} ({kept}) {stderr}")
                break
    print(f"{args.rounds} rounds, {failures} failing; mutants and outputs in {work}")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
