#!/usr/bin/env python3
"""Lists Rust functions longer than a limit, by matching braces.

Usage: python3 scripts/fn-lengths.py DIR [DIR ...] [--max 80]

Every function with a body counts: free functions, methods of `impl` blocks, trait
default methods, generic and const-generic ones (`fn f<const N: usize>() -> [f64; N]`),
with any of `pub(...)`, `const`, `async`, `unsafe`, `extern "C"`, `default`; and
closures bound to a name (`let f = |x| { ... };`, counted as `f (closure)`). A
function's length is counted from its `fn` (or `let`) line to the line of the brace
that closes its body (a closure without braces: to its `;`), both included. Strings,
chars and comments are skipped while matching braces; a `;` inside the signature's
parentheses or brackets (an array type) does not end it. A named closure is also
part of the function that holds it. Prints one line per offender
(`path:line name length`), longest first, then a summary line. Always exits 0: it
reports, it does not judge.
"""

import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rust_source import strip  # noqa: E402

FN = re.compile(
    r"^\s*(?:pub(?:\s*\([^)]*\))?\s+)?"
    r"(?:(?:const|async|unsafe|default|safe)\s+|extern\s+(?:\"[^\"]*\"\s+)?)*"
    r"fn\s+(\w+)"
)
CLOSURE = re.compile(r"^\s*let\s+(?:mut\s+)?(\w+)\s*(?::[^=]*)?=\s*(?:async\s+)?(?:move\s+)?\|")


def body_end(lines, start, closure):
    """The index of the line that ends the item starting at line `start`: the line of
    the brace closing its body, or (a closure without braces) of its `;`. None for a
    declaration without a body (`fn f();` in a trait)."""
    depth, group, opened = 0, 0, False
    head = lines[start]
    if closure:  # skip to the closure's parameter list: braces before it are a pattern
        head = head[head.index("=") + 1:]
    for k in range(start, len(lines)):
        for ch in head if k == start else lines[k]:
            if ch in "([":
                group += 1
            elif ch in ")]":
                group -= 1
            elif ch == ";" and depth == 0 and group <= 0:
                return k if closure else None
            elif ch == "{":
                depth, opened = depth + 1, True
            elif ch == "}":
                depth -= 1
                if opened and depth == 0 and not closure:
                    return k
            if closure and opened and depth == 0 and ch == "}":
                return k
    return None


def functions(path):
    """Yields (line, name, length) for every fn with a body and every named closure in
    the file at `path`."""
    with open(path, encoding="utf-8") as f:
        lines = strip(f.read()).split("\n")
    for start, line in enumerate(lines):
        m = FN.match(line)
        closure = m is None
        if closure:
            m = CLOSURE.match(line)
            if not m:
                continue
        end = body_end(lines, start, closure)
        if end is not None:
            name = m.group(1) + (" (closure)" if closure else "")
            yield start + 1, name, end - start + 1


def rust_files(root):
    """Yields every .rs file below `root` (or `root` itself), skipping target/."""
    if os.path.isfile(root):
        yield root
        return
    for d, dirs, files in os.walk(root):
        dirs[:] = sorted(x for x in dirs if x not in ("target", ".git"))
        for name in sorted(files):
            if name.endswith(".rs"):
                yield os.path.join(d, name)


def main(argv):
    limit, roots, i = 80, [], 0
    while i < len(argv):
        if argv[i] == "--max" and i + 1 < len(argv):
            limit, i = int(argv[i + 1]), i + 2
        else:
            roots.append(argv[i])
            i += 1
    found, count = [], 0
    for root in roots or ["."]:
        for path in rust_files(root):
            for line, name, length in functions(path):
                count += 1
                if length > limit:
                    found.append((length, path, line, name))
    for length, path, line, name in sorted(found, reverse=True):
        print(f"{path}:{line} {name} {length}")
    print(f"{len(found)} of {count} functions over {limit} lines")
    return 0


if __name__ == "__main__":
    main(sys.argv[1:])
    sys.exit(0)
