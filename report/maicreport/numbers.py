"""The key numbers at the top of the page, picked like the plots: by column names.

Every scalar output (and every swept one, which is stored as a table); for each quality table the time at which Q first reaches 0.5, 0.9 and 0.99
and Q at a few sample times; critical velocities; bonded fractions per theory; collision counts;
MD outcomes.
"""

import numpy as np

from .series import curves, fmt

QUALITY_LEVELS = (0.5, 0.9, 0.99)
QUALITY_SAMPLES = 5  # sample times of Q shown per curve when it has many
QUALITY_ALL_ROWS = 12  # up to this many samples, all are shown


class Cell:
    def __init__(self, text, value=None):
        self.text = text
        self.value = value  # the full-precision number behind the text, if any


class KeyTable:
    def __init__(self, title, source, header, rows, note=""):
        self.title = title
        self.source = source  # node.port, or "" for several
        self.header = header  # column titles (with units)
        self.rows = rows  # lists of Cell
        self.note = note


def number_cell(v, unit="1"):
    if isinstance(v, str):
        return Cell(v)
    return Cell(fmt(v, unit), float(v) if np.isfinite(float(v)) else None)


def time_to_reach(t, q, level):
    """The first time Q reaches `level`, by linear interpolation between the samples that
    bracket it (Q is sampled, not known between samples). None when it never does; t[0] when
    the first sample already does."""
    t = np.asarray(t, dtype=float)
    q = np.asarray(q, dtype=float)
    above = np.nonzero(q >= level)[0]
    if above.size == 0:
        return None
    i = above[0]
    if i == 0:
        return float(t[0])
    t0, t1, q0, q1 = t[i - 1], t[i], q[i - 1], q[i]
    return float(t0 + (level - q0) * (t1 - t0) / (q1 - q0))


def _quality(table):
    out = []
    unit = table.unit("t")
    bounds = [n for n in table.names if n.startswith("Q_") and not table.is_text(n)]
    reach_rows, sample_rows = [], []
    for c in curves(table, x="t"):
        order = np.argsort(table.columns["t"][c.rows].astype(float), kind="stable")
        rows = c.rows[order]
        t = table.columns["t"][rows].astype(float)
        q = table.columns["Q"][rows].astype(float)
        row = [Cell(c.label or "—")]
        for level in QUALITY_LEVELS:
            tr = time_to_reach(t, q, level)
            row.append(number_cell(tr, unit) if tr is not None
                       else Cell(f"not by {fmt(t[-1], unit)}"))
        row += [number_cell(q[-1]), number_cell(t[-1], unit)]
        reach_rows.append(row)
        # Every row when the component sampled a few requested times, else a few samples.
        picks = (range(len(t)) if len(t) <= QUALITY_ALL_ROWS
                 else sorted(set(np.linspace(0, len(t) - 1, QUALITY_SAMPLES).round().astype(int))))
        for i in picks:
            sample_rows.append([Cell(c.label or "—"), number_cell(t[i], unit), number_cell(q[i])]
                               + [number_cell(table.columns[b][rows[i]]) for b in bounds])
    header = ["curve"] + [f"t at Q = {lv:g}" for lv in QUALITY_LEVELS] + ["Q at the end", "t end"]
    out.append(KeyTable("Time to reach a coating quality", table.source, header, reach_rows,
                        "linear interpolation between the samples that bracket the level"))
    out.append(KeyTable("Coating quality at a few times", table.source,
                        ["curve", "t", "Q"] + bounds, sample_rows))
    return out


def _columns(table, title, wanted, max_rows=50):
    cols = list(table.sweep) + [c for c in wanted if c in table.columns and c not in table.sweep]
    header = [c if table.unit(c) == "1" else f"{c} [{table.unit(c)}]" for c in cols]
    rows = []
    for i in range(min(table.rows, max_rows)):
        rows.append([number_cell(table.columns[c][i]) if not table.is_text(c)
                     else Cell(str(table.columns[c][i])) for c in cols])
    note = f"first {max_rows} of {table.rows} rows" if table.rows > max_rows else ""
    return KeyTable(title, table.source, header, rows, note)


def key_numbers(results):
    """The key tables, the coating answer (scalars such as the coating time, then Q) first."""
    out = []
    if results.scalars:
        rows = [[Cell(s.source), number_cell(s.value, s.unit)] for s in results.scalars]
        out.append(KeyTable("Scalar outputs", "", ["output", "value"], rows))
    kinds = [
        (lambda t: t.has("t", "Q") and not t.is_text("Q"), _quality),
        # A swept scalar is stored as a table: its values under the port's name, one per sweep
        # point, with the swept parameters beside them.
        (lambda t: t.port in t.columns and not t.is_text(t.port) and t.rows <= 50,
         lambda t: [_columns(t, f"{t.port} per sweep point", [t.port])]),
        (lambda t: t.has("v_crit"), lambda t: [_columns(t, "Critical sticking velocity", [
            "molecules", "diameter", "offset", "v_crit", "v_spread", "v_stick", "v_nonstick"])]),
        (lambda t: t.has("theory", "fraction_bonded"),
         lambda t: [_columns(t, "Bonded fraction per contact theory", [
             "theory", "separation_theory", "F_sep", "collisions", "bonded", "fraction_bonded"])]),
        (lambda t: t.has("pair", "count") and t.is_text("pair") and t.rows <= 50,
         lambda t: [_columns(t, "Collision counts", ["pair", "count"])]),
        (lambda t: t.has("outcome") and t.is_text("outcome") and t.rows <= 50,
         lambda t: [_columns(t, "MD collision outcome", [
             "seed_index", "velocity", "outcome", "final_relative_velocity", "restitution",
             "contact_time", "evaporated"])]),
    ]
    done = set()
    for matches, make in kinds:
        for t in results.tables:
            if t.rows and t.source not in done and matches(t):
                out += make(t)
                done.add(t.source)
    return out
