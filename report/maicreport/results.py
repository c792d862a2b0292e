"""Reading a maic results.h5 into plain Python objects.

The layout is the core's (core/src/hdf5_store.hpp): /nodes/<node>/<port> is either a table (a
group with attribute kind="table", attribute `columns` = the column names joined by newlines,
one 1-d dataset per column with a `unit` attribute, and `meta:<key>` string attributes) or a
scalar (a 0-d float64 dataset with kind="scalar" and `unit`). /provenance holds the run's
attributes, the verbatim workflow and one record per node under /provenance/nodes/<node>, whose
`sweep` group names the swept parameters (their values are columns of the node's tables, named
after the parameter, or `sweep.<name>` when the component has a column of that name already),
and `seeds` each instance's 64-bit unsigned seed.
"""

import h5py
import numpy as np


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


def _read_node_record(group, name):
    params = []
    for key, ds in group.get("params", {}).items():
        unit = _text(ds.attrs["unit"]) if "unit" in ds.attrs else None
        params.append((key, _read_dataset(ds), unit))
    sweep = []
    for key, ds in group.get("sweep", {}).items():
        unit = _text(ds.attrs["unit"]) if "unit" in ds.attrs else None
        sweep.append((key, list(_read_dataset(ds)), unit))
    warnings = list(_read_dataset(group["warnings"])) if "warnings" in group else []
    seeds = [unsigned64(s) for s in np.ravel(group["seeds"][()])] if "seeds" in group else []
    return NodeRecord(name, _attrs(group), params, sweep, warnings, seeds)


def load(path):
    """Reads every output and the provenance of a results file; raises ReportError if malformed."""
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        raise ReportError(f"{path}: not a readable HDF5 file ({e})") from None
    with f:
        if "nodes" not in f or "provenance" not in f:
            raise ReportError(f"{path}: no /nodes or /provenance group: not a maic results file")
        res = Results(path)
        prov = f["provenance"]
        res.run = _attrs(prov)
        if isinstance(res.run.get("seed"), int):  # the workflow's seed, uint64 like the others
            res.run["seed"] = unsigned64(res.run["seed"])
        if "workflow" in prov:
            res.workflow = _text(_read_dataset(prov["workflow"]))
        for name, group in prov.get("nodes", {}).items():
            res.nodes[name] = _read_node_record(group, name)
        for node, group in f["nodes"].items():
            rec = res.nodes.get(node)
            sweep_names = [s[0] for s in rec.sweep] if rec else []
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
        return res
