"""maic.Results: a results.h5 as numpy arrays with their units, read by the core's own reader
(the one of ``maic show``), so that this package does not depend on the file's layout."""

import os
from collections import namedtuple

import numpy as np

from . import _maic
from ._errors import Error, ResultsNotFound


class Quantity(namedtuple("Quantity", "value unit")):
    """A scalar output: its value in SI and its SI unit ("1" when dimensionless)."""

    __slots__ = ()

    def __float__(self):
        return float(self.value)

    def __str__(self):
        return f"{self.value:.6g}" + ("" if self.unit == "1" else f" {self.unit}")


class Table(np.ndarray):
    """A table output as a numpy structured array, one field per column in the table's order
    (float64, int64, or str). ``units`` maps each column to its SI unit ("1" when dimensionless),
    ``meta`` holds the table's metadata, ``name`` is "node.port". Views and slices keep them."""

    def __new__(cls, array, units, meta, name):
        obj = np.asarray(array).view(cls)
        obj.units, obj.meta, obj.name = dict(units), dict(meta), name
        return obj

    def __array_finalize__(self, obj):
        self.units = getattr(obj, "units", {})
        self.meta = getattr(obj, "meta", {})
        self.name = getattr(obj, "name", "")

    @property
    def columns(self):
        return list(self.dtype.names or ())


def _structured(columns, rows):
    """One structured array from [(name, unit, values)]: numbers keep their dtype, text becomes
    fixed-width str (the widest value's), which numpy and pandas compare and sort as text."""
    fields, data = [], []
    for name, _, values in columns:
        if isinstance(values, list):
            values = np.array(values, dtype=str) if values else np.zeros(0, dtype="U1")
        fields.append((name, values.dtype))
        data.append(values)
    out = np.empty(rows, dtype=fields)
    for (name, _), values in zip(fields, data):
        out[name] = values
    return out


def _split(node, port):
    """(node, port) from ("node", "port") or ("node.port", None)."""
    if port is None:
        node, dot, port = node.partition(".")
        if not dot:
            raise Error(f"'{node}': give the output as 'node.port' or as (node, port)")
    return node, port


class Results:
    """The outputs and provenance of a run: ``Results(DIR)`` reads DIR/results.h5, written by
    ``maic run FILE -o DIR`` or maic.run (a path to the file itself works too).

    ``nodes()``, ``ports(node)``; ``table(node, port)`` a Table (numpy structured array with
    ``.units``), ``dataframe(node, port)`` a pandas DataFrame (units in ``.attrs["units"]``),
    ``scalar(node, port)`` a Quantity; ``get`` either; ``provenance`` the /provenance tables as
    a dict. Outputs are named ``(node, port)`` or ``"node.port"``."""

    def __init__(self, out):
        path = os.fspath(out)
        file = os.path.join(path, "results.h5") if os.path.isdir(path) else path
        if not os.path.isfile(file):
            raise ResultsNotFound(
                f"{file} does not exist: write it with `maic run FILE -o DIR` or "
                f"maic.run(FILE, DIR), then read it with maic.Results(DIR)")
        self.path = file
        self._file = _maic.ResultsFile(file)  # every output, read and checked once
        self._provenance = None

    def __repr__(self):
        return f"maic.Results({self.path!r}: {len(self.nodes())} nodes)"

    def nodes(self):
        """The names of the nodes with outputs, sorted."""
        return self._file.nodes()

    def ports(self, node):
        """{port: "table" or "scalar"} of one node's outputs."""
        return dict(self._file.ports(node))

    def outputs(self):
        """Every output as {"node.port": "table" or "scalar"}."""
        return {f"{n}.{p}": kind for n in self.nodes() for p, kind in self._file.ports(n)}

    def table(self, node, port=None):
        """A table output as a Table (a numpy structured array with ``units`` and ``meta``)."""
        node, port = _split(node, port)
        t = self._file.table(node, port)
        units = {name: unit for name, unit, _ in t["columns"]}
        return Table(_structured(t["columns"], t["rows"]), units, t["meta"], f"{node}.{port}")

    def dataframe(self, node, port=None):
        """A table output as a pandas DataFrame; ``.attrs["units"]`` maps its columns to their SI
        units and ``.attrs["meta"]`` holds the table's metadata. Needs pandas."""
        try:
            import pandas
        except ImportError as e:
            raise ImportError(
                f"maic.Results.dataframe needs pandas, which this Python cannot import ({e}); "
                f"install it (Debian: apt-get install python3-pandas), or use "
                f"Results.table(), a numpy structured array with the same columns") from e
        t = self.table(node, port)
        df = pandas.DataFrame({name: np.asarray(t[name]) for name in t.columns},
                              columns=t.columns)
        df.attrs["units"], df.attrs["meta"], df.attrs["name"] = dict(t.units), dict(t.meta), t.name
        return df

    def scalar(self, node, port=None):
        """A scalar output as a Quantity(value, unit)."""
        return Quantity(*self._file.scalar(*_split(node, port)))

    def get(self, node, port=None):
        """An output as a Table or a Quantity, whichever it is."""
        node, port = _split(node, port)
        kind = self.ports(node).get(port)
        return self.scalar(node, port) if kind == "scalar" else self.table(node, port)

    @property
    def provenance(self):
        """/provenance as a dict: ``run`` (the run's attributes: status, seed, command_line,
        ...), ``workflow`` (the file as run), one list of row dicts per table (``nodes``,
        ``instances``, ``warnings``, ``params``, ``sweep``), and ``units`` ({table: {column:
        unit}}). Seeds are Python ints in [0, 2**64)."""
        if self._provenance is None:
            p = self._file.provenance()
            out = {"run": dict(p["attrs"]), "workflow": p["workflow"], "units": {}}
            for name, columns in p["tables"].items():
                out["units"][name] = {c: unit for c, unit, _ in columns}
                out[name] = _rows(columns)
            self._provenance = out
        return self._provenance

    @property
    def status(self):
        """The run's status: "ok", "failed" or "cancelled"."""
        return self.provenance["run"].get("status", "")


def _rows(columns):
    """[(name, unit, values)] as a list of row dicts of plain Python values."""
    names = [c for c, _, _ in columns]
    cells = [v.tolist() if isinstance(v, np.ndarray) else list(v) for _, _, v in columns]
    return [dict(zip(names, row)) for row in zip(*cells)]
