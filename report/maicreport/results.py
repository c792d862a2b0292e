"""Reading a maic results.h5 into plain Python objects.

The layout is the core's (core/src/hdf5_store.hpp, format 2, the root's attribute
`maic_results_format`): the table /outputs has one row per output (node, port, kind, value,
unit), a scalar's value and unit in its row; a table output is the group /nodes/<node>/<port>
(attribute kind="table", attribute `columns` = the column names joined by newlines, one 1-d
dataset per column with a `unit` attribute, and `meta:<key>` string attributes). Format 1
(maic before 2026-12-21, no format attribute) had every output under /nodes/<node>/<port>, a
scalar as a 0-d float64 dataset with kind="scalar" and `unit`; it is still read. /provenance
holds the run's
attributes, the verbatim workflow and five tables in the same form as an output table
(core/src/provenance_tables.hpp): `nodes` (one row per node: component, status, error,
joined, ...), `instances` (node, instance, seed as uint64, cache_key), `warnings` (node,
message), `params` (node, name, value, value_si, unit, type, from) and `sweep` (node, instance,
name, value, value_si, unit, type). The swept parameters' values are also columns of the node's
tables, named after the parameter, or `sweep.<name>` when the component has a column of that
name already.

The file is read with the Python module maic (python/, docs/python.md: the core's own reader,
which checks the file's checksum) when this Python imports it, as under `maic report`, which
puts the module of its own build on PYTHONPATH. Without it (another Python version, the program
run by hand) it is read here with h5py, after a note on stderr saying so.
"""

import sys

import numpy as np

try:
    import h5py
except ImportError:  # the module maic reads the file then; maic_report.py says what is missing
    h5py = None


class ReportError(Exception):
    """A results file this program cannot read; the message says what and where."""


class Table:
    def __init__(self, node, port, names, columns, units, meta, sweep):
        self.node = node
        self.port = port
        self.names = names  # column names in the producer's order
        self.columns = columns  # name -> 1-d numpy array (strings as dtype object)
        self.units = units  # name -> SI unit string ("1" for dimensionless)
        self.meta = meta  # key -> string
        self.sweep = sweep  # names of the columns that hold swept parameter values

    @property
    def source(self):
        return f"{self.node}.{self.port}"

    @property
    def rows(self):
        return len(self.columns[self.names[0]]) if self.names else 0

    def has(self, *names):
        return all(n in self.columns for n in names)

    def is_text(self, name):
        return self.columns[name].dtype == object

    def unit(self, name):
        return self.units.get(name, "1")


class Scalar:
    def __init__(self, node, port, value, unit):
        self.node = node
        self.port = port
        self.value = value
        self.unit = unit

    @property
    def source(self):
        return f"{self.node}.{self.port}"


class NodeRecord:
    def __init__(self, name, attrs, params, sweep, warnings, seeds=()):
        self.name = name
        self.attrs = attrs  # component, component_version, status, error, wall_seconds, ...
        self.params = params  # [(name, value, unit or None)] of instance 0
        self.sweep = sweep  # [(name, [values], unit or None)]
        self.warnings = warnings
        self.seeds = list(seeds)  # one per instance, as Python ints in [0, 2**64)


def unsigned64(value):
    """A 64-bit seed as the unsigned integer it is. The core writes seeds as uint64, but a
    reader (or an older file) that takes them as int64 sees those at or above 2**63 negative."""
    return int(value) % 2**64


def joined_label(results, source):
    """For an output "node.port" whose node took a swept node's instances joined into one table
    (provenance attribute `joined`, issue 17 part 6): a label saying that it is one answer over
    every sweep point, not one point's; "" otherwise."""
    node = results.nodes.get(source.split(".", 1)[0])
    joined = node.attrs.get("joined", "") if node else ""
    if not joined:
        return ""
    return f"Joined: one answer over all sweep points of its input ({joined})"


class Results:
    def __init__(self, path):
        self.path = path
        self.tables = []
        self.scalars = []
        self.run = {}  # /provenance attributes
        self.workflow = ""
        self.nodes = {}  # node name -> NodeRecord


def _text(value):
    return value.decode("utf-8", "replace") if isinstance(value, bytes) else str(value)


def _read_dataset(ds):
    """A dataset's values: numbers as numpy arrays, strings as an object array of str."""
    if h5py.check_string_dtype(ds.dtype) is not None:
        data = ds.asstr()[()]
        return data if ds.shape == () else np.asarray(data, dtype=object)
    return ds[()]


def _attrs(obj):
    out = {}
    for key, value in obj.attrs.items():
        if isinstance(value, (bytes, str)):
            out[key] = _text(value)
        elif isinstance(value, np.generic):
            out[key] = value.item()
        else:
            out[key] = value
    return out


def _read_table(group, node, port, sweep_names):
    where = f"/nodes/{node}/{port}"
    if "columns" not in group.attrs:
        raise ReportError(f"{where}: a table group without the `columns` attribute")
    listed = _text(group.attrs["columns"])
    names = listed.split("\n") if listed else []
    columns, units = {}, {}
    for name in names:
        if name not in group or not isinstance(group[name], h5py.Dataset):
            raise ReportError(f"{where}: column '{name}' is listed but has no dataset")
        ds = group[name]
        if ds.ndim != 1:
            raise ReportError(f"{where}/{name}: a column must be 1-d, found {ds.ndim}-d")
        columns[name] = _read_dataset(ds)
        units[name] = _text(ds.attrs.get("unit", "1"))
    lengths = {len(c) for c in columns.values()}
    if len(lengths) > 1:
        raise ReportError(f"{where}: columns of different lengths {sorted(lengths)}")
    meta = {k[5:]: _text(v) for k, v in group.attrs.items() if k.startswith("meta:")}
    sweep = [c for n in sweep_names for c in (n, "sweep." + n) if c in columns][: len(sweep_names)]
    return Table(node, port, names, columns, units, meta, sweep)


def _read_rows(prov, name):
    """The rows of the table prov/<name> (a provenance table, or /outputs) as dicts of Python
    values."""
    if name not in prov:
        return []
    group = prov[name]
    listed = _text(group.attrs.get("columns", ""))
    names = listed.split("\n") if listed else []
    columns = {n: _read_dataset(group[n]) for n in names}
    rows = len(next(iter(columns.values()))) if columns else 0
    def cell(value):
        return value.item() if isinstance(value, np.generic) else value
    return [{n: cell(columns[n][i]) for n in names} for i in range(rows)]


def _param_value(row):
    """A params or sweep row's value as the node had it: a real in SI (its unit given), an
    integer, a boolean word, or text."""
    kind = row["type"]
    if kind == "real":
        return float(row["value_si"]), row["unit"]
    if kind == "int":
        return int(row["value"]), None
    return row["value"], None


def _node_records(rows):
    """The nodes' records from rows(table), the rows of /provenance/<table> as dicts."""
    records = {}
    for row in rows("nodes"):
        name = row.pop("node")
        records[name] = NodeRecord(name, row, [], [], [], [])
    for row in rows("instances"):
        records[row["node"]].seeds.append(unsigned64(row["seed"]))
    for row in rows("warnings"):
        records[row["node"]].warnings.append(row["message"])
    for row in rows("params"):
        value, unit = _param_value(row)
        records[row["node"]].params.append((row["name"], value, unit))
    sweeps = {}  # (node, name) -> (values, unit), in instance order
    for row in rows("sweep"):
        value, unit = _param_value(row)
        sweeps.setdefault((row["node"], row["name"]), ([], unit))[0].append(value)
    for (node, name), (values, unit) in sweeps.items():
        records[node].sweep.append((name, values, unit))
    return records


def load(path):
    """Reads every output and the provenance of a results file; raises ReportError if malformed.
    With the module maic when this Python imports it, else with h5py."""
    try:
        import maic
    except ImportError as e:
        print(f"note: reading {path} with h5py: this Python ({sys.executable}) cannot import the "
              f"module maic ({e}); see docs/python.md", file=sys.stderr)
        return _load_h5py(path)
    return _load_maic(maic, path)


def _load_maic(maic, path):
    """Through maic.Results: the core's reader, so this program does not depend on the layout."""
    try:
        src = maic.Results(path)
        prov = src.provenance
    except maic.Error as e:
        raise ReportError(f"{path}: not a maic results file, or a damaged one ({e})") from None
    res = Results(path)
    res.run = dict(prov["run"])
    if isinstance(res.run.get("seed"), int):  # the workflow's seed, uint64 like the others
        res.run["seed"] = unsigned64(res.run["seed"])
    res.workflow = prov["workflow"]
    try:
        res.nodes = _node_records(lambda table: prov.get(table, []))
    except (KeyError, ValueError, TypeError) as e:
        raise ReportError(f"{path}: malformed provenance tables ({e})") from None
    for node in src.nodes():
        rec = res.nodes.get(node)
        sweep_names = [s[0] for s in rec.sweep] if rec else []
        for port, kind in src.ports(node).items():
            if kind == "scalar":
                q = src.scalar(node, port)
                res.scalars.append(Scalar(node, port, float(q.value), q.unit))
                continue
            t = src.table(node, port)
            columns = {n: _column(t[n]) for n in t.columns}
            sweep = [c for n in sweep_names for c in (n, "sweep." + n) if c in columns]
            res.tables.append(Table(node, port, t.columns, columns, dict(t.units), dict(t.meta),
                                    sweep[: len(sweep_names)]))
    return res


def _column(field):
    """A field of a maic.Table as the h5py reader gives a column: numbers as a plain array, text
    as an object array of str."""
    if field.dtype.kind == "U":
        return np.array(field.tolist(), dtype=object)
    return np.array(field)


def _load_h5py(path):
    if h5py is None:
        raise ReportError(f"{path}: cannot be read: this Python imports neither maic nor h5py")
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        raise ReportError(f"{path}: not a readable HDF5 file ({e})") from None
    with f:
        if "provenance" not in f:
            raise ReportError(f"{path}: no /provenance group: not a maic results file")
        res = Results(path)
        prov = f["provenance"]
        res.run = _attrs(prov)
        if isinstance(res.run.get("seed"), int):  # the workflow's seed, uint64 like the others
            res.run["seed"] = unsigned64(res.run["seed"])
        if "workflow" in prov:
            res.workflow = _text(_read_dataset(prov["workflow"]))
        try:
            res.nodes = _node_records(lambda table: _read_rows(prov, table))
        except (KeyError, ValueError, TypeError) as e:
            raise ReportError(f"{path}: malformed provenance tables ({e})") from None
        fmt = _results_format(f, path)
        if fmt == 1:
            _outputs_format1(f, path, res)
        else:
            _outputs_format2(f, path, res)
        return res


# The format of results.h5 this program reads (the attribute `maic_results_format` of the file's
# root, docs/writing-workflows.md "results.h5"); a file without it is format 1.
RESULTS_FORMAT = 2


def _results_format(f, path):
    value = f.attrs.get("maic_results_format", 1)
    try:
        fmt = int(value)
    except (TypeError, ValueError):
        raise ReportError(f"{path}: attribute maic_results_format is {value!r}, not an integer") \
            from None
    if fmt not in (1, RESULTS_FORMAT):
        raise ReportError(f"{path}: results format {fmt}: this program reads formats 1 and "
                          f"{RESULTS_FORMAT} (a newer maic wrote the file)")
    return fmt


def _sweep_names(res, node):
    rec = res.nodes.get(node)
    return [s[0] for s in rec.sweep] if rec else []


def _outputs_format2(f, path, res):
    """Format 2: one row of the table /outputs per output (a scalar's value and unit in the row),
    a table's data in the group /nodes/<node>/<port>."""
    if "outputs" not in f:
        raise ReportError(f"{path}: no table /outputs: not a maic results file of format 2")
    try:
        rows = _read_rows(f, "outputs")
    except KeyError as e:
        raise ReportError(f"{path}: /outputs lists a column it does not have ({e})") from None
    for row in rows:
        node, port, kind = row["node"], row["port"], row["kind"]
        if kind == "scalar":
            res.scalars.append(Scalar(node, port, float(row["value"]), row["unit"]))
        elif kind == "table":
            obj = f.get(f"nodes/{node}/{port}")
            if not isinstance(obj, h5py.Group):
                raise ReportError(f"{path}: /outputs lists the table {node}.{port} but "
                                  f"/nodes/{node}/{port} is not a group")
            res.tables.append(_read_table(obj, node, port, _sweep_names(res, node)))
        elif kind != "none":
            raise ReportError(f"{path}: /outputs: {node}.{port} has kind '{kind}' (expected "
                              f"scalar, table or none)")


def _outputs_format1(f, path, res):
    """Format 1 (maic before 2026-12-21): every output under /nodes/<node>/<port>, a scalar as a
    0-d dataset with attributes kind and unit."""
    if "nodes" not in f:
        raise ReportError(f"{path}: no /nodes group: not a maic results file")
    for node, group in f["nodes"].items():
        sweep_names = _sweep_names(res, node)
        for port, obj in group.items():
            kind = _text(obj.attrs.get("kind", ""))
            if kind == "scalar" and isinstance(obj, h5py.Dataset):
                res.scalars.append(
                    Scalar(node, port, float(obj[()]), _text(obj.attrs.get("unit", "1"))))
            elif kind == "table" and isinstance(obj, h5py.Group):
                res.tables.append(_read_table(obj, node, port, sweep_names))
            else:
                raise ReportError(f"{path}: /nodes/{node}/{port} is neither a table nor a "
                                  f"scalar (kind '{kind}')")
