"""What every figure script of cases/plots shares: the title and file of a figure, the command line
`SCRIPT RUN_DIR [--title TEXT] [--scene SCENE.toml]` (the runner calls each script so after a run),
and the rules for curves of particle means: no value where no particle is, and spreads that stay
inside the quantity's physical range."""
import argparse
import pathlib
import textwrap
import tomllib

import numpy as np

TITLE_WIDTH = 90  # characters per title line at the figures' width (two lines at most)


def description(scene_file):
    """The first sentence of the comment a scene file starts with ('' when it starts without one)."""
    try:
        lines = pathlib.Path(scene_file).read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError):
        return ""
    text = []
    for line in lines:
        if not line.startswith("#"):
            break
        text.append(line.lstrip("#").strip())
    words = " ".join(text)
    end = words.find(". ")
    return words[:end + 1] if end >= 0 else words


def title_of(run_dir, title="", scene_file=None, what=""):
    """`title` if given; else what the scene says it is (the first sentence of its leading comment)
    over which scene and run folder it is, so that the figure names the scene it shows, not just the
    folder it lies in."""
    if title:
        return title
    copy = run_dir / "scene.toml"  # the scene as run, which kiln-particles copies into the run folder
    about = description(scene_file or copy)
    which = (f"{what}: " if what else "") + \
        (f"scene {pathlib.Path(scene_file).parent.name}/{pathlib.Path(scene_file).name}, " if scene_file else "") + \
        f"run folder {run_dir.name}"
    head = textwrap.wrap(textwrap.shorten(about, 2 * TITLE_WIDTH - 20, placeholder=" ..."), TITLE_WIDTH) if about else []
    return "\n".join(head + [which])


def save(fig, run_dir, name, title, scene_file=None, what=""):
    """Titles the figure (title_of; `what` says what it shows) and writes RUN_DIR/name."""
    text = title_of(run_dir, title, scene_file, what)
    fig.suptitle(text, fontsize=10 if "\n" in text else 12)
    out = run_dir / name
    fig.savefig(out, dpi=120)
    return out


def main(doc, plot):
    """Parses RUN_DIR, --title and --scene, calls plot(run_dir, title, scene) and prints the file it wrote."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("run_dir", type=pathlib.Path)
    parser.add_argument("--title", default="")
    parser.add_argument("--scene", type=pathlib.Path, help="the scene file as given to the runner (for the title)")
    args = parser.parse_args()
    print(plot(args.run_dir, args.title, args.scene))


def scene(run_dir):
    """The scene as run (RUN_DIR/scene.toml, copied there by kiln-particles), or {} when it is not there."""
    try:
        with open(run_dir / "scene.toml", "rb") as f:
            return tomllib.load(f)
    except (OSError, tomllib.TOMLDecodeError):
        return {}


def scene_mode(run_dir):
    return scene(run_dir).get("run", {}).get("mode")


def has_drying(run_dir):
    """Whether the scene dries its particles ([drying] with a model other than "none"); without a
    scene.toml the figures show everything."""
    data = scene(run_dir)
    if not data:
        return True
    drying = data.get("drying")
    return isinstance(drying, dict) and drying.get("model", "none") != "none"


def where_particles(values, count):
    """`values` as floats with NaN where `count` is 0: a mean over no particle is no value (the
    processes write 0 there), and a curve must not drop to it."""
    out = np.asarray(values, dtype=float).copy()
    out[np.asarray(count) <= 0] = np.nan
    return out


def shade(ax, t, mean, std, colour, label, low=-np.inf, high=np.inf):
    """The mean as a line and mean +- 1 std as a band clipped to the quantity's range [low, high]
    (moisture cannot be below 0, a temperature below 0 K)."""
    ax.plot(t, mean, color=colour, label=label)
    std = np.nan_to_num(np.asarray(std, dtype=float))
    if np.any(std > 0):
        ax.fill_between(t, np.clip(mean - std, low, high), np.clip(mean + std, low, high), color=colour, alpha=0.25,
                        linewidth=0, label=f"{label} +- 1 std")
