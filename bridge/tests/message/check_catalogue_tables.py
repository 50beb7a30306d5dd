"""The field catalogue has one source, kiln/bridge/fields.hpp; PROTOCOL.md section 5 (which foreign
codes read) and python/kiln_bridge/catalogue.json (which the Python client loads) hold copies of it.
This test fails when a copy is not what kiln-bridge-catalogue prints from the source.

usage: check_catalogue_tables.py KILN_BRIDGE_CATALOGUE BRIDGE_SOURCE_DIR
"""
import json
import pathlib
import subprocess
import sys
import unittest

TOOL, BRIDGE = sys.argv[1], pathlib.Path(sys.argv[2])


def printed(what):
    return subprocess.run([TOOL, what], check=True, capture_output=True, text=True, encoding="utf-8").stdout


class CatalogueCopies(unittest.TestCase):
    def test_protocol_table_is_the_printed_one(self):
        table = printed("markdown").splitlines()
        protocol = (BRIDGE / "PROTOCOL.md").read_text(encoding="utf-8").splitlines()
        start = protocol.index(table[0]) if table[0] in protocol else -1
        self.assertGreaterEqual(start, 0, "PROTOCOL.md has no catalogue table header")
        self.assertEqual(protocol[start:start + len(table)], table,
                         f"PROTOCOL.md section 5 differs from `{TOOL} markdown`: paste its rows there")
        after = protocol[start + len(table)] if start + len(table) < len(protocol) else ""
        self.assertFalse(after.startswith("|"), f"PROTOCOL.md has a row the catalogue lacks: {after}")

    def test_python_table_is_the_printed_one(self):
        file = BRIDGE / "python" / "kiln_bridge" / "catalogue.json"
        self.assertEqual(file.read_text(encoding="utf-8"), printed("json"),
                         f"{file} differs: run `{TOOL} json > {file}`")

    def test_python_client_reads_the_table(self):
        sys.path.insert(0, str(BRIDGE / "python"))
        from kiln_bridge import catalogue  # noqa: E402 (after the path)
        rows = json.loads(printed("json"))
        self.assertEqual(list(catalogue.CATALOGUE), [r["name"] for r in rows])
        for r in rows:
            self.assertEqual(catalogue.CATALOGUE[r["name"]], (r["components"], r["unit"], r["direction"], r["range"]))
            self.assertEqual(catalogue.field(r["name"]).components, r["components"])


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
