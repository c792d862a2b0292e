"""maic.run and maic.Results on a small workflow, against `maic show --csv` of the same file."""

import math
import unittest

import numpy as np

import maic
from support import HERE, Case, fresh, header_cell, show_csv


def same_cell(text, value):
    """Whether a CSV cell of `maic show --csv` (17 significant digits) is this value exactly."""
    if isinstance(value, (float, np.floating)):
        return math.isnan(value) if text == "nan" else float(text) == value
    if isinstance(value, (int, np.integer)):
        return int(text) == value
    return text == value


class RunAndRead(Case):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.out = fresh("run")
        cls.res = maic.run(HERE / "small.yaml", cls.out, jobs=2, threads=2, no_cache=True)
        cls.shown = show_csv(cls.out)

    def test_lists_every_output_that_maic_show_lists(self):
        self.assertEqual(sorted(self.res.outputs()), sorted(self.shown))
        self.assertEqual(self.res.nodes(), ["bonds", "export", "log"])
        self.assertEqual(self.res.ports("export"), {"rows": "scalar"})

    def test_tables_equal_maic_show_csv(self):
        for name, kind in self.res.outputs().items():
            if kind != "table":
                continue
            table = self.res.table(name)
            header, rows = self.shown[name]
            self.assertEqual(header, [header_cell(c, table.units[c]) for c in table.columns])
            self.assertEqual(len(table), len(rows), name)
            for r, row in enumerate(rows):
                for c, text in zip(table.columns, row):
                    self.assertTrue(same_cell(text, table[c][r]), f"{name} {c}[{r}]: {text}")

    def test_scalars_equal_maic_show_csv(self):
        rows = self.res.scalar("export.rows")
        self.assertEqual(rows, maic.Quantity(8.0, "1"))
        self.assertEqual(self.shown["export.rows"], (["value"], [["8"]]))

    def test_table_has_units_meta_and_numpy_types(self):
        log = self.res.table("log", "table")
        self.assertEqual(log.units["duration"], "s")
        self.assertEqual(log.units["normal_velocity"], "m/s")
        self.assertEqual(log.meta["schema"], "collisions")
        self.assertEqual(log.dtype["duration"], np.float64)
        self.assertEqual(log.dtype["pair"].kind, "U")
        self.assertAlmostEqual(log["duration"][0], 41.0e-6)  # written as 41.0 us
        self.assertEqual(log[:2].units, log.units)  # a slice keeps them
        swept = self.res.table("bonds.bond_summary")
        self.assertEqual(sorted(set(swept["vdw_separation"])), [1.65e-10, 4e-10])

    def test_get_gives_either_kind(self):
        self.assertIsInstance(self.res.get("export.rows"), maic.Quantity)
        self.assertIsInstance(self.res.get("log", "table"), maic.Table)

    def test_provenance_tables_as_dicts(self):
        p = self.res.provenance
        self.assertEqual(p["run"]["status"], "ok")
        self.assertEqual(p["run"]["seed"], 11)
        self.assertIn("maic.run(", p["run"]["command_line"])
        self.assertIn("name: python-small", p["workflow"])
        status = {row["node"]: row["status"] for row in p["nodes"]}
        self.assertEqual(status, {"log": "ran", "bonds": "ran", "export": "ran"})
        seeds = [row["seed"] for row in p["instances"] if row["node"] == "bonds"]
        self.assertEqual(len(seeds), 2)
        self.assertTrue(all(isinstance(s, int) and 0 <= s < 2**64 for s in seeds))
        sweep = [(r["instance"], r["value_si"]) for r in p["sweep"] if r["node"] == "bonds"]
        self.assertEqual(sweep, [(0, 4e-10), (1, 1.65e-10)])
        params = {r["name"]: r for r in p["params"] if r["node"] == "bonds"}
        self.assertEqual(params["guest_radius"]["value_si"], 1e-7)
        self.assertEqual(params["guest_radius"]["unit"], "m")
        self.assertEqual(p["units"]["nodes"]["wall_seconds"], "s")
        self.assertEqual(p["units"]["nodes"]["status"], "")  # text, as written
        self.assertEqual(self.res.status, "ok")

    def test_results_of_the_file_itself(self):
        again = maic.Results(self.out / "results.h5")
        np.testing.assert_array_equal(again.table("log.table"), self.res.table("log.table"))

    def test_rerun_takes_the_cache(self):
        out = fresh("rerun")
        maic.run(HERE / "small.yaml", out, quiet=True)
        res = maic.run(HERE / "small.yaml", out, quiet=True)
        status = {row["node"]: row["status"] for row in res.provenance["nodes"]}
        self.assertEqual(status["bonds"], "reused")


@unittest.skipUnless(__import__("importlib").util.find_spec("pandas"), "pandas is not installed")
class DataFrames(Case):
    def test_dataframe_with_units(self):
        out = fresh("dataframe")
        res = maic.run(HERE / "small.yaml", out, quiet=True)
        df = res.dataframe("log.table")
        self.assertEqual(list(df.columns), res.table("log.table").columns)
        self.assertEqual(df.attrs["units"]["max_overlap"], "m")
        self.assertEqual(df["pair"].iloc[0], "host-host")
        np.testing.assert_array_equal(df["duration"].to_numpy(), res.table("log.table")["duration"])


if __name__ == "__main__":
    unittest.main()
