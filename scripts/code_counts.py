#!/usr/bin/env python3
"""Counts the code-health figures of issue 42 in a source tree (default: this checkout):
unsafe blocks, `Result<_, String>` signatures, and functions over 60 and over 100 lines,
per crate directory. Usage: scripts/code_counts.py [ROOT]"""
import os
import re
import sys

root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
dirs = ["src", "transport/src", "wire/src", "config/src", "world/src", "robot/src",
        "monitor/src", "view/src", "netlab/src", "bench/src", "tests", "examples"]
fn_start = re.compile(r"^\s*(pub(\([a-z]+\))?\s+)?(const\s+)?(async\s+)?(unsafe\s+)?fn\s+(\w+)")


def functions(lines):
    """(name, length) of every fn with a body, by brace matching from its line."""
    out = []
    for i, line in enumerate(lines):
        m = fn_start.match(line)
        if not m:
            continue
        depth, started = 0, False
        for j in range(i, len(lines)):
            code = lines[j].split("//")[0]
            if not started and ";" in code and "{" not in code:
                break  # a declaration without a body
            depth += code.count("{") - code.count("}")
            started = started or "{" in code
            if started and depth <= 0:
                out.append((m.group(6), j - i + 1))
                break
    return out


total = {"unsafe": 0, "string_results": 0, "over60": 0, "over100": 0}
for d in dirs:
    path = os.path.join(root, d)
    counts = dict.fromkeys(total, 0)
    long_fns = []
    for dirpath, _, files in os.walk(path):
        for f in files:
            if not f.endswith(".rs"):
                continue
            lines = open(os.path.join(dirpath, f), encoding="utf-8").read().split("\n")
            text = "\n".join(l.split("//")[0] for l in lines)
            counts["unsafe"] += len(re.findall(r"\bunsafe\s*\{", text))
            counts["string_results"] += len(re.findall(r"Result<[^<>]*(?:<[^<>]*>)?[^<>]*,\s*String>", text))
            for name, n in functions(lines):
                if n > 60:
                    counts["over60"] += 1
                if n > 100:
                    counts["over100"] += 1
                    long_fns.append(f"{os.path.relpath(os.path.join(dirpath, f), root)}:{name} ({n})")
    for k in total:
        total[k] += counts[k]
    print(f"{d:15} unsafe blocks {counts['unsafe']:3}  Result<_, String> {counts['string_results']:3}  "
          f"fns > 60 lines {counts['over60']:3}  > 100 lines {counts['over100']:3}")
    for l in long_fns:
        print(f"    {l}")
print(f"{'total':15} unsafe blocks {total['unsafe']:3}  Result<_, String> {total['string_results']:3}  "
      f"fns > 60 lines {total['over60']:3}  > 100 lines {total['over100']:3}")
