"""results.h5 read with h5py alone, as docs/writing-workflows.md ("results.h5") shows: format 2,
the index /outputs (scalars in its rows, tables at /nodes/<node>/<port>), against the workflow's
known numbers and against the core's own reader (maic.Results)."""

import math
import unittest

import h5py
import numpy as np

import maic
from support import HERE, Case, fresh


def read_table(group):
    """A table group as {column: (values, unit)}, in the table's column order (the docs' helper)."""
    names = group.attrs["columns"]
    table = {}
    for name in names.split("\n") if names else []:
        ds = group[name]
        values = ds.asstr()[()] if h5py.check_string_dtype(ds.dtype) else ds[()]
        table[name] = (values, ds.attrs["unit"])
    return table


class Layout(Case):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.out = fresh("layout")
        maic.run(HERE / "small.yaml", cls.out, no_cache=True)
        cls.path = cls.out / "results.h5"
        cls.res = maic.Results(cls.out)
        with h5py.File(cls.path, "r") as f:
            cls.format = f.attrs["maic_results_format"]
            cls.index = read_table(f["outputs"])
            cls.tables = {f"{n}.{p}": read_table(f[f"nodes/{n}/{p}"])
                          for n, p, k in cls.rows() if k == "table"}
            cls.scalar_datasets = [f"{n}/{p}" for n, p, k in cls.rows()
                                   if k == "scalar" and f"nodes/{n}/{p}" in f]

    @classmethod
    def rows(cls):
        """(node, port, kind) of every row of /outputs."""
        return list(zip(*(cls.index[c][0] for c in ("node", "port", "kind"))))

    def test_format_2_with_an_int64_attribute(self):
        self.assertEqual(self.format, 2)
        self.assertEqual(self.format.dtype, np.int64)

    def test_the_index_has_one_row_per_output_with_typed_columns(self):
        self.assertEqual(list(self.index), ["node", "port", "kind", "value", "unit"])
        self.assertEqual(self.index["value"][0].dtype, np.float64)
        listed = {f"{n}.{p}": k for n, p, k in self.rows()}
        self.assertEqual(listed, self.res.outputs())
        # small.yaml: the log and the written-back log's row count; bonds swept (tables only)
        self.assertEqual(listed["export.rows"], "scalar")
        self.assertEqual(listed["log.table"], "table")

    def test_a_scalar_is_its_row_and_has_no_dataset(self):
        i = self.rows().index(("export", "rows", "scalar"))
        self.assertEqual(self.index["value"][0][i], 8.0)  # the sample log's 8 collisions
        self.assertEqual(self.index["unit"][0][i], "1")
        self.assertEqual(self.scalar_datasets, [])

    def test_a_table_row_has_no_value_and_its_group_is_under_nodes(self):
        for i, (node, port, kind) in enumerate(self.rows()):
            if kind == "table":
                self.assertTrue(math.isnan(self.index["value"][0][i]), f"{node}.{port}")
                self.assertEqual(self.index["unit"][0][i], "", f"{node}.{port}")
        duration, unit = self.tables["log.table"]["duration"]
        self.assertEqual(unit, "s")
        self.assertAlmostEqual(duration[0], 41.0e-6)  # written as 41.0 us in the CSV

    def test_h5py_reads_what_the_core_reads(self):
        for node, port, kind in self.rows():
            if kind == "scalar":
                i = self.rows().index((node, port, kind))
                want = self.res.scalar(node, port)
                self.assertEqual((self.index["value"][0][i], self.index["unit"][0][i]),
                                 (want.value, want.unit), f"{node}.{port}")
            elif kind == "table":
                want = self.res.table(node, port)
                got = self.tables[f"{node}.{port}"]
                self.assertEqual(list(got), list(want.columns), f"{node}.{port}")
                for c, (values, unit) in got.items():
                    self.assertEqual(unit, want.units[c], f"{node}.{port}.{c}")
                    np.testing.assert_array_equal(values, want[c], err_msg=f"{node}.{port}.{c}")


if __name__ == "__main__":
    unittest.main()
