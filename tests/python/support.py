"""Shared by the Python module's tests: where things are (set by tests/python/CMakeLists.txt),
a fresh work folder per test, and `maic show --csv` parsed for comparison."""

import csv
import io
import os
import shutil
import subprocess
import unittest
from pathlib import Path

HERE = Path(__file__).resolve().parent
MAIC = os.environ.get("MAIC_EXE", "maic")
WORK = Path(os.environ.get("MAIC_TEST_WORK", "/tmp/maic-python-tests"))


def fresh(name):
    """An empty folder WORK/name."""
    d = WORK / name
    shutil.rmtree(d, ignore_errors=True)
    d.mkdir(parents=True)
    return d


def show_csv(out):
    """`maic show OUT --csv` as {"node.port": (header, rows)}: header cells name[unit], rows of
    text cells as the command printed them."""
    text = subprocess.run([MAIC, "show", str(out), "--csv"], check=True, capture_output=True,
                          text=True).stdout
    data = {}
    for block in text.strip("\n").split("\n\n"):
        first, _, body = block.partition("\n")
        assert first.startswith("# "), first
        rows = list(csv.reader(io.StringIO(body)))
        data[first[2:]] = (rows[0], rows[1:])
    return data


def header_cell(name, unit):
    """How `maic show --csv` heads a column: name[unit], or the name alone when dimensionless."""
    return name if unit == "1" else f"{name}[{unit}]"


class Case(unittest.TestCase):
    """A test case whose runs keep their cache in the work folder, not in the user's."""

    @classmethod
    def setUpClass(cls):
        os.environ["MAIC_CACHE"] = str(WORK / "cache")
