"""Components written in Python for the tests of the bridge (tests/python/test_components.py):
the core loads this file as the plugin library `pykit` (docs/writing-plugins.md)."""

import numpy as np

VERSION = "1"


def double(params, inputs):
    s = inputs["samples"]
    assert s.units["x"] == "m", s.units
    x = params["factor"] * np.asarray(s["x"])
    return {"samples": {"x": (x, "m"), "label": [f"row {i}" for i in range(len(x))]},
            "total": (float(x.sum()), "m")}


def fail(params, inputs):
    raise ValueError("the Python component failed on purpose")


def wrong_units(params, inputs):
    return {"samples": {"x": (np.ones(2), "mm")}}  # the schema says m: the core refuses mm


SAMPLES = {"x": "m"}
COMPONENTS = [
    {"name": "double", "version": "1", "doc": "multiplies the x column of a samples table",
     "params": [{"name": "factor", "unit": "1", "default": 2.0, "min": -10, "max": 10,
                 "doc": "the factor"}],
     "inputs": [{"name": "samples", "columns": SAMPLES, "doc": "samples with x"}],
     "outputs": [{"name": "samples", "columns": {"x": "m", "label": "text"}, "doc": "x times factor"},
                 {"name": "total", "scalar": "m", "doc": "the sum of the new x"}],
     "run": double},
    {"name": "fail", "version": "1", "doc": "raises",
     "inputs": [{"name": "samples", "columns": SAMPLES, "doc": "samples"}],
     "outputs": [{"name": "samples", "columns": SAMPLES, "doc": "never made"}],
     "run": fail},
    {"name": "wrong_units", "version": "1", "doc": "returns x in mm",
     "outputs": [{"name": "samples", "columns": SAMPLES, "doc": "x in the wrong unit"}],
     "run": wrong_units},
]
