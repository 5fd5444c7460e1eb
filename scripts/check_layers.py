#!/usr/bin/env python3
"""Checks the include graph between the folders of the tree: no folder of solver/, io/ or viz/
includes a folder that includes it back (directly or through others), and the top-level rooms
include only downwards (apps -> viz -> io -> solver). The compiler already refuses an upward
include between libraries (cmake/layers.cmake); this also sees the folders inside one.
Prints one line per violation and exits 1 if there is any."""
import pathlib
import re
import sys

ROOT = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent.parent)
ROOMS = ["solver", "io", "viz", "apps"]  # each may include only those before it (and itself)
ACYCLIC = ("solver", "io", "viz")  # rooms whose folders form no cycle
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def folder_of(path: str) -> str:
    return str(pathlib.PurePosixPath(path).parent)


def graph():
    edges = {}
    for room in ROOMS:
        for f in (ROOT / room).rglob("*"):
            if f.suffix not in (".hpp", ".cpp"):
                continue
            src = folder_of(f.relative_to(ROOT).as_posix())
            for inc in INCLUDE.findall(f.read_text(errors="replace")):
                if inc.split("/")[0] not in ROOMS:
                    continue
                dst = folder_of(inc)
                if dst != src:
                    edges.setdefault(src, {}).setdefault(dst, []).append(
                        f"{f.relative_to(ROOT)} -> {inc}")
    return edges


def cycles(edges):
    """Strongly connected components with more than one folder (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in edges.get(v, {}):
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

    for v in list(edges):
        if v not in index:
            visit(v)
    return out


def main():
    edges = graph()
    problems = []
    for src, dsts in edges.items():
        for dst, where in dsts.items():
            if ROOMS.index(dst.split("/")[0]) > ROOMS.index(src.split("/")[0]):
                problems.append(f"{where[0]}: {src} may not include {dst} (rooms: "
                                + " <- ".join(ROOMS) + ")")
    acyclic = {s: {d: w for d, w in ds.items() if d.split("/")[0] in ACYCLIC}
               for s, ds in edges.items() if s.split("/")[0] in ACYCLIC}
    for comp in cycles(acyclic):
        inside = [w for s in comp for d, ws in edges.get(s, {}).items() if d in comp for w in ws[:1]]
        problems.append("folders include each other: " + ", ".join(comp) + " (" +
                        "; ".join(inside) + ")")
    for p in problems:
        print(p)
    if problems:
        return 1
    print("layers: %d folders, no cycle, no upward include" % len(edges))
    return 0


if __name__ == "__main__":
    sys.exit(main())
