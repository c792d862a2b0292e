"""Adds coating outputs written by hand, in the core's layout (results format 2,
core/src/hdf5_store.hpp, core/src/provenance_tables.hpp), to a
copy of a results.h5: a dense Q(t) whose exact inverse is known, to check the report's levels of
Q, and a file the report did not see written by maic; and an impact.sticking_law ladder fit
(the sticking-ladder plot).

The curves are Alonso's quality, Q(t) = 1 - exp(-2 P_t gamma_t t / N) (thesis sec. 4.4.2, with
gamma_t a per-host rate, docs/errata.md I38), at the thesis's numbers as issue 6 quotes them:
N_hex = (2 pi / sqrt 3)(D/d + 1)^2 = 3,634,858 and N = 2,839,733; N = N_hex / lambda^2 here;
P_t = 0.15 (Rogers bonded fraction); gamma_t = 2 * 968 / 1000 / 0.1 s (968 host-host collisions
of 1000 hosts in 0.1 s, each collision counted on both hosts). The coating time is sec. 4.4.1's
t_coat = dt * A_hosts / sum(A) = 0.1 s * 1.256e-4 m^2 / 1.288e-7 m^2 = 97.5 s.
"""

import math
import shutil

import h5py
import numpy as np

N_HEX = 3634858.0
P_T = 0.15
GAMMA_T = 2 * 968 / 1000 / 0.1  # 1/s per host
LAMBDAS = [1.1, 4.0 / 3.0]
P_T_CONSTANT = 0.3  # the constant-P_t variant, a separate node
N_CONSTANT = 2839733.0
T_END = 4.0e6  # s: Q passes 0.99 within it for every curve
SAMPLES = 401
COATING_TIME = 0.1 * 1.256e-4 / 1.288e-7


def alonso_q(t, p_t, gamma_t, n):
    return 1.0 - np.exp(-2.0 * p_t * gamma_t * t / n)


def t_at_q(q, p_t, gamma_t, n):
    """The exact inverse of alonso_q."""
    return -n * math.log(1.0 - q) / (2.0 * p_t * gamma_t)


def curves():
    """(label values, P_t, gamma_t, N) of every quality curve written."""
    out = [({"lambda": lam}, P_T, GAMMA_T, N_HEX / lam**2) for lam in LAMBDAS]
    out.append(({}, P_T_CONSTANT, GAMMA_T, N_CONSTANT))
    return out


def _string_attr(obj, name, value):
    obj.attrs.create(name, value, dtype=h5py.string_dtype())


def _table(parent, name, columns, meta=None):
    """columns: [(name, values, unit)]"""
    g = parent.create_group(name)
    _string_attr(g, "kind", "table")
    _string_attr(g, "columns", "\n".join(c[0] for c in columns))
    for key, value in (meta or {}).items():
        _string_attr(g, "meta:" + key, value)
    for cname, values, unit in columns:
        if values and isinstance(values[0], str):
            ds = g.create_dataset(cname, data=np.array(values, dtype=object),
                                  dtype=h5py.string_dtype())
        else:
            ds = g.create_dataset(cname, data=np.asarray(values))
        _string_attr(ds, "unit", unit)


# The layout version the core writes (attribute maic_results_format of the file's root) and
# the columns of its index /outputs, as (dtype, unit), one row per output.
RESULTS_FORMAT = 2
OUTPUT_COLUMNS = {"node": (h5py.string_dtype(), ""), "port": (h5py.string_dtype(), ""),
                  "kind": (h5py.string_dtype(), ""), "value": (np.dtype("float64"), "1"),
                  "unit": (h5py.string_dtype(), "")}


def output_rows(f):
    """The rows of /outputs of results file `f` as dicts: node, port, kind (scalar | table |
    none), value and unit (a scalar's)."""
    return provenance_rows(f, "outputs")[0]


def scalar_output(f, node, port):
    """The value of the scalar output node.port of results file `f`, from its row of /outputs."""
    found = [r for r in output_rows(f) if (r["node"], r["port"], r["kind"]) ==
             (node, port, "scalar")]
    assert len(found) == 1, f"{node}.{port}: {len(found)} scalar rows in /outputs"
    return float(found[0]["value"])


def add_outputs(f, new_rows):
    """Adds rows to /outputs of `f` (made, and the file marked format 2, when missing)."""
    if "outputs" not in f:
        f.attrs["maic_results_format"] = np.int64(RESULTS_FORMAT)
        set_provenance_rows(f, "outputs", [], OUTPUT_COLUMNS)
    _add_rows(f, "outputs", new_rows)


def output_table(f, node, port, columns, meta=None):
    """A table output node.port of `f`: the group /nodes/<node>/<port> and its row of /outputs."""
    _table(f.require_group(f"nodes/{node}"), port, columns, meta)
    add_outputs(f, [{"node": node, "port": port, "kind": "table", "value": float("nan"),
                     "unit": ""}])


def scalar(f, node, port, value, unit):
    """A scalar output node.port of `f`: its row of /outputs."""
    add_outputs(f, [{"node": node, "port": port, "kind": "scalar", "value": float(value),
                     "unit": unit}])


def copy_outputs(src, dst, sources):
    """Copies the outputs "node.port" (`sources`) of results file `src` into `dst`: their rows
    of /outputs, and a table's group."""
    wanted = set(sources)
    rows = [r for r in output_rows(src) if f"{r['node']}.{r['port']}" in wanted]
    assert len(rows) == len(wanted), f"{sorted(wanted)}: only {len(rows)} in the source"
    for r in rows:
        if r["kind"] == "table":
            key = f"nodes/{r['node']}/{r['port']}"
            src.copy(src[key], dst.require_group(f"nodes/{r['node']}"), name=r["port"])
    add_outputs(dst, rows)


def provenance_rows(prov, table):
    """The rows of /provenance/<table> (core/src/provenance_tables.hpp) as dicts, and each
    column's (dtype, unit)."""
    g = prov[table]
    names = g.attrs["columns"]
    names = (names.decode() if isinstance(names, bytes) else names).split("\n")
    columns = {n: (g[n].asstr()[()] if h5py.check_string_dtype(g[n].dtype) else g[n][()])
               for n in names}
    kinds = {n: (g[n].dtype, g[n].attrs["unit"]) for n in names}
    rows = len(columns[names[0]])
    return [{n: columns[n][i] for n in names} for i in range(rows)], kinds


def set_provenance_rows(prov, table, rows, kinds, dtypes=None):
    """Rewrites /provenance/<table> with `rows`, each column as `kinds` has it, or with the dtype
    in `dtypes` (e.g. the seeds as a signed writer stores them)."""
    if table in prov:
        del prov[table]
    g = prov.create_group(table)
    _string_attr(g, "kind", "table")
    _string_attr(g, "columns", "\n".join(kinds))
    for name, (dtype, unit) in kinds.items():
        values = [r[name] for r in rows]
        if h5py.check_string_dtype(dtype):
            ds = g.create_dataset(name, data=np.array(values, dtype=object),
                                  dtype=h5py.string_dtype())
        else:
            ds = g.create_dataset(name, data=np.array(values, dtype=(dtypes or {}).get(name, dtype)))
        _string_attr(ds, "unit", unit.decode() if isinstance(unit, bytes) else unit)


def _add_rows(prov, table, new_rows):
    rows, kinds = provenance_rows(prov, table)
    set_provenance_rows(prov, table, rows + new_rows, kinds)


def _record(prov, node, component, sweep=None, warnings=()):
    """Adds a node's rows to the provenance tables of `prov` (the /provenance group)."""
    instances = len(next(iter(sweep.values()))) if sweep else 1
    _add_rows(prov, "nodes", [{
        "node": node, "component": component, "component_version": "1",
        "library_path": "(synthetic, tests/report/coating_results.py)", "library_version": "0",
        "library_hash": "", "status": "ran", "error": "", "foreach": "", "joined": "",
        "instances": instances, "distinct_instances": instances, "threads": 1,
        "wall_seconds": 0.0}])
    _add_rows(prov, "warnings", [{"node": node, "message": w} for w in warnings])
    _add_rows(prov, "sweep", [
        {"node": node, "instance": i, "name": key, "value": repr(float(v)),
         "value_si": float(v), "unit": "1", "type": "real"}
        for key, values in (sweep or {}).items() for i, v in enumerate(values)])


def write(source, target):
    """Copies results file `source` to `target` and adds the nodes synthetic_area,
    synthetic_quality (swept over lambda) and synthetic_quality_const."""
    shutil.copyfile(source, target)
    t = np.linspace(0.0, T_END, SAMPLES)
    with h5py.File(target, "r+") as f:
        prov = f["provenance"]

        scalar(f, "synthetic_area", "coating_time", COATING_TIME, "s")
        output_table(f, "synthetic_area", "terms", [
            ("window", [0.1], "s"), ("host_area", [1.256e-4], "m^2"),
            ("contact_area", [1.288e-7], "m^2"), ("count", ["one host per patch"], "1"),
            ("coating_time", [COATING_TIME], "s")])
        _record(prov, "synthetic_area", "coating.contact_area_time")

        rows = {k: [] for k in ("t", "Q", "N", "P_t", "gamma_t", "lambda")}
        for lam in LAMBDAS:
            n = N_HEX / lam**2
            rows["t"] += list(t)
            rows["Q"] += list(alonso_q(t, P_T, GAMMA_T, n))
            rows["N"] += [n] * SAMPLES
            rows["P_t"] += [P_T] * SAMPLES
            rows["gamma_t"] += [GAMMA_T] * SAMPLES
            rows["lambda"] += [lam] * SAMPLES
        units = {"t": "s", "gamma_t": "1/s"}
        output_table(f, "synthetic_quality", "quality",
                     [(k, v, units.get(k, "1")) for k, v in rows.items()])
        _record(prov, "synthetic_quality", "coating.alonso_quality", sweep={"lambda": LAMBDAS})

        output_table(f, "synthetic_quality_const", "quality", [
            ("t", list(t), "s"), ("Q", list(alonso_q(t, P_T_CONSTANT, GAMMA_T, N_CONSTANT)), "1"),
            ("N", [N_CONSTANT] * SAMPLES, "1"), ("P_t", [P_T_CONSTANT] * SAMPLES, "1"),
            ("gamma_t", [GAMMA_T] * SAMPLES, "1/s")])
        _record(prov, "synthetic_quality_const", "coating.alonso_quality")

        # impact.sticking_law's ladder_fit: v_law = Thornton-Ning's D^(-5/6), the MD a factor
        # around it, the fit a power law through it (the report must plot it as a ladder)
        d = [2.4e-9, 3.5e-9, 5.0e-9, 7.2e-9]
        law = [10.0 * (x / d[0]) ** (-5.0 / 6.0) for x in d]
        md = [v * f for v, f in zip(law, (1.1, 0.8, 1.3, 0.9))]
        fitted = [1.02 * v for v in law]
        output_table(f, "synthetic_ladder", "ladder_fit", [
            ("molecules", [135, 430, 1400, 4400], "1"), ("diameter", d, "m"),
            ("adhesion_size", [200.0, 290.0, 420.0, 600.0], "1"), ("v_md", md, "m/s"),
            ("v_md_ln_error", [0.3] * 4, "1"), ("seeds", [2] * 4, "1"), ("v_law", law, "m/s"),
            ("ratio", [m / v for m, v in zip(md, law)], "1"), ("v_fit", fitted, "m/s"),
            ("residual", [0.1, -0.3, 0.4, -0.2], "1")])
        _record(prov, "synthetic_ladder", "impact.sticking_law")
