"""Tests of the kinoplan Python module (run by python/kinoplan_test.sh).

    kinoplan_test.py PLAN_TOOL EXAMPLE_SCRIPT

PLAN_TOOL is //tools:plan: the module must give the tool's result for the
same seed (result.json equal apart from timings, the cost bit for bit).
"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import kinoplan

PLAN_TOOL = EXAMPLE = None
TIMING_KEYS = ("planning_time_s", "timing")


def without_timings(j):
    j = {k: v for k, v in j.items() if k not in TIMING_KEYS}
    if "refinement" in j:
        j["refinement"] = {k: v for k, v in j["refinement"].items() if k != "time_s"}
    return j


def run_tool(args):
    return subprocess.run([PLAN_TOOL] + args, capture_output=True, text=True)


class SameAsTheTool(unittest.TestCase):
    def check(self, name, planner, samples, seed, refine):
        scenario = kinoplan.load_scenario(f"data/scenarios/{name}.json")
        r = kinoplan.plan(scenario, planner=planner, samples=samples, seed=seed, refine=refine)
        with tempfile.TemporaryDirectory() as out:
            p = run_tool([f"--scenario=data/scenarios/{name}.json", f"--planner={planner}",
                          f"--samples={samples}", f"--seed={seed}", f"--refine={str(refine).lower()}",
                          f"--out={out}"])
            self.assertEqual(p.returncode, 0, p.stderr)
            with open(os.path.join(out, "result.json")) as f:
                tool = json.load(f)
        self.assertEqual(r.cost, tool["cost"])  # bit for bit
        self.assertEqual(without_timings(r.result), without_timings(tool))
        self.assertEqual(r.solution_check, "ok")
        self.assertEqual(list(r.t), tool["solution"]["t"])

    def test_double_integrator(self):
        self.check("di_forest", "fmt_pff", 1000, 1, True)
        self.check("di_walls", "kino_rrt_star", 300, 2, False)

    def test_car(self):
        self.check("car_forest", "fmt_pff_paper", 300, 1, True)


class Arrays(unittest.TestCase):
    def test_shapes_and_dtypes(self):
        s = kinoplan.load_scenario("data/scenarios/di_forest.json")
        r = kinoplan.plan(s, planner="fmt_pff", samples=300, seed=3)
        self.assertTrue(r.solved)
        n = len(r.t)
        for a, shape in ((r.t, (n,)), (r.x, (n, 4)), (r.u, (n, 2)),
                         (r.tree_edges, (r.tree_size - 1, 2, 2)), (r.samples, (len(r.samples), 2))):
            self.assertEqual(a.shape, shape)
            self.assertEqual(a.dtype, np.float64)
        self.assertEqual(r.anytime.shape[1], 3)
        self.assertEqual(len(r.tree_paths), r.tree_size - 1)
        self.assertEqual(r.t[0], 0.0)
        np.testing.assert_array_equal(r.x[0], s.to_dict()["start"])
        self.assertTrue(np.all(np.diff(r.t) >= 0))
        self.assertEqual(r.anytime[-1, 2], r.result["anytime"][-1]["cost"])


class Functions(unittest.TestCase):
    def setUp(self):
        self.di = kinoplan.load_scenario("data/scenarios/di_forest.json")
        self.car = kinoplan.load_scenario("data/scenarios/car_forest.json")

    def test_check_and_refine(self):
        r = kinoplan.plan(self.di, planner="fmt_pff_paper", samples=300, seed=1, refine=False)
        self.assertEqual(kinoplan.check_solution(self.di, r.t, r.x, r.u), "ok")
        f = kinoplan.refine(self.di, r.t, r.x, r.u)
        self.assertTrue(f["applied"], f["status"])
        self.assertLess(f["cost_after"], f["cost_before"])
        self.assertAlmostEqual(f["cost_before"], r.cost, places=12)
        self.assertEqual(kinoplan.check_solution(self.di, f["t"], f["x"], f["u"]), "ok")
        # A trajectory through an obstacle fails the check, with the reason.
        x = r.x.copy()
        x[:, 0] += 3.0
        self.assertNotEqual(kinoplan.check_solution(self.di, r.t, x, r.u), "ok")

    def test_steer_and_segcost(self):
        e = kinoplan.steer(self.di, [2.0, 2.0, 0.0, 0.0], [5.0, 6.0])  # closed form: exact
        np.testing.assert_allclose(e["x"][-1, :2], [5.0, 6.0], atol=1e-9)
        self.assertEqual(e["x"].shape[1], 4)
        full = kinoplan.steer(self.di, [2.0, 2.0, 0.0, 0.0], [5.0, 6.0, 1.0, 0.0], mode="full")
        np.testing.assert_allclose(full["x"][-1], [5.0, 6.0, 1.0, 0.0], atol=1e-9)
        with self.assertRaises(ValueError):
            kinoplan.steer(self.car, [1, 1, 0.5, 0], [1, 1, 0, 0], mode="full")  # PFF only
        states = np.array([[1.0, 1.0, 0.5, 0.0], [2.0, 1.0, 0.0, 1.0], [1.0, 3.0, -1.0, 0.5]])
        batch = kinoplan.segcost(self.car, states, [3.0, 3.0])
        self.assertEqual(batch.shape, (3,))
        for i in range(3):
            self.assertAlmostEqual(batch[i], kinoplan.segcost(self.car, states[i:i + 1], [3.0, 3.0])[0],
                                   places=12)
        e = kinoplan.steer(self.car, states[0], [3.0, 3.0])
        self.assertLess(np.linalg.norm(e["x"][-1, :2] - [3.0, 3.0]), 0.3)


class BadInput(unittest.TestCase):
    def test_the_loaders_message(self):
        with tempfile.TemporaryDirectory() as d:
            bad = os.path.join(d, "bad.json")
            with open(bad, "w") as f:
                json.dump({"format": "kinoplan.scenario/1", "name": "x"}, f)
            with self.assertRaises(ValueError) as e:
                kinoplan.load_scenario(bad)
            p = run_tool([f"--scenario={bad}", "--planner=fmt_pff", f"--out={d}/o"])
            self.assertEqual(p.returncode, 2)
            self.assertIn(str(e.exception), p.stderr)  # the same message
        with self.assertRaises(ValueError) as e:
            kinoplan.Scenario.from_dict({"format": "kinoplan.scenario/1"})
        self.assertIn("name", str(e.exception))
        s = kinoplan.load_scenario("data/scenarios/di_forest.json")
        self.assertEqual(kinoplan.Scenario.from_dict(s.to_dict()).to_dict(), s.to_dict())
        with self.assertRaises(ValueError) as e:
            kinoplan.plan(s, planner="fmt_star")
        self.assertIn("fmt_star", str(e.exception))
        with self.assertRaises(ValueError):
            kinoplan.plan(s, samples=0)
        with self.assertRaises(ValueError):
            kinoplan.check_solution(s, np.zeros(3), np.zeros((3, 3)), np.zeros((3, 2)))


class Example(unittest.TestCase):
    def test_writes_its_picture(self):
        out = os.path.join(os.environ.get("TEST_TMPDIR", tempfile.gettempdir()), "plan.png")
        p = subprocess.run([sys.executable, EXAMPLE, out], capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("solved", p.stdout)
        with open(out, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        self.assertGreater(os.path.getsize(out), 10000)


if __name__ == "__main__":
    PLAN_TOOL, EXAMPLE = sys.argv[1], sys.argv[2]
    unittest.main(argv=sys.argv[:1], verbosity=2)
