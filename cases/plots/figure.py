"""What every figure script of cases/plots shares: the title and file of a figure, and the command line
`SCRIPT RUN_DIR [--title TEXT]` (the runner calls each script so after a run)."""
import argparse
import pathlib
import tomllib


def save(fig, run_dir, name, title):
    """Titles the figure (the run folder's name when `title` is empty) and writes RUN_DIR/name."""
    fig.suptitle(title or run_dir.name)
    out = run_dir / name
    fig.savefig(out, dpi=120)
    return out


def main(doc, plot):
    """Parses RUN_DIR and --title, calls plot(run_dir, title) and prints the file it wrote."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("run_dir", type=pathlib.Path)
    parser.add_argument("--title", default="")
    args = parser.parse_args()
    print(plot(args.run_dir, args.title))


def scene(run_dir):
    """The scene as run (RUN_DIR/scene.toml, copied there by kiln-particles), or {} when it is not there."""
    try:
        with open(run_dir / "scene.toml", "rb") as f:
            return tomllib.load(f)
    except (OSError, tomllib.TOMLDecodeError):
        return {}


def scene_mode(run_dir):
    return scene(run_dir).get("run", {}).get("mode")
