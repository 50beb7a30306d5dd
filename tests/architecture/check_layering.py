#!/usr/bin/python3
"""Fails when an #include crosses the architecture's lines (docs/developing.md, "Layout and layering").

fluid/ must not include particles/ and the reverse; bridge/ knows neither solver; common/ knows
none of the three. Includes are recognised by the folder they reach: a quoted include that names
another component's folder or one of its source areas.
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

if problems:
    print("\n".join(problems))
    sys.exit(1)
print(f"layering ok: {', '.join(forbidden)}")
