#!/usr/bin/python3
"""Writes a variant of a coke_silo scene: another inlet speed, inlet temperature, end time, coupling
scheme or coupling interval. Used by sweep.py and bench/coupled/coupled_bench.py.

    /usr/bin/python3 cases/coke_silo/variant.py SCENE.toml OUT.toml [--velocity 120] [--temperature 453]
        [--end-time 30] [--scheme serial] [--window 0.05]

--velocity is the seed's inlet speed U (zhou-2025-coke-silo-cfd-dem.txt, 90-120 m/s): every inlet
patch of the scene carries U / eps_face (the comment `# U / eps = ...` on its normal_velocity_m_s
line names eps), so the inflow stays rho U A as in the seed (README.md, "Inlet flow"). Relative paths
(positions_file) are made absolute so the variant runs from any folder.
"""
import argparse
import pathlib
import re


def make_variant(scene, out, velocity=None, temperature=None, end_time=None, scheme=None, window=None):
    scene = pathlib.Path(scene).resolve()
    text = scene.read_text(encoding="utf-8")
    m = re.search(r'positions_file = "([^"]+)"', text)
    if m and not pathlib.Path(m.group(1)).is_absolute():
        text = text.replace(m.group(0), f'positions_file = "{(scene.parent / m.group(1)).resolve()}"')
    if velocity is not None:
        def repl(mm):
            eps = float(mm.group(2))
            return f"normal_velocity_m_s = {velocity / eps:.6g}{mm.group(1)}{eps:.6g}"
        text, n = re.subn(r"normal_velocity_m_s = [0-9.eE+-]+(\s*# U / eps, eps = )([0-9.]+)", repl, text)
        if n == 0:
            raise SystemExit(f"{scene}: no inlet line with '# U / eps, eps = ...'")
    if temperature is not None:
        # inlet temperatures only: the lines after a normal_velocity_m_s line
        text = re.sub(r"(normal_velocity_m_s = [^\n]*\ntemperature_K = )[0-9.]+", rf"\g<1>{temperature:g}", text)
    if end_time is not None:
        text = re.sub(r"(?m)^end_time_s = [0-9.eE+-]+", f"end_time_s = {end_time:g}", text, count=1)
    if scheme is not None:
        text = re.sub(r'(?m)^scheme = "[a-z]+"', f'scheme = "{scheme}"', text, count=1)
    if window is not None:
        text = re.sub(r"(?m)^window_s = [0-9.eE+-]+", f"window_s = {window:g}", text, count=1)
    out = pathlib.Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text, encoding="utf-8")
    return out


def main():
    a = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    a.add_argument("scene")
    a.add_argument("out")
    a.add_argument("--velocity", type=float)
    a.add_argument("--temperature", type=float)
    a.add_argument("--end-time", type=float)
    a.add_argument("--scheme", choices=["serial", "parallel"])
    a.add_argument("--window", type=float)
    o = a.parse_args()
    make_variant(o.scene, o.out, o.velocity, o.temperature, o.end_time, o.scheme, o.window)


if __name__ == "__main__":
    main()
