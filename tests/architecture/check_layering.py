#!/usr/bin/python3
"""Fails when an #include crosses the architecture's lines (docs/developing.md, "Layout and layering").

fluid/ must not include particles/ and the reverse; bridge/ knows neither solver; common/ knows
none of the three. Includes are recognised by the folder they reach: a quoted include that names
another component's folder or one of its source areas.

Inside particles/src and fluid/src the areas (dem/, contact/, solver/, ...) must form layers: an
area's includes may not lead back to itself through other areas (no back-arrow, no cycle). The
check prints each solver's layers, lowest first, so docs/developing.md can be compared with them.
"""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
forbidden = {
    "common": ["bridge", "particles", "fluid"],
    "bridge": ["particles", "fluid"],
    "particles": ["fluid"],
    "fluid": ["particles"],
}
include = re.compile(r'^\s*#\s*include\s*[<"]([^">]+)[">]')


def areas(component):
    """Source areas of a solver (particles/src/drying -> 'drying/'), so that an include like
    "drying/x.hpp" from fluid/ is caught even without the component prefix."""
    src = root / component / "src"
    return [p.name + "/" for p in src.iterdir() if p.is_dir()] if src.is_dir() else []


problems = []
for component, banned in forbidden.items():
    own_areas = set(areas(component))
    banned_prefixes = []
    for b in banned:
        banned_prefixes += [b + "/", f"kiln/{b}/"]
        banned_prefixes += [a for a in areas(b) if a not in own_areas]
    for path in (root / component).rglob("*"):
        if path.suffix not in {".hpp", ".cpp", ".h", ".c", ".inc"}:
            continue
        for n, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            m = include.match(line)
            if m and any(m.group(1).startswith(p) for p in banned_prefixes):
                problems.append(f"{path.relative_to(root)}:{n}: {component}/ must not include '{m.group(1)}'")



def area_graph(component):
    """{area: {area it includes: first 'file:line' doing so}} over <component>/src."""
    src = root / component / "src"
    names = {p.name for p in src.iterdir() if p.is_dir()}
    graph = {a: {} for a in names}
    for path in src.rglob("*"):
        if path.suffix not in {".hpp", ".cpp", ".h", ".inc"}:
            continue
        own = path.relative_to(src).parts[0]
        for n, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            m = include.match(line)
            target = m.group(1).split("/")[0] if m and "/" in m.group(1) else None
            if target in names and target != own:
                graph[own].setdefault(target, f"{path.relative_to(root)}:{n}")
    return graph


def layers(component, graph):
    """The areas in layers (each includes only lower ones), or problems naming a cycle's arrows."""
    placed, result, left = set(), [], set(graph)
    while left:
        ready = sorted(a for a in left if set(graph[a]) <= placed)
        if not ready:
            cycle = cycle_in(graph, left)
            arrows = [f"{a} -> {b} ({graph[a][b]})" for a, b in zip(cycle, cycle[1:])]
            return None, [f"{component}/src: the areas {' -> '.join(cycle)} include each other in a circle "
                          f"(a back-arrow): " + "; ".join(arrows)]
        result.append(ready)
        placed |= set(ready)
        left -= set(ready)
    return result, []


def cycle_in(graph, nodes):
    """One cycle among nodes (each has an arrow to another of them), as a closed list."""
    path, seen = [], {}
    node = sorted(nodes)[0]
    while node not in seen:
        seen[node] = len(path)
        path.append(node)
        node = sorted(b for b in graph[node] if b in nodes)[0]
    return path[seen[node]:] + [node]


summary = []
for component in ("particles", "fluid"):
    order, found = layers(component, area_graph(component))
    problems += found
    if order:
        summary.append(f"{component}/src layers, lowest first: " + " | ".join(", ".join(layer) for layer in order))

if problems:
    print("\n".join(problems))
    sys.exit(1)
print(f"layering ok: {', '.join(forbidden)}")
print("\n".join(summary))
