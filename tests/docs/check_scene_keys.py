#!/usr/bin/python3
"""Fails when a shipped scene uses a key that the documentation does not mention.

Every key of every cases/**/*.toml must appear in backticks in one of docs/*.md, so that a user
reading a scene can look each key up (docs/scenes.md and the component pages).
"""
import pathlib
import re
import sys
import tomllib

root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
documented = set()
for page in (root / "docs").glob("*.md"):
    text = re.sub(r"^```.*?^```", "", page.read_text(), flags=re.S | re.M)  # fenced blocks are examples
    for span in re.findall(r"`([^`]+)`", text):  # `key`, `[table]`, `[[a.b]]`, `x = 1`
        documented |= set(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", span))


def keys(table, prefix=""):
    for key, value in table.items():
        yield prefix + key, key
        if isinstance(value, dict):
            yield from keys(value, f"{prefix}{key}.")
        elif isinstance(value, list) and value and all(isinstance(v, dict) for v in value):
            for item in value:
                yield from keys(item, f"{prefix}{key}[].")


missing = []
scenes = sorted((root / "cases").rglob("*.toml"))
for scene in scenes:
    with open(scene, "rb") as f:
        data = tomllib.load(f)
    for path, key in keys(data):
        if key not in documented:
            missing.append(f"{scene.relative_to(root)}: '{path}' is not documented in docs/*.md")
if missing:
    print("\n".join(sorted(set(missing))))
    sys.exit(1)
print(f"all keys of {len(scenes)} scenes are documented")
