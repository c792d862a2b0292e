"""The report program (report/maicreport/results.py) reads results.h5 through maic.Results, and
its h5py fallback reads the same file to the same objects; `maic report` uses the module of its
own build."""

import os
import subprocess
import sys
import unittest

import numpy as np

import maic
from support import HERE, MAIC, Case, fresh

sys.path.insert(0, str(HERE.parents[1] / "report"))
from maicreport import results as report_results  # noqa: E402


def h5py_missing():
    try:
        import h5py  # noqa: F401
    except ImportError:
        return True
    return False


def as_plain(res):
    """What the report's loader gave, as comparable Python data."""
    tables = {t.source: (t.names, t.units, t.meta, t.sweep,
                         {n: c.tolist() for n, c in t.columns.items()},
                         {n: c.dtype for n, c in t.columns.items()}) for t in res.tables}
    scalars = {s.source: (s.value, s.unit) for s in res.scalars}
    nodes = {n: (r.attrs, r.params, r.sweep, r.warnings, r.seeds) for n, r in res.nodes.items()}
    return res.run, res.workflow, tables, scalars, nodes


class ReportLoader(Case):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.out = fresh("report")
        maic.run(HERE / "small.yaml", cls.out, no_cache=True, quiet=True)
        cls.file = cls.out / "results.h5"

    @unittest.skipIf(h5py_missing(), "h5py is not installed")
    def test_the_module_and_h5py_read_the_same(self):
        through_maic = report_results._load_maic(maic, self.file)
        self.assertEqual(as_plain(through_maic), as_plain(report_results._load_h5py(self.file)))
        log = next(t for t in through_maic.tables if t.source == "log.table")
        self.assertTrue(log.is_text("pair"))
        self.assertEqual(log.columns["duration"].dtype, np.float64)

    def test_load_uses_the_module_when_it_imports(self):
        res = report_results.load(self.file)  # this test imports maic: no note, no h5py
        self.assertEqual(sorted(t.source for t in res.tables),
                         ["bonds.bond_summary", "bonds.bonds", "bonds.histograms", "log.table"])

    def test_a_file_that_is_not_results_is_a_report_error(self):
        bad = fresh("report_bad") / "results.h5"
        bad.write_text("not hdf5\n")
        with self.assertRaisesRegex(report_results.ReportError, "not a maic results file"):
            report_results.load(bad)

    def test_maic_report_reads_through_its_own_module(self):
        # a table no plot recognises, so that the check costs no drawing
        folder = fresh("report_cli")
        (folder / "data.csv").write_text("a[s],b[m]\n1,2\n")
        (folder / "wf.yaml").write_text(
            "maic: 1\nnodes:\n  t:\n    plugin: io.read_csv\n    params: {path: data.csv}\n")
        maic.run(folder / "wf.yaml", folder / "out", no_cache=True, quiet=True)
        # without this test's PYTHONPATH: `maic report` puts its build's module there itself
        env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
        p = subprocess.run([MAIC, "report", str(folder / "out")], capture_output=True, text=True,
                           env=env)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertNotIn("with h5py", p.stderr)
        self.assertTrue((folder / "out" / "report" / "index.html").is_file())


if __name__ == "__main__":
    unittest.main()
