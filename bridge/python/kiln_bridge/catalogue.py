"""The canonical field names (PROTOCOL.md section 5); foreign codes use exactly these."""
import json
import math
import pathlib

import numpy as np

from .errors import BridgeError, ErrorCode
from .wire import FieldRead, FieldSpec


def _load():
    """name: (components, unit, direction, range of every value: finite and within the interval).
    catalogue.json is printed from the C++ catalogue (kiln/bridge/fields.hpp) by kiln-bridge-catalogue;
    bridge/tests/message/check_catalogue_tables.py keeps it so."""
    with open(pathlib.Path(__file__).with_name("catalogue.json"), encoding="utf-8") as f:
        return {e["name"]: (e["components"], e["unit"], e["direction"], e["range"]) for e in json.load(f)}


CATALOGUE = _load()


class ValueRange:
    """An interval such as "[50, 1e4]" or "(0, 1e3]"; a value must also be finite."""

    def __init__(self, text="(-inf, inf)"):
        self.text = text
        lo, hi = text[1:-1].split(",")
        self.lowest, self.highest = float(lo), float(hi)
        self.lowest_open, self.highest_open = text[0] == "(", text[-1] == ")"

    def outside(self, values):
        """Index of the first value that is not finite or outside the interval, or None."""
        v = np.asarray(values).reshape(-1)
        ok = np.isfinite(v)
        ok &= v > self.lowest if self.lowest_open else v >= self.lowest
        ok &= v < self.highest if self.highest_open else v <= self.highest
        if ok.all():
            return None
        return int(np.flatnonzero(~ok)[0])

    def describe(self, unit):
        """The words of the C++ library (ValueRange::describe): "finite and in [50, 10000] K"."""
        u = "" if unit in ("", "1") else " " + unit
        low, high = math.isfinite(self.lowest), math.isfinite(self.highest)
        if low and high:
            return (f"finite and in {'(' if self.lowest_open else '['}{self.lowest:g}, {self.highest:g}"
                    f"{')' if self.highest_open else ']'}{u}")
        if low:
            return f"finite and {'>' if self.lowest_open else '>='} {self.lowest:g}{u}"
        if high:
            return f"finite and {'<' if self.highest_open else '<='} {self.highest:g}{u}"
        return "finite"


def value_range(name):
    """The range of a field's values: the catalogue's, or finite for a field not in it."""
    return ValueRange(CATALOGUE[name][3]) if name in CATALOGUE else ValueRange()


def check_values(spec, values, first_element, cells, window, what):
    """Raises BridgeError(BAD_VALUE) naming field, component, cell and value when one of `values`
    (elements first_element.. of the field) is not finite or outside its range (PROTOCOL.md 5)."""
    rng = value_range(spec.name)
    bad = rng.outside(values)
    if bad is None:
        return
    element = first_element + bad
    comps = max(spec.components, 1)
    name = spec.name if comps == 1 else f"{spec.name}[{'xyz'[element % 3] if comps == 3 else element % comps}]"
    raise BridgeError(ErrorCode.BAD_VALUE, "",
                      f"{what} {name} = {float(np.asarray(values).reshape(-1)[bad])!r} at {cells.describe(element // comps)} "
                      f"in window {window}, which must be {rng.describe(spec.unit)}")


def field(name):
    """The catalogue field `name` as a FieldSpec (ValueError listing the valid names)."""
    if name not in CATALOGUE:
        raise ValueError(f"'{name}' is not a catalogue field; valid: {', '.join(CATALOGUE)}")
    components, unit, _, _ = CATALOGUE[name]
    return FieldSpec(name, components, unit)


def fields(*names):
    return [field(n) for n in names]


def reads(*names, required=True):
    return [FieldRead(field(n), required) for n in names]
