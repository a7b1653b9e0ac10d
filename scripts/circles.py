#!/usr/bin/env python3
"""Reports import circles between the files of Rust crates.

Usage: python3 scripts/circles.py [CRATE_SRC_DIR ...]   (default: every crates/*/src)

Each root file of a directory (lib.rs, main.rs, bin/*.rs) starts a module tree, built
from its `mod x;` declarations (with `#[path = "..."]`) and inline `mod x { ... }`
blocks. Then every file gets an edge to each module file it uses:

  File A uses file B if A names a path into B's module: a `use` item (groups
  `use crate::{a, b::{c}}` and `as` renames included), or a path in code
  (`crate::x::y`, `super::super::x`, `self::x`, `child::f()`, or a module bound by a
  `use`). A glob `use m::*` uses, of m, the names that A's text mentions.

A path is resolved the way the compiler does it, roughly: walk down the modules it
names, then look the first item name up in that module. An item the module defines
itself (struct, enum, fn, const, static, type, trait, union, macro_rules) is a use of
that module's file. A name the module only imports (`use` or `pub use`, e.g. a
re-export in lib.rs or mod.rs) is followed to where it is defined, so importing a
re-exported item uses the file that defines it, not the file that re-exports it. A
name found nowhere counts as a use of the module's file. A `mod` declaration alone is
not a use: it builds the tree. `pub(in path)` visibilities are not uses.

Tests may import anything: an item under `#[cfg(test)]` (a test module, a test-only
`use`) is left out, and so are files reached only through it. Macros expanded from
another file are not seen.

Prints each circle (a strongly connected set of more than one file; a file naming its
own module is no circle) with the edges inside it and the names behind each edge,
then a summary line. Exits 1 if there is any circle, 0 otherwise.
"""

import glob
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rust_source import strip  # noqa: E402

IDENT = r"[A-Za-z_][A-Za-z0-9_]*"
ITEM_DEF = re.compile(
    r"(?<!')\b(?:struct|enum|fn|const|static|type|trait|union|mod)\s+(?!fn\b|unsafe\b|extern\b)("
    + IDENT
    + r")|\bmacro_rules!\s*("
    + IDENT
    + r")"
)
MOD_DECL = re.compile(r"\bmod\s+(" + IDENT + r")\s*([;{])")
CFG_TEST = re.compile(r"#\[\s*cfg\s*\(\s*(?:all\s*\(\s*)?test\b")
USE_ITEM = re.compile(r"(?<![\w$])use\s+")
CODE_PATH = re.compile(r"(?<![\w:])\$?(" + IDENT + r"(?:\s*::\s*" + IDENT + r")+)")
VIS_IN = re.compile(r"\bpub\s*\(\s*in\s+[^)]*\)")
WORD = re.compile(r"(?<![\w.:])(" + IDENT + r")")


def item_end(text, i):
    """Index just past the item that starts at `i` (ends at `;` or its closing brace)."""
    depth, n = 0, len(text)
    while i < n:
        c = text[i]
        if c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
            if depth == 0 and c == "}":
                return i + 1
        elif c == ";" and depth == 0:
            return i + 1
        i += 1
    return n


def drop_test_items(text):
    """Blanks every item under a `#[cfg(test)]` attribute (the attribute included)."""
    while True:
        m = CFG_TEST.search(text)
        if not m:
            return text
        start = m.start()
        depth, i = 0, text.index("[", start)
        while True:
            if text[i] == "[":
                depth += 1
            elif text[i] == "]":
                depth -= 1
                if depth == 0:
                    break
            i += 1
        i += 1
        while True:  # further attributes on the same item
            k = len(text) - len(text[i:].lstrip())
            if text.startswith("#[", k):
                i = item_end(text, k + 1)
            else:
                break
        end = item_end(text, i)
        text = text[:start] + re.sub(r"[^\n]", " ", text[start:end]) + text[end:]


def brace_depths(text):
    """The brace depth before each character of `text`."""
    depths, d = [], 0
    for c in text:
        depths.append(d)
        if c == "{":
            d += 1
        elif c == "}":
            d -= 1
    return depths


class Module:
    """One module: a file, or an inline `mod x { ... }` block inside a file."""

    def __init__(self, path, file, parent, span=None):
        self.path = path  # tuple of names from the crate root
        self.file = file
        self.parent = parent
        self.span = span  # (start, end) inside the file's text for inline modules
        self.children = {}
        self.defs = set()
        self.imports = {}  # name -> (module, raw path segments)
        self.globs = []  # (module, raw path segments)


class Crate:
    """The module tree of one root file and the stripped text of its files."""

    def __init__(self, root_file):
        root_file = os.path.normpath(root_file)
        self.texts = {}
        self.root = Module((), root_file, None)
        self.modules = []
        self.load(self.root, mod_rs=True)

    def text(self, file):
        if file not in self.texts:
            with open(file, encoding="utf-8") as f:
                self.texts[file] = drop_test_items(VIS_IN.sub(lambda m: " " * len(m.group(0)), strip(f.read())))
        return self.texts[file]

    def load(self, module, mod_rs):
        """Reads a file-backed module and everything it declares."""
        text = self.text(module.file)
        self.scan(module, text, 0, len(text), 0, self.child_dir(module.file, mod_rs))

    @staticmethod
    def child_dir(file, mod_rs):
        d = os.path.dirname(file)
        return d if mod_rs else os.path.join(d, os.path.splitext(os.path.basename(file))[0])

    def scan(self, module, text, start, end, depth, child_dir):
        """Fills `module` from text[start:end], whose items sit at brace depth `depth`."""
        self.modules.append(module)
        depths = brace_depths(text)
        i = start
        while i < end:
            m = MOD_DECL.search(text, i, end)
            if not m:
                break
            i = m.end()
            if depths[m.start()] != depth:
                continue
            name = m.group(1)
            if m.group(2) == "{":
                close = item_end(text, m.end() - 1)
                child = Module(module.path + (name,), module.file, module, (m.end(), close - 1))
                module.children[name] = child
                self.scan(child, text, m.end(), close - 1, depth + 1, os.path.join(child_dir, name))
                i = close
            else:
                attr = self.path_attribute(module.file, m.start())
                if attr:
                    file = os.path.normpath(os.path.join(os.path.dirname(module.file), attr))
                    is_mod_rs = os.path.basename(file) == "mod.rs"
                else:
                    file = os.path.normpath(os.path.join(child_dir, name + ".rs"))
                    is_mod_rs = False
                    if not os.path.exists(file):
                        file, is_mod_rs = os.path.normpath(os.path.join(child_dir, name, "mod.rs")), True
                if not os.path.exists(file):
                    continue
                child = Module(module.path + (name,), file, module)
                module.children[name] = child
                self.load(child, is_mod_rs)
        for m in ITEM_DEF.finditer(text, start, end):
            if depths[m.start()] == depth:
                module.defs.add(m.group(1) or m.group(2))
        module.defs.difference_update(module.children)

    @staticmethod
    def path_attribute(file, pos):
        """The `#[path = "..."]` on the `mod` declared at `pos`, read from the unstripped
        file (stripping blanks the attribute's string), or None."""
        with open(file, encoding="utf-8") as f:
            lines = f.read()[:pos].split("\n")
        for line in reversed(lines):
            line = line.strip()
            m = re.search(r'#\[\s*path\s*=\s*"([^"]*)"\s*\]', line)
            if m:
                return m.group(1)
            if line and not line.startswith("#[") and not re.fullmatch(r"(pub(\([^)]*\))?\s*)?", line):
                return None
        return None

    def module_at(self, file, pos):
        """The innermost module of `file` whose text holds position `pos`."""
        best = None
        for mod in self.modules:
            if mod.file != file:
                continue
            if mod.span is None or mod.span[0] <= pos < mod.span[1]:
                if best is None or len(mod.path) > len(best.path):
                    best = mod
        return best


def parse_use_tree(src):
    """Expands the text of one use tree into (segments, alias) pairs; `*` is a segment."""
    tokens = re.findall(IDENT + r"|::|[{},*]", src)
    out, pos = [], 0

    def tree(prefix):
        nonlocal pos
        segs = list(prefix)
        while pos < len(tokens):
            t = tokens[pos]
            if t == "{":
                pos += 1
                while pos < len(tokens) and tokens[pos] != "}":
                    tree(segs)
                    if pos < len(tokens) and tokens[pos] == ",":
                        pos += 1
                pos += 1
                return
            if t == "*":
                pos += 1
                out.append((segs + ["*"], None))
                return
            if t == "::":
                pos += 1
                continue
            if t in (",", "}"):
                break
            if t == "as":
                pos += 1
                alias = tokens[pos] if pos < len(tokens) else None
                pos += 1
                out.append((segs, alias))
                return
            segs.append(t)
            pos += 1
        if segs != list(prefix):
            out.append((segs, None))

    if src.strip().startswith("::"):
        return []  # an extern crate path
    tree([])
    return out


class Resolver:
    """Absolute paths and the file behind each name, over one crate."""

    def __init__(self, crate):
        self.crate = crate

    def absolute(self, module, segs):
        """The module to start from and the remaining segments, or None for an outside path."""
        if not segs:
            return None
        first = segs[0]
        if first == "crate":
            return self.crate.root, segs[1:]
        if first == "self":
            return module, segs[1:]
        if first == "super":
            m, rest = module, list(segs)
            while rest and rest[0] == "super":
                m, rest = (m.parent or m), rest[1:]
            if rest and rest[0] == "self":
                rest = rest[1:]
            return m, rest
        if first in module.children or first in module.defs:
            return module, segs
        if first in module.imports:
            return "alias", (module, segs)
        return None

    def follow(self, module, segs, through_alias, from_module):
        """Where a path starts: through an imported name (`through_alias(module, path)`
        with the import's target in front), or at a module (`from_module(module, rest)`);
        None for a path from outside the crate."""
        start = self.absolute(module, segs)
        if start is None:
            return None
        if start[0] == "alias":
            mod, segs = start[1]
            src_mod, target = mod.imports[segs[0]]
            return through_alias(src_mod, list(target) + list(segs[1:]))
        return from_module(*start)

    def resolve(self, module, segs, seen=None):
        """(file, is_module) that a path names, or None if it points outside the crate."""
        seen = set() if seen is None else seen
        key = (module.path, tuple(segs))
        if key in seen:
            return None
        seen.add(key)
        return self.follow(module, segs, lambda m, s: self.resolve(m, s, seen),
                           lambda m, rest: self.walk(m, rest, seen))

    def walk(self, m, rest, seen):
        """Down the child modules of m that `rest` names, then the item it names."""
        while rest and rest[0] in m.children:
            m, rest = m.children[rest[0]], rest[1:]
        if not rest:
            return m.file, True
        return self.lookup(m, rest, seen)

    def lookup(self, m, rest, seen):
        """The file behind name rest[0] inside module m; None if it comes from outside
        the crate. A name m neither defines nor imports counts as m's own (an item made
        by a macro, say)."""
        name = rest[0]
        if name in m.defs:
            return m.file, False
        if name in m.imports:
            src_mod, target = m.imports[name]
            return self.resolve(src_mod, list(target) + list(rest[1:]), seen)
        for src_mod, target in m.globs:
            inner = self.module_of_file_path(src_mod, target, set())
            if inner is not None and self.defines(inner, name, set()):
                return self.walk(inner, rest, seen)
        return m.file, False

    def module_of_file_path(self, module, segs, seen):
        """The Module a path that names a module leads to."""
        return self.follow(module, segs, lambda m, s: self.module_of_file_path(m, s, seen),
                           lambda m, rest: self.module_down(m, rest, seen))

    def module_down(self, m, rest, seen):
        """The Module reached from m down the child modules `rest` names."""
        while rest and rest[0] in m.children:
            m, rest = m.children[rest[0]], rest[1:]
        if rest and rest[0] in m.imports:
            src_mod, target = m.imports[rest[0]]
            key = ("mod", m.path, tuple(rest))
            if key in seen:
                return None
            seen.add(key)
            return self.module_of_file_path(src_mod, list(target) + list(rest[1:]), seen)
        return None if rest else m

    def defines(self, m, name, seen):
        """Whether `name` is visible in module m (defined, imported, or through a glob)."""
        if m.path in seen:
            return False
        seen.add(m.path)
        if name in m.defs or name in m.imports or name in m.children:
            return True
        for src_mod, target in m.globs:
            inner = self.module_of_file_path(src_mod, target, set())
            if inner and self.defines(inner, name, seen):
                return True
        return False

    def names(self, m, seen=None):
        """Every name visible in module m."""
        seen = set() if seen is None else seen
        if m.path in seen:
            return set()
        seen.add(m.path)
        out = set(m.defs) | set(m.imports) | set(m.children)
        for src_mod, target in m.globs:
            inner = self.module_of_file_path(src_mod, target, set())
            if inner:
                out |= self.names(inner, seen)
        return out


def use_items(text):
    """Yields (position, tree text) for every `use` item in stripped text."""
    for m in USE_ITEM.finditer(text):
        end = item_end(text, m.end())
        yield m.start(), text[m.end():end].rstrip(";")


def collect_imports(crate):
    """Fills each module's imports and globs from the `use` items at its own level."""
    uses = []  # (module, position, segments, alias)
    for file, text in crate.texts.items():
        depths = brace_depths(text)
        for pos, tree in use_items(text):
            module = crate.module_at(file, pos)
            if module is None:
                continue
            at_level = depths[pos] == (0 if module.span is None else brace_depths(text)[module.span[0]])
            for segs, alias in parse_use_tree(tree):
                if segs and segs[-1] == "self":
                    segs = segs[:-1]
                if not segs:
                    continue
                uses.append((module, pos, segs, alias))
                if not at_level:
                    continue
                if segs[-1] == "*":
                    module.globs.append((module, segs[:-1]))
                else:
                    module.imports[alias or segs[-1]] = (module, segs)
    return uses


def file_edges(crate):
    """{file: {file: set(names)}}: what each file of the crate uses of the others."""
    res = Resolver(crate)
    uses = collect_imports(crate)
    edges = {f: {} for f in crate.texts}

    def add(src, hit, name):
        if hit and hit[0] != src:
            edges[src].setdefault(hit[0], set()).add(name)

    glob_scopes = []
    for module, _pos, segs, _alias in uses:
        if segs[-1] == "*":
            target = res.module_of_file_path(module, segs[:-1], set())
            if target is not None:
                glob_scopes.append((module, target))
            continue
        hit = res.resolve(module, segs)
        if hit and not hit[1]:
            add(module.file, hit, "::".join(segs))
    for file, text in crate.texts.items():
        code = text
        for pos, tree in use_items(text):
            code = code[:pos] + " " * (len(tree) + 4) + code[pos + len(tree) + 4:]
        for m in CODE_PATH.finditer(code):
            segs = re.split(r"\s*::\s*", m.group(1))
            module = crate.module_at(file, m.start())
            if module is None:
                continue
            hit = res.resolve(module, segs)
            if hit and not (hit[1] and len(segs) == 1):
                add(file, hit, "::".join(segs))
    for module, target in glob_scopes:
        visible = res.names(target)
        text = crate.texts[module.file]
        start, end = module.span or (0, len(text))
        for m in WORD.finditer(text, start, end):
            name = m.group(1)
            if name in visible and crate.module_at(module.file, m.start()) is module:
                hit = res.lookup(target, [name], set()) if name not in target.children else (target.children[name].file, True)
                if hit and not hit[1]:
                    add(module.file, hit, name)
    return edges


def roots(src):
    """The root files of a crate's src directory."""
    out = [os.path.join(src, f) for f in ("lib.rs", "main.rs") if os.path.exists(os.path.join(src, f))]
    out += sorted(glob.glob(os.path.join(src, "bin", "*.rs")))
    return out


def circles(edges):
    """Strongly connected sets of more than one file (Tarjan), each sorted."""
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(edges.get(v, {})):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    sys.setrecursionlimit(10000)
    for v in sorted(edges):
        if v not in index:
            visit(v)
    return sorted(out)


def crate_edges(src):
    """The merged file edges of every root of one src directory."""
    edges = {}
    for root in roots(src):
        for f, targets in file_edges(Crate(root)).items():
            for t, names in targets.items():
                edges.setdefault(f, {}).setdefault(t, set()).update(names)
            edges.setdefault(f, {})
    return edges


def report(dirs, out=sys.stdout):
    """Prints the circles of every directory; returns how many there are."""
    total, files = 0, 0
    for src in dirs:
        edges = crate_edges(src)
        files += len(edges)
        for comp in circles(edges):
            total += 1
            print(f"circle ({len(comp)} files): " + " ".join(comp), file=out)
            members = set(comp)
            for f in comp:
                for t in sorted(edges[f]):
                    if t in members:
                        names = sorted(edges[f][t])
                        shown = ", ".join(names[:4]) + (", ..." if len(names) > 4 else "")
                        print(f"  {f} -> {t}: {shown}", file=out)
    print(f"{total} import circle(s) in {files} files of {len(dirs)} crate(s)", file=out)
    return total


def main(argv):
    if any(a in ("-h", "--help") for a in argv):
        print(__doc__.strip().split("\n\n")[1])
        return 0
    here = os.path.dirname(os.path.abspath(__file__))
    dirs = argv or sorted(glob.glob(os.path.join(os.path.relpath(os.path.join(here, "..")), "crates", "*", "src")))
    dirs = [d for d in dirs if roots(d)]
    return 1 if report(dirs) else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
