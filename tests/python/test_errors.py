"""maic.validate, maic.plugins and the errors: exceptions that carry the file, line and column
of bad input, and clear errors for missing or damaged results."""

import sys
import unittest
from pathlib import Path

import maic
from support import HERE, Case, fresh

GOOD = """maic: 1
nodes:
  log:
    plugin: io.read_csv
    params:
      path: data.csv
"""
DATA = "time[ms],force[mN]\n1,2\n3,4\n"


def workflow(folder, text, data=DATA):
    """Writes text as folder/wf.yaml (with the data.csv it reads) and returns its path."""
    (folder / "data.csv").write_text(data)
    path = folder / "wf.yaml"
    path.write_text(text)
    return path


class Validate(Case):
    def test_a_good_workflow(self):
        info = maic.validate(workflow(fresh("valid"), GOOD))
        self.assertEqual(info, {"nodes": 1, "instances": 1, "warnings": []})
        self.assertEqual(maic.validate(HERE / "small.yaml")["instances"], 4)

    def test_an_error_carries_file_line_column_and_message(self):
        path = workflow(fresh("unknown_param"), GOOD + "      colums: [time]\n")
        with self.assertRaises(maic.InputError) as caught:
            maic.validate(path)
        e = caught.exception
        self.assertEqual((e.file, e.line, e.column), (str(path), 7, 7))
        self.assertIn("colums", e.message)
        self.assertIn("did you mean 'columns'", e.message)
        self.assertTrue(str(e).startswith(f"{path}:7:7: error: "), str(e))
        self.assertIsInstance(e, maic.Error)

    def test_every_error_is_listed(self):
        text = GOOD + """      schema: nope
  other:
    plugin: io.write_csv
    inputs: {table: log.tabel}
"""
        with self.assertRaises(maic.InputError) as caught:
            maic.validate(workflow(fresh("two_errors"), text))
        errors = caught.exception.errors
        # the unknown schema, the writer's missing path, the misspelt port
        self.assertEqual([(e.line, e.column) for e in errors], [(7, 15), (8, 3), (10, 21)])
        self.assertIs(errors[0], caught.exception)
        self.assertIn("did you mean 'table'", errors[2].message)
        self.assertTrue(str(caught.exception).endswith("\n3 error(s)"))

    def test_a_yaml_syntax_error(self):
        path = workflow(fresh("syntax"), "maic: 1\nnodes: {log: [\n")
        with self.assertRaises(maic.InputError) as caught:
            maic.validate(path)
        self.assertEqual(caught.exception.file, str(path))
        self.assertGreater(caught.exception.line, 0)

    def test_a_missing_workflow(self):
        with self.assertRaises(maic.InputError) as caught:
            maic.validate(fresh("missing") / "nope.yaml")
        self.assertIn("nope.yaml", str(caught.exception))

    def test_run_refuses_an_invalid_workflow_and_runs_nothing(self):
        folder = fresh("run_invalid")
        path = workflow(folder, GOOD.replace("io.read_csv", "io.read_cvs"))
        with self.assertRaises(maic.InputError) as caught:
            maic.run(path, folder / "out")
        self.assertEqual(caught.exception.line, 4)
        self.assertFalse((folder / "out" / "results.h5").exists())

    def test_run_into_a_folder_that_cannot_be_made(self):
        folder = fresh("run_unwritable")
        (folder / "file").write_text("not a folder")
        with self.assertRaises(maic.Error) as caught:
            maic.run(workflow(folder, GOOD), folder / "file" / "out")
        self.assertIn("nothing was run", str(caught.exception))

    def test_jobs_must_be_a_positive_integer(self):
        with self.assertRaises(ValueError):
            maic.run(HERE / "small.yaml", fresh("jobs") / "out", jobs=0)


class FailedNode(Case):
    def test_a_failed_node_raises_run_error_and_keeps_the_rest(self):
        folder = fresh("failed")
        text = GOOD + """  bad:
    plugin: io.read_csv
    params:
      path: bad.csv
"""
        path = workflow(folder, text)
        (folder / "bad.csv").write_text("time[ms]\n1\nnot a number\n")
        with self.assertRaises(maic.RunError) as caught:
            maic.run(path, folder / "out", quiet=True)
        self.assertIn("bad", caught.exception.summary)
        res = maic.Results(caught.exception.results)
        self.assertEqual(res.status, "failed")
        self.assertEqual(res.nodes(), ["log"])


class ResultsErrors(Case):
    def test_a_missing_results_file(self):
        folder = fresh("no_results")
        with self.assertRaises(maic.ResultsNotFound) as caught:
            maic.Results(folder)
        self.assertIn(str(folder / "results.h5"), str(caught.exception))
        self.assertIn("maic run", str(caught.exception))
        self.assertIsInstance(caught.exception, FileNotFoundError)
        self.assertIsInstance(caught.exception, maic.Error)

    def test_a_damaged_results_file(self):
        folder = fresh("damaged")
        res = maic.run(workflow(folder, GOOD), folder / "out", quiet=True, no_cache=True)
        data = bytearray(Path(res.path).read_bytes())
        data[len(data) // 2] ^= 0xFF
        Path(res.path).write_bytes(bytes(data))
        with self.assertRaises(maic.Error) as caught:
            maic.Results(folder / "out")
        self.assertIn("results.h5", str(caught.exception))

    def test_unknown_names_and_wrong_kinds(self):
        folder = fresh("names")
        res = maic.run(workflow(folder, GOOD), folder / "out", quiet=True, no_cache=True)
        with self.assertRaisesRegex(maic.Error, "no node 'lgo'.*did you mean 'log'"):
            res.table("lgo.table")
        with self.assertRaisesRegex(maic.Error, "no output 'tabel'.*it has: table"):
            res.table("log", "tabel")
        with self.assertRaisesRegex(maic.Error, "is a table, not a scalar"):
            res.scalar("log.table")
        with self.assertRaisesRegex(maic.Error, "node.port"):
            res.table("log")

    def test_dataframe_without_pandas_says_what_to_install(self):
        folder = fresh("no_pandas")
        res = maic.run(workflow(folder, GOOD), folder / "out", quiet=True, no_cache=True)
        saved = sys.modules.get("pandas")
        sys.modules["pandas"] = None  # makes `import pandas` fail, as when it is not installed
        try:
            with self.assertRaisesRegex(ImportError, "needs pandas.*python3-pandas.*table()"):
                res.dataframe("log.table")
        finally:
            if saved is None:
                del sys.modules["pandas"]
            else:
                sys.modules["pandas"] = saved


class Plugins(Case):
    def test_lists_libraries_components_and_parameters(self):
        libraries = {lib["name"]: lib for lib in maic.plugins()}
        self.assertIn("io", libraries)
        io = libraries["io"]
        self.assertTrue(io["version"])
        components = {c["name"]: c for c in io["components"]}
        read_csv = components["io.read_csv"]
        self.assertTrue(read_csv["version"])
        params = {p["name"]: p for p in read_csv["params"]}
        self.assertEqual(params["path"]["default"], "(required)")
        self.assertEqual(read_csv["outputs"][0]["kind"], "table")
        kinetic = {c["name"]: c for c in libraries["coating"]["components"]}["coating.kinetic_time"]
        units = {p["name"]: p["unit"] for p in kinetic["params"]}
        self.assertEqual(units["host_radius"], "m")


if __name__ == "__main__":
    unittest.main()
