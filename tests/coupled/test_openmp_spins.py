#!/usr/bin/python3
"""The runner's choice of how long the solvers' OpenMP threads spin before they sleep
(cases/runner/kiln_run.py, set_openmp_spins): bounded spinning for serial-scheme coupled runs, none
for the parallel scheme and for single-process runs, and never over what the user has set.
Run: /usr/bin/python3 -m unittest -v test_openmp_spins   (from tests/coupled/)
"""
import os
import pathlib
import subprocess
import sys
import unittest
from unittest import mock

RUNNER = pathlib.Path(__file__).resolve().parents[2] / "cases" / "runner"
sys.path.insert(0, str(RUNNER))
import kiln_run  # noqa: E402


def spins_after(mode, data, env):
    with mock.patch.dict(os.environ, env, clear=True):
        kiln_run.set_openmp_spins(mode, data)
        return os.environ.get("GOMP_SPINCOUNT")


class OpenMPSpins(unittest.TestCase):
    def test_serial_scheme_spins_a_bounded_while(self):
        passive = {"OMP_WAIT_POLICY": "PASSIVE"}
        self.assertEqual(spins_after("coupled", {"coupling": {"scheme": "serial"}}, passive), kiln_run.SERIAL_SCHEME_SPINS)
        self.assertEqual(spins_after("coupled", {}, passive), kiln_run.SERIAL_SCHEME_SPINS)  # serial is the default
        self.assertEqual(spins_after("coupled", {"coupling": "not a table"}, passive), kiln_run.SERIAL_SCHEME_SPINS)
        self.assertLessEqual(int(kiln_run.SERIAL_SCHEME_SPINS), 100000)  # about 1 ms at most

    def test_parallel_scheme_and_one_process_runs_do_not_spin(self):
        passive = {"OMP_WAIT_POLICY": "passive"}
        self.assertIsNone(spins_after("coupled", {"coupling": {"scheme": "parallel"}}, passive))
        self.assertIsNone(spins_after("dem", {}, passive))
        self.assertIsNone(spins_after("prescribed_gas", {}, passive))

    def test_the_users_setting_is_kept(self):
        self.assertEqual(spins_after("coupled", {}, {"OMP_WAIT_POLICY": "passive", "GOMP_SPINCOUNT": "0"}), "0")
        self.assertIsNone(spins_after("coupled", {}, {"OMP_WAIT_POLICY": "active"}))  # spins as long as it likes

    def test_the_runner_sets_the_passive_policy_when_none_is_set(self):
        env = {k: v for k, v in os.environ.items() if k != "OMP_WAIT_POLICY"}
        code = "import os, kiln_run; print(os.environ['OMP_WAIT_POLICY'])"
        out = subprocess.run([sys.executable, "-c", code], env=env, cwd=RUNNER, capture_output=True, text=True, check=True)
        self.assertEqual(out.stdout.strip(), "passive")


if __name__ == "__main__":
    unittest.main()
