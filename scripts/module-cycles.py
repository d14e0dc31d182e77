#!/usr/bin/env python3
"""Import loops between the modules of each crate: which modules name which (`use` lines and
paths in code, through `crate::`, `super::` and `self::`), and every cycle that makes.

    python3 scripts/module-cycles.py            # every crate under crates/
    python3 scripts/module-cycles.py --verbose  # and each module's arrows

A module's `mod child;` declaration and its re-exports of the child's items (`pub use
child::Item;`, its facade) are not arrows; using the child's items in its own code is. An item
a parent defines or re-exports (`crate::Thing`, `super::Thing`) is an arrow to the parent, so a
child that takes an item from its parent loops with it where the parent uses the child. Test modules (`#[cfg(test)] mod tests`, files named
tests.rs or *_tests.rs) are left out: a test may look anywhere. Exits 1 when a cycle is found.
"""

import re
import sys
from pathlib import Path

PATH = re.compile(r"\b(crate|super|self)((?:::[A-Za-z_][A-Za-z0-9_]*)+)")
USE_GROUP = re.compile(r"\buse\s+(crate|super|self)::\{([^;]*)\};", re.S)


def modules(src: Path) -> dict:
    """Module path (a tuple, () for the root) → its file, for one crate's src folder."""
    found = {}
    for file in sorted(src.rglob("*.rs")):
        rel = file.relative_to(src).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] in ("lib", "main") and len(parts) == 1:
            parts = []
        elif parts[-1] == "mod":
            parts = parts[:-1]
        if parts and (parts[-1] == "tests" or parts[-1].endswith("_tests")):
            continue
        if "bin" in parts[:1] or "examples" in parts[:1]:
            continue
        found[tuple(parts)] = file
    return found


def without_tests(text: str) -> str:
    """The text before an inline `#[cfg(test)] mod tests {` block, comments dropped."""
    cut = re.search(r"#\[cfg\(test\)\]\s*mod\s+\w+\s*\{", text)
    if cut:
        text = text[: cut.start()]
    return "\n".join(line.split("//")[0] for line in text.splitlines())


def resolve(current: tuple, anchor: str, names: list, known: dict) -> tuple:
    """The deepest known module a path names, from `current`."""
    if anchor == "crate":
        base = ()
    elif anchor == "super":
        base = current[:-1]
        while names and names[0] == "super":
            base, names = base[:-1], names[1:]
    else:
        base = current
    target = base
    for name in names:
        if target + (name,) in known:
            target = target + (name,)
        else:
            break
    return target


def top_level(group: str) -> list:
    """The items of a `use` group, split at its own commas (not those of nested groups)."""
    items, depth, start = [], 0, 0
    for i, c in enumerate(group):
        depth += {"{": 1, "}": -1}.get(c, 0)
        if c == "," and depth == 0:
            items.append(group[start:i])
            start = i + 1
    return items + [group[start:]]


def arrows(current: tuple, text: str, known: dict) -> set:
    children = [m[-1] for m in known if len(m) == len(current) + 1 and m[:-1] == current]
    # A parent's re-exports of its children (`pub use child::Item;`) are its facade, not a use.
    facade = re.compile(r"^\s*pub(\([a-z]+\))?\s+use\s+(self::)?(" + "|".join(children) + r")::.*?;", re.M | re.S)
    if children:
        text = facade.sub("", text)
    out = set()
    for anchor, group in USE_GROUP.findall(text):
        for item in top_level(group):
            # `a::b::{c, d}` or `a::b as e`: the path before any inner group or rename.
            path = re.split(r"::\{|\s+as\s+", item.strip())[0]
            names = [n for n in path.split("::") if re.match(r"^[A-Za-z_]\w*$", n)]
            if names:
                out.add(resolve(current, anchor, names, known))
    for anchor, rest in PATH.findall(text):
        names = [n for n in rest.split("::") if n and n != "{"]
        out.add(resolve(current, anchor, names, known))
    # A child named without an anchor (`child::item`, `use child::{…}`).
    for child in children:
        if re.search(r"(?<![:\w])" + child + r"::", text):
            out.add(current + (child,))
    return {t for t in out if t != current}


def cycles(graph: dict) -> list:
    """Strongly connected components with more than one module (Tarjan)."""
    index, low, stack, on, found, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    sys.setrecursionlimit(10000)
    for v in graph:
        if v not in index:
            visit(v)
    return found


def name(module: tuple) -> str:
    return "::".join(module) or "(root)"


def main() -> int:
    verbose = "--verbose" in sys.argv
    root = Path(__file__).resolve().parent.parent
    total = 0
    for src in sorted(root.glob("crates/*/src")):
        known = modules(src)
        graph = {m: arrows(m, without_tests(f.read_text()), known) for m, f in known.items()}
        found = cycles(graph)
        total += len(found)
        print(f"{src.parent.name}: {len(known)} modules, {len(found)} cycle(s)")
        for component in found:
            print("  cycle: " + " ↔ ".join(name(m) for m in component))
            for m in component:
                inside = sorted(name(t) for t in graph[m] if t in component)
                print(f"    {name(m)} → {', '.join(inside)}")
        if verbose:
            for m in sorted(graph):
                print(f"  {name(m)} → {', '.join(sorted(name(t) for t in graph[m])) or '-'}")
    return 1 if total else 0


if __name__ == "__main__":
    sys.exit(main())
