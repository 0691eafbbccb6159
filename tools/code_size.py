#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Largest files and functions of perch's C++ sources (issue 13's figures).

    tools/code_size.py [--top N] [--all] [--rev REV] [PATH ...]

Counts lines per file and per function definition for the tracked C++ files
(git ls-files) under PATH (default: the source folders, tests excluded unless
--all or a tests/ path is given), in the working tree or, with --rev, at a
commit (tools/code_size.py --rev a7eb14b: the figures before a change). Functions are found with a small brace
matcher over the text with comments, strings and character literals blanked
out: a `{` whose header (the text since the previous `;`, `{` or `}`) has a
parameter list and is at namespace or class scope opens a function; its
length is the lines from the header's first line to the closing `}`.
Lambdas and local classes count toward their enclosing function. It is a
measuring tool, not a C++ parser: macros that open braces can fool it.
"""
import argparse
import re
import subprocess
import sys
from pathlib import Path

SOURCE_DIRS = ["common", "companion", "firmware", "hil", "mavlink_defs"]
EXTS = (".cpp", ".hpp", ".h", ".cc", ".c", ".inc")
NOT_FUNCTION = re.compile(
    r"^(?:template\s*<.*>\s*)?(?:namespace|class|struct|union|enum|extern|if|for|while|switch|do|else|"
    r"try|catch|return)\b")
SCOPE = re.compile(r"^(?:template\s*<.*>\s*)?(?:inline\s+)?(namespace|extern\s+\"C\"|extern)\b")
CLASS = re.compile(r"^(?:template\s*<.*>\s*)?(?:class|struct|union)\b")


def blank(text):
    """Comments, string and char literals and preprocessor lines -> spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c == "#":
            j = i
            while j < n and (text[j] != "\n" or text[j - 1] == "\\"):
                j += 1
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
            continue
        if c == "/" and text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
            continue
        if c == "/" and text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
            continue
        if c == "R" and text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            if m:
                end = text.find(")" + m.group(1) + '"', i)
                j = n if end < 0 else end + len(m.group(1)) + 2
                out.append('""' + re.sub(r"[^\n]", " ", text[i + 2:j]))
                i = j
                continue
        if c in "\"'":
            # a digit separator (1'000) is not a char literal
            if c == "'" and i > 0 and text[i - 1].isalnum() and i + 1 < n and text[i + 1].isalnum():
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(c + " " * (j - i - 2) + c if j - i >= 2 else c)
            i = j
            continue
        line_start = c == "\n" or (line_start and c in " \t")
        out.append(c)
        i += 1
    return "".join(out)


def function_name(header):
    depth = 0
    for k, ch in enumerate(header):
        if ch == "<":
            depth += 1
        elif ch == ">":
            depth = max(0, depth - 1)
        elif ch == "(" and depth == 0:
            m = re.search(r"((?:[\w~]+::)*(?:operator\s*\S+?|[\w~]+))\s*$", header[:k])
            return m.group(1) if m else header[:k].strip().split()[-1:] or "?"
    return "?"


def read(path, rev):
    if rev is None:
        return Path(path).read_text(errors="replace")
    out = subprocess.run(["git", "show", f"{rev}:{path}"], capture_output=True, check=True)
    return out.stdout.decode(errors="replace")


def functions(text):
    text = blank(text)
    stack = []  # (kind, name, first line)
    header, header_line = "", None
    line = 1
    found = []
    for ch in text:
        if ch == "\n":
            line += 1
        if ch == "{":
            h = " ".join(header.split())
            outer = stack[-1][0] if stack else "ns"
            if outer in ("ns", "class"):
                if SCOPE.match(h):
                    stack.append(("ns", "", 0))
                elif CLASS.match(h) and "(" not in h.split("{")[0].split(":")[0]:
                    stack.append(("class", "", 0))
                elif "(" in h and not NOT_FUNCTION.match(h) and not re.search(r"(?<![=!<>])=(?!=)", h.replace("operator=", "")):
                    if re.search(r"\)\s*:(?!:)", h) and re.search(r"[:,]\s*[\w:]+(?:<[^>]*>)?$", h):
                        stack.append(("init", "", 0))  # a brace initialiser in a constructor's list
                        header += ch
                        continue
                    stack.append(("fn", function_name(h), header_line or line))
                else:
                    stack.append(("other", "", 0))
            else:
                stack.append(("inner", "", 0))
            header, header_line = "", None
            continue
        if ch == "}":
            if stack:
                kind, name, first = stack.pop()
                if kind == "fn":
                    found.append((line - first + 1, name, first))
                if kind == "init":
                    header += ch
                    continue
            header, header_line = "", None
            continue
        if ch == ";" and (not stack or stack[-1][0] in ("ns", "class")):
            header, header_line = "", None
            continue
        if not stack or stack[-1][0] in ("ns", "class", "init"):
            if not ch.isspace() and header_line is None:
                header_line = line
            header += ch
        else:
            pass
    return found


def tracked(paths, rev):
    cmd = ["git", "ls-files", "--", *paths] if rev is None else ["git", "ls-tree", "-r", "--name-only", rev, "--", *paths]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True)
    return [p for p in out.stdout.split() if p.endswith(EXTS)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--top", type=int, default=5)
    ap.add_argument("--all", action="store_true", help="include tests/")
    ap.add_argument("--rev", help="read the files at this commit instead of the working tree")
    ap.add_argument("paths", nargs="*")
    a = ap.parse_args()
    paths = a.paths or (SOURCE_DIRS + (["tests"] if a.all else []))
    files = tracked(paths, a.rev)
    if not files:
        sys.exit("no C++ files under " + " ".join(paths))
    texts = {f: read(f, a.rev) for f in files}
    sizes = sorted(((texts[f].count("\n"), f) for f in files), reverse=True)
    fns = sorted(((n, f"{f}:{first}", name) for f in files for n, name, first in functions(texts[f])),
                 reverse=True)
    print(f"files: {len(files)}, functions: {len(fns)}")
    print("largest files (lines):")
    for n, f in sizes[:a.top]:
        print(f"  {n:5d}  {f}")
    print("largest functions (lines, header to closing brace):")
    for n, where, name in fns[:a.top]:
        print(f"  {n:5d}  {name}  {where}")


if __name__ == "__main__":
    main()
