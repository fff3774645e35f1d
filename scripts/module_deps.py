#!/usr/bin/env python3
"""Module dependency graph of a crate's source tree, one node per file; fails on a cycle.

    scripts/module_deps.py [SRC_DIR]      (default harness/src)

Every `crate::…`, `super::…`, `self::…` and `child::…` path (a child module named relative
to the file) outside comments, in `use` lines and inline paths, test modules included, is
resolved to the longest module prefix that is a file; `mod` declarations are not
dependencies. Prints the edges, then every cycle (strongly connected set of more than one
file), and exits 1 if there is one.

With `--harness-layers` it also checks the layering of curvdem-harness: every edge goes from
a higher layer to a lower one (the suite `cases` > a case's `mod.rs` > its code runners >
its `spec.rs` > `codes` > the shared modules, which may use each other), so a runner uses
neither another runner nor its case's `mod.rs`, and nothing below a case knows another case.
"""

import os
import re
import sys

PATH = re.compile(r"\b(crate|super|self)((?:::[A-Za-z_][A-Za-z0-9_]*)*)(::)?")
INLINE_MOD = re.compile(r"^\s*(pub(\([^)]*\))?\s+)?mod\s+\w+\s*\{")


def module_of(root, file):
    rel = os.path.relpath(file, root)[:-3].split(os.sep)
    if rel[-1] in ("lib", "main", "mod"):
        rel = rel[:-1]
    return tuple(rel)


def strip_comment(line):
    out, in_str, i = [], False, 0
    while i < len(line):
        c = line[i]
        if c == '"' and (i == 0 or line[i - 1] != "\\"):
            in_str = not in_str
        if not in_str and line.startswith("//", i):
            break
        out.append(c)
        i += 1
    return "".join(out)


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    layers = "--harness-layers" in sys.argv
    root = args[0] if args else "harness/src"
    files = {}
    for d, _, names in os.walk(root):
        for n in names:
            if n.endswith(".rs"):
                p = os.path.join(d, n)
                files[module_of(root, p)] = p
    edges = {m: set() for m in files}
    for mod, path in files.items():
        children = [m[-1] for m in files if len(m) == len(mod) + 1 and m[: len(mod)] == mod]
        child_path = re.compile(r"(?<![\w:])(" + "|".join(children) + r")((?:::[A-Za-z_][A-Za-z0-9_]*)*)::") if children else None
        inline = False
        for raw in open(path, encoding="utf-8"):
            if INLINE_MOD.match(raw):
                inline = True  # `super` now names this file's module (test modules)
            line = strip_comment(raw)
            refs = PATH.findall(line)
            if child_path and not re.match(r"\s*(pub(\([^)]*\))?\s+)?mod\s", line):
                refs += [("self", "::" + c + t, "::") for c, t in child_path.findall(line)]
            for head, tail, more in refs:
                if not tail and not more:
                    continue  # `pub(crate)`, `pub(super)`, a bare word
                segs = [s for s in tail.split("::") if s]
                if head == "crate":
                    target = []
                else:
                    base = list(mod)
                    ups = 1 if head == "super" else 0
                    if inline and ups:
                        ups -= 1
                    while segs and segs[0] == "super":
                        ups += 1
                        segs = segs[1:]
                    target = base[: len(base) - ups] if ups else base
                full = list(target) + segs
                while tuple(full) not in files:
                    full = full[:-1]
                dep = tuple(full)
                if dep != mod:
                    edges[mod].add(dep)
    name = lambda m: "::".join(("crate",) + m)
    for m in sorted(edges):
        for d in sorted(edges[m]):
            print(f"{name(m)} -> {name(d)}")
    # Tarjan's strongly connected components
    index, low, stack, on, sccs, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in edges[v]:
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
                sccs.append(sorted(comp))

    sys.setrecursionlimit(10000)
    for v in sorted(edges):
        if v not in index:
            visit(v)
    print(f"{len(files)} files, {sum(len(e) for e in edges.values())} edges, {len(sccs)} cycles")
    for c in sccs:
        print("cycle: " + ", ".join(name(m) for m in c))
    bad = []
    if layers:
        def layer(m):
            if m == ("cases",):
                return 5
            if m[:1] == ("cases",):
                return 4 if len(m) == 2 else 2 if m[2] == "spec" else 3
            if m[:1] == ("codes",):
                return 1
            return 0
        for m in sorted(edges):
            for d in sorted(edges[m]):
                same_case = m[:2] == d[:2] or m == ("cases",) or d[:1] != ("cases",)
                if not (layer(m) > layer(d) or layer(m) == layer(d) == 0) or not same_case:
                    bad.append(f"{name(m)} -> {name(d)}")
        print(f"layering: {len(bad)} edges against it")
        for b in bad:
            print("against the layering: " + b)
    return 1 if sccs or bad else 0


if __name__ == "__main__":
    sys.exit(main())
