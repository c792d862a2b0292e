"""Components written in Python (python/bridge, docs/writing-plugins.md): loaded by name from a
plugin folder, run between C++ nodes under the core's checks (units, schemas, cache, provenance),
their failures reported with the Python traceback."""

import os
import shutil
import subprocess
import unittest

import numpy as np

import maic
from support import HERE, MAIC, Case, fresh, show_csv

TESTKIT = os.environ.get("MAIC_TEST_PLUGINS", "")
COMPONENTS = HERE / "components"



class PythonComponents(Case):
    def paths(self, extra=()):
        return [str(COMPONENTS), TESTKIT, *extra]

    def test_runs_between_cpp_nodes_and_matches_maic_show(self):
        out = fresh("between")
        res = maic.run(HERE / "components.yaml", out, plugin_path=self.paths(), quiet=True)
        x = res.table("src.samples")["x"]
        twice = res.table("twice.samples")
        np.testing.assert_array_equal(twice["x"], 3 * x)
        self.assertEqual(twice.units["x"], "m")
        self.assertEqual(list(twice["label"]), [f"row {i}" for i in range(len(x))])
        self.assertEqual(res.scalar("sum.sum").value, float((3 * x).sum()))
        self.assertEqual(res.scalar("twice.total").unit, "m")
        shown = show_csv(out)
        self.assertIn("twice.samples", shown)
        prov = res.provenance
        node = [n for n in prov["nodes"] if n["node"] == "twice"][0]
        self.assertTrue(node["library_path"].endswith("pykit.py"), node)

    def test_rerun_is_reused_byte_identical_and_an_edit_reruns_it(self):
        out = fresh("rerun")
        plugins = fresh("rerun-plugins")
        shutil.copy(COMPONENTS / "pykit.py", plugins / "pykit.py")
        paths = [str(plugins), TESTKIT]
        cache = out / "cache"
        maic.run(HERE / "components.yaml", out / "a", cache=cache, threads=2, plugin_path=paths,
                 quiet=True)
        first = show_csv(out / "a")
        def rerun(into):  # `maic run` with the same cache, threads and plugins: its output
            r = subprocess.run([MAIC, "run", str(HERE / "components.yaml"), "-o", str(into),
                                "--cache", str(cache), "--threads", "2", "--plugin-path",
                                str(plugins), "--plugin-path", TESTKIT], capture_output=True,
                               text=True)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            return r.stdout + r.stderr
        self.assertIn("[twice] reused", rerun(out / "b"))
        self.assertEqual(show_csv(out / "b"), first)
        # the module's source is part of the cache key: a comment changes nothing but reruns it
        with open(plugins / "pykit.py", "a") as f:
            f.write("\n# edited\n")
        text = rerun(out / "c")
        self.assertIn("[twice] done", text)
        self.assertIn("[src] reused", text)
        self.assertEqual(show_csv(out / "c"), first)

    def test_a_raising_component_fails_its_node_with_the_traceback_and_keeps_the_rest(self):
        out = fresh("raises")
        run = subprocess.run([MAIC, "run", str(HERE / "components_fail.yaml"), "-o", str(out),
                              "--no-cache", "--plugin-path", str(COMPONENTS), "--plugin-path",
                              TESTKIT], capture_output=True, text=True)
        text = run.stdout + run.stderr
        self.assertEqual(run.returncode, 1, text)
        self.assertIn("pykit.fail raised Traceback", text)
        self.assertIn("ValueError: the Python component failed on purpose", text)
        self.assertIn('pykit.py", line', text)
        self.assertIn("sum.sum", show_csv(out))

    def test_wrong_units_are_the_core_error_a_cpp_component_gets(self):
        out = fresh("units")
        with self.assertRaises(maic.RunError) as e:
            maic.run(HERE / "components_units.yaml", out, no_cache=True,
                     plugin_path=self.paths(), quiet=True)
        text = str(e.exception)
        msgs = {}
        for comp in ("pykit.wrong_units", "testkit.bad_output"):
            start = text.index(f"({comp}): {comp}: ") + len(f"({comp}): {comp}: ")
            end = min(i for i in (text.find("\n", start), text.find(" (results:", start))
                      if i >= 0)
            msgs[comp] = text[start:end]
        self.assertIn("column 'x' has unit 'mm', expected 'm'", msgs["testkit.bad_output"])
        self.assertEqual(msgs["pykit.wrong_units"], msgs["testkit.bad_output"])

    def test_a_missing_or_malformed_module_is_an_error_naming_it(self):
        bad = fresh("bad-plugins")
        (bad / "broken.py").write_text("COMPONENTS = [{'name': 'x', 'version': '1'}]\n")
        (bad / "noimport.py").write_text("import no_such_module_anywhere\nCOMPONENTS = []\n")
        (bad / "typo.py").write_text(
            "def run(p, i):\n    return {}\n"
            "COMPONENTS = [{'name': 'x', 'version': '1', 'run': run,\n"
            "               'params': [{'name': 'k', 'defualt': 1.0}]}]\n")
        wf = bad / "wf.yaml"
        for lib in ("broken", "noimport", "typo", "absent"):
            wf.write_text(f"maic: 1\nnodes:\n  n: {{plugin: {lib}.x}}\n")
            run = subprocess.run([MAIC, "validate", str(wf), "--plugin-path", str(bad)],
                                 capture_output=True, text=True)
            text = run.stdout + run.stderr
            self.assertNotEqual(run.returncode, 0, text)
            self.assertIn(f"{lib}.x", text)
            if lib == "broken":
                self.assertIn("broken.py: component 'x': 'run' must be a function", text)
            if lib == "typo":
                self.assertIn("typo.py: component 'x', parameter 'k': unknown key 'defualt'", text)
            if lib == "noimport":
                self.assertIn("ModuleNotFoundError", text)
                self.assertIn("noimport.py", text)


class CoverageFit(Case):
    """plugins/python/coverage_fit.py, the component maic ships in Python."""

    def run_fit(self, name, rows, extra=""):
        d = fresh(name)
        (d / "curve.csv").write_text("t[min],coverage[1]\n" +
                                     "".join(f"{t!r},{y!r}\n" for t, y in rows))
        (d / "wf.yaml").write_text(
            "maic: 1\nnodes:\n  m: {plugin: io.read_csv, params: {path: curve.csv}}\n"
            "  fit: {plugin: coverage_fit.first_order, params: {coverage_column: coverage"
            + extra + "}, inputs: {coverage: m.table}}\n")
        return maic.run(d / "wf.yaml", d / "out", no_cache=True, quiet=True)

    def test_recovers_the_law_from_an_exact_curve(self):
        theta_inf, tau = 0.8, 120.0  # [1], [s]
        rows = [(m, theta_inf * (1 - np.exp(-60.0 * m / tau))) for m in (0.5, 1, 2, 3, 5, 8, 12)]
        res = self.run_fit("exact", rows)
        self.assertAlmostEqual(res.scalar("fit.tau").value / tau, 1.0, places=6)
        self.assertAlmostEqual(res.scalar("fit.theta_inf").value, theta_inf, places=7)
        self.assertLess(res.scalar("fit.rms").value, 1e-7)
        self.assertEqual(res.scalar("fit.tau").unit, "s")

    def test_the_measured_curve_is_fitted_at_a_least_squares_minimum(self):
        out = fresh("pfeffer")
        res = maic.run(HERE.parent.parent / "workflows" / "python" /
                       "coverage_fit_pfeffer2001.yaml", out, no_cache=True, quiet=True)
        fit = res.table("fit.fit")
        t, y = np.asarray(fit["t"]), np.asarray(fit["theta"])
        tau, th = res.scalar("fit.tau").value, res.scalar("fit.theta_inf").value

        def sse(a, b):
            return float(np.sum((y - a * (1 - np.exp(-t / b))) ** 2))
        best = sse(th, tau)
        self.assertAlmostEqual(best, len(t) * res.scalar("fit.rms").value ** 2, places=12)
        for a, b in ((th * 1.01, tau), (th * 0.99, tau), (th, tau * 1.01), (th, tau * 0.99)):
            self.assertGreater(sse(a, b), best)


if __name__ == "__main__":
    unittest.main()
