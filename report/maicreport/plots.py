"""The plots, each chosen by the columns a table has (not by which component wrote it), so that
any workflow's results.h5 gets the plots its tables support and no others.

Recognised tables (first match wins):
  coverage        t, theta, theta_low,        the coverage theta(t) with its band shaded; the
                  theta_high                  node's headline attainable coverage as a line and
                                              its comparison's measured points with error bars
                                              (coating.coverage); log time axis beyond a
                                              factor 20, log theta axis beyond two decades
  comparison      t, measured, uncertainty,   measured against predicted coverage, when its node
                  theta, theta_low, theta_high  has no coverage table (else drawn in that plot)
  headline        quantity, coverage, t,      not drawn itself: the coverage plot's attainable
                  t_low, t_high               line (its last row, t = inf, holds the coverage band)
  transfer curve  coverage_in_gap, P_t        P_t (and P_t_disc_guests) against the coverage in
                                              the gap (coating.coverage)
  quality         t, Q                        coating quality Q(t) (coating.alonso_quality);
                                              log t and log Q axes beyond two decades
  collision log   pair, normal_velocity,      velocity and peak-force distributions per pair,
                  max_normal_force            each pair in its colour for the whole report
                                              (dem.device, io.read_csv with schema collisions)
  bonds           max_normal_force, F_vdw_<t> contact radius / depth and vdW force per contact
                                              theory against the separation force
                                              (impact.guest_host); with a coverage column (the
                                              coverage levels of load sharing) one level only,
                                              the highest, named in the caption
  number density  time, species, cell,        mean and final vertical profile per species
                  fraction                    (dem.device)
  mean speeds     time, species, translational   against time (dem.device)
  speed histograms  time, species, translational_lower/_upper/_count   per species and time
  MD history      time, relative_velocity     relative velocity (and separation) against time
                                              (md.collision)
  sticking ladder diameter, v_md, v_fit,      MD critical velocity against diameter with the
                  v_law                       Thornton-Ning law and the calibrated fit
                                              (impact.sticking_law's ladder_fit)
                  diameter, v_crit, v_law     the same without the fit (md.critical_velocity
                  (>= 2 diameters)            joined over a sweep of molecules)
  swept scalar    <port> and the swept        the scalar against the first swept parameter,
                  columns only                one line per value of the second, one figure
                                              per value of any further ones
"""

import re

import matplotlib

matplotlib.use("Agg")  # files only: no display, and the same pixels everywhere
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import MaxNLocator, NullLocator  # noqa: E402

from .series import attainable_row, curves, fmt, rows_at  # noqa: E402

MAX_SERIES = 8  # lines in one axes before the rest are left out (and the caption says so)
MAX_FIGURES = 4  # figures per table and kind (sweep groups beyond are left out, said so)

plt.rcParams.update({"figure.dpi": 100, "savefig.dpi": 100, "font.size": 10,
                     "axes.grid": True, "grid.alpha": 0.3})


class Figure:
    def __init__(self, kind, source, file, title, caption, also=()):
        self.kind = kind  # e.g. "quality", "collision_force"
        self.source = source  # node.port
        self.file = file  # file name inside the output directory
        self.title = title
        self.caption = caption
        self.also = tuple(also)  # node.port of other tables the figure shows


def _safe(name):
    return re.sub(r"[^A-Za-z0-9_.-]", "_", name)


class Canvas:
    """Names and writes the PNG files of one report, and holds what its figures share: the
    colour of each collision pair (pair_colors)."""

    def __init__(self, out_dir, pair_colors=None):
        self.out_dir = out_dir
        self.figures = []
        self.pair_colors = pair_colors or {}

    def pair_color(self, pair):
        return self.pair_colors.get(pair)

    def save(self, fig, table, kind, title, caption, index=None, also=()):
        name = f"{_safe(table.node)}.{_safe(table.port)}.{kind}"
        name += f".{index + 1}.png" if index is not None else ".png"
        fig.suptitle(title, fontsize=11)
        fig.tight_layout()
        # No Software/time metadata: the same results give byte-identical PNGs.
        fig.savefig(self.out_dir / name, format="png", metadata={"Software": None})
        plt.close(fig)
        self.figures.append(Figure(kind, table.source, name, title, caption, also))


def pair_colors(results):
    """One colour per collision pair (the text values of every `pair` column in the results,
    sorted), for the whole report: a figure that lacks a pair (a sweep point without
    magnet-wall collisions, another node's log) must not shift the others' colours, so a pair
    is the same colour in every figure. The palette is matplotlib's default cycle; beyond its
    length the colours repeat."""
    names = set()
    for t in results.tables:
        if "pair" in t.columns and t.is_text("pair") and t.rows:
            names.update(str(v) for v in np.unique(t.columns["pair"].astype(str)))
    palette = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    return {name: palette[i % len(palette)] for i, name in enumerate(sorted(names))}


def _log_x(ax):
    # No minor ticks: on histograms spanning many decades they cost most of the drawing time.
    ax.set_xscale("log")
    ax.xaxis.set_minor_locator(NullLocator())


DECADES = 100.0  # max/min of an axis's positive values beyond which it is drawn logarithmic


def _positive(arrays):
    """The finite positive values of all arrays, as one float array."""
    v = [np.asarray(a, dtype=float).ravel() for a in arrays]
    v = np.concatenate(v) if v else np.array([])
    return v[np.isfinite(v) & (v > 0)]


def _spans_decades(arrays):
    """Whether the finite positive values of the arrays span more than two decades."""
    pos = _positive(arrays)
    return bool(pos.size) and pos.max() / pos.min() > DECADES


def _fraction_axis(ax, arrays, what, linear_top):
    """The y axis of a fraction that grows with time (Q, theta). The rule: logarithmic when the
    positive plotted values span more than two decades (max/min > 100), where a linear axis
    would squeeze everything but the last decade of the rise into the bottom pixels; linear
    from 0 to linear_top otherwise, where it reads directly as a fraction. Returns the
    caption's sentence on it ("" when linear)."""
    if not _spans_decades(arrays):
        ax.set_ylim(0, linear_top)
        return ""
    pos = _positive(arrays)
    values = np.concatenate([np.asarray(a, dtype=float).ravel() for a in arrays])
    hidden = int(np.sum(np.isfinite(values) & (values <= 0)))
    ax.set_yscale("log")
    ax.set_ylim(pos.min() / 1.5, min(1.05, 1.5 * pos.max()))
    return (f" Logarithmic {what} axis: the plotted values span more than two decades "
            f"({fmt(pos.min())} to {fmt(pos.max())})"
            + (f"; {hidden} value(s) ≤ 0 lie below the axis." if hidden else "."))


def _label(text, unit):
    return text if unit in ("1", "") else f"{text} [{unit}]"


def _left_out(shown, total, what):
    return f" Only the first {shown} of {total} {what} are shown." if total > shown else ""


def _log_bins(arrays, per_decade=10, max_bins=60):
    """Log-spaced edges over the positive values of all arrays (None when there are none):
    collision speeds and forces span decades."""
    pos = [a[np.isfinite(a) & (a > 0)] for a in arrays]
    pos = np.concatenate(pos) if pos else np.array([])
    if pos.size == 0:
        return None
    lo, hi = pos.min(), pos.max()
    if lo == hi:
        lo, hi = lo / 1.5, hi * 1.5
    n = int(np.clip(np.ceil(np.log10(hi / lo) * per_decade), 5, max_bins))
    return np.logspace(np.log10(lo), np.log10(hi), n + 1)


def _step_hist(ax, values, bins, label, color=None):
    """A step histogram of the positive values; zeros and non-finite ones are counted in the
    label, since a log axis cannot show them. color None: the axes' next colour."""
    values = np.asarray(values, dtype=float)
    finite = np.isfinite(values)
    zeros = int(np.sum(finite & (values <= 0)))
    bad = int(np.sum(~finite))
    extra = [f"{zeros} ≤ 0"] if zeros else []
    extra += [f"{bad} non-finite"] if bad else []
    text = f"{label} (n = {len(values)}{', ' + ', '.join(extra) if extra else ''})"
    pos = values[finite & (values > 0)]
    if bins is not None and pos.size:
        ax.hist(pos, bins=bins, histtype="step", linewidth=1.5, label=text, color=color)
    else:
        ax.plot([], [], label=text, color=color)


def _groups(table, by=(), x=None):
    """The table's sweep groups (one figure each), each with its curves split by `by`."""
    sweep_curves = curves(table, x=None, distinguish=False) if table.sweep else None
    if not sweep_curves:
        return [(None, "", curves(table, x=x, by=by))]
    out = []
    for g in sweep_curves:
        sub = _Subset(table, g.rows)
        out.append((g, g.label, curves(sub, x=x, by=by)))
    return out


class _Subset:
    """A view of some rows of a table, with the same interface as Table for curves()."""

    def __init__(self, table, rows, keep_sweep=False):
        self.node, self.port, self.names = table.node, table.port, table.names
        self.columns = {k: v[rows] for k, v in table.columns.items()}
        self.units, self.meta = table.units, table.meta
        self.sweep = list(table.sweep) if keep_sweep else []
        self.source = table.source

    @property
    def rows(self):
        return len(next(iter(self.columns.values()))) if self.columns else 0

    def has(self, *names):
        return all(n in self.columns for n in names)

    def is_text(self, name):
        return self.columns[name].dtype == object

    def unit(self, name):
        return self.units.get(name, "1")


def _for_groups(canvas, table, kind, draw, by=(), x=None):
    groups = _groups(table, by=by, x=x)
    for i, (g, glabel, cs) in enumerate(groups[:MAX_FIGURES]):
        sub = _Subset(table, g.rows) if g is not None else table
        title, caption = draw(sub, cs, glabel)
        caption += _left_out(MAX_FIGURES, len(groups), "sweep points") if i == 0 else ""
        canvas.save(plt.gcf(), table, kind, title, caption, index=i if len(groups) > 1 else None)


# --- coverage --------------------------------------------------------------------------------


def _numeric(t, *names):
    return t.has(*names) and not any(t.is_text(n) for n in names)


def is_coverage(t):
    return _numeric(t, "t", "theta", "theta_low", "theta_high") and "measured" not in t.columns


def is_comparison(t):
    return _numeric(t, "t", "measured", "uncertainty", "theta")


def is_headline(t):
    return (t.has("quantity", "coverage", "t", "t_low", "t_high") and t.is_text("quantity")
            and _numeric(t, "coverage", "t", "t_low", "t_high"))


def _sibling(results, t, matches):
    """The first other table of t's node that `matches` (with rows)."""
    for s in results.tables:
        if s.node == t.node and s.port != t.port and s.rows and matches(s):
            return s
    return None


def _f(t, name, rows):
    return np.asarray(t.columns[name][rows], dtype=float)


def _meta_item(meta, key):
    """'key: value' of a meta entry, without repeating the key when the value starts with it."""
    value = meta[key]
    return value if value.startswith(key) else f"{key}: {value}"


def _fitted(*tables):
    for t in tables:
        if t is not None and t.meta.get("fitted"):
            return t.meta["fitted"]
    return ""


def plot_coverage(canvas, t, results):
    """theta(t) with its band; the headline's attainable coverage; the measured points."""
    if is_comparison(t):  # a comparison whose node has no coverage table: the curve is its own
        cov, cmp = None, t
    else:
        cov, cmp = t, _sibling(results, t, is_comparison)
    base = cov if cov is not None else cmp
    head = _sibling(results, base, is_headline)
    cs = curves(base, distinguish=False)  # one curve per sweep point
    # Times of seconds to hours: a log axis when they span more than a factor 20 (1 min to 1 h
    # reads better on it: the rise is early), so always beyond two decades.
    times = [base.columns["t"].astype(float)] + ([cmp.columns["t"].astype(float)] if cmp else [])
    times = np.concatenate(times)
    pos = times[np.isfinite(times) & (times > 0)]
    log = bool(pos.size) and pos.max() / pos.min() > 20
    fig, ax = plt.subplots(figsize=(8, 4.8))
    tops, notes, dropped, banded = [], [], 0, False
    drawn = []  # every value drawn against the y axis, for its choice (_fraction_axis)
    for k, c in enumerate(cs[:MAX_SERIES]):
        color = f"C{k}"
        name = f" ({c.label})" if c.label else ""
        parts = [(base, c.rows)]
        if cov is not None and cmp is not None:
            parts.append((cmp, rows_at(cmp, c.key)))  # the prediction at the measured times too
        x = np.concatenate([_f(tb, "t", r) for tb, r in parts])
        y = np.concatenate([_f(tb, "theta", r) for tb, r in parts])
        lo = np.concatenate([_f(tb, "theta_low", r) if "theta_low" in tb.columns
                             else np.full(len(r), np.nan) for tb, r in parts])
        hi = np.concatenate([_f(tb, "theta_high", r) if "theta_high" in tb.columns
                             else np.full(len(r), np.nan) for tb, r in parts])
        order = np.argsort(x, kind="stable")
        x, y, lo, hi = x[order], y[order], lo[order], hi[order]
        keep = np.isfinite(x) & ((x > 0) if log else True)
        keep &= np.append(True, np.diff(x) > 0)  # a time in both tables once
        dropped += int(np.sum(~(x > 0) & np.isfinite(x))) if log else 0
        x, y, lo, hi = x[keep], y[keep], lo[keep], hi[keep]
        band = np.isfinite(lo) & np.isfinite(hi)
        if band.any():
            banded = True
            ax.fill_between(x, np.where(band, lo, y), np.where(band, hi, y), where=band,
                            color=color, alpha=0.22, linewidth=0,
                            label=f"5–95 % band{name}")
            tops.append(np.nanmax(hi[band]))
            drawn += [lo[band], hi[band]]
        ax.plot(x, y, "o-", color=color, markersize=3.5, label=f"theta{name}")
        drawn.append(y)
        tops.append(np.nanmax(y) if y.size else 0.0)
        if head is not None:
            r = attainable_row(head, rows_at(head, c.key))
            if r is not None:
                a = float(head.columns["coverage"][r])
                a_lo, a_hi = float(head.columns["t_low"][r]), float(head.columns["t_high"][r])
                band_text = (f" (5–95 %: {fmt(a_lo)}–{fmt(a_hi)})"
                             if np.isfinite(a_lo) and np.isfinite(a_hi) else "")
                ax.axhline(a, color=color, linestyle="--", linewidth=1.1,
                           label=f"attainable {fmt(a)}{band_text}{name}")
                tops.append(a)
                drawn.append([a])
                notes.append(f"attainable{name} {fmt(a)}{band_text}")
        if cmp is not None:
            r = rows_at(cmp, c.key) if cov is not None else c.rows
            if len(r):
                mx, my, mu = _f(cmp, "t", r), _f(cmp, "measured", r), _f(cmp, "uncertainty", r)
                ok = np.isfinite(mx) & ((mx > 0) if log else True)
                dropped += int(np.sum(~ok))
                ax.errorbar(mx[ok], my[ok], yerr=mu[ok], fmt="s", color="k" if len(cs) == 1
                            else color, markersize=5, markerfacecolor="white", capsize=3,
                            label=f"measured ± uncertainty{name}", zorder=3)
                tops.append(np.nanmax(my[ok] + mu[ok]) if ok.any() else 0.0)
                drawn.append(my[ok])
    if log:
        _log_x(ax)
    ax.set_xlabel(_label("processing time t", base.unit("t")))
    ax.set_ylabel("theta (projected coverage of the hosts)")
    top = max([v for v in tops if np.isfinite(v)] + [0.0])
    log_theta = _fraction_axis(ax, drawn, "theta", min(1.02, max(0.05, 1.12 * top)))
    ax.legend(fontsize=8, loc="best")

    src = base.source
    caption = (f"The coverage theta(t) of the hosts by bonded guests from {src}"
               f" ({len(cs)} curve(s), {base.rows} rows"
               + (f", with the model's prediction at the measured times of {cmp.source}"
                  if cov is not None and cmp is not None and cmp.rows else "")
               + "; markers: the computed times, joined by straight lines)")
    model = [_meta_item(base.meta, k) for k in ("saturation", "loose_in_gap", "dose")
             if base.meta.get(k)]
    caption += (f"; {'; '.join(model)}." if model else ".")
    if banded:
        why = base.meta.get("band", "")
        caption += " Shaded: the 5–95 % band" + (f" ({why})." if why else ".")
    else:
        caption += " No band (no replicates)."
    if notes:
        caption += (f" Dashed: the attainable coverage (t → ∞) from {head.source}: "
                    + "; ".join(notes) + ".")
    also = [head.source] if notes else []
    if cmp is not None and cmp.rows:
        diff = (_f(cmp, "difference", slice(None)) if _numeric(cmp, "difference")
                else _f(cmp, "theta", slice(None)) - _f(cmp, "measured", slice(None)))
        worst = float(np.nanmax(np.abs(diff))) if np.isfinite(diff).any() else float("nan")
        fitted = _fitted(cmp, cov)
        caption += (f" Squares: the measured coverage ± its uncertainty ({cmp.rows} points, "
                    f"{cmp.source}); max |theta − measured| = {fmt(worst)}"
                    + (f"; fitted: {fitted}" if fitted else "") + ".")
        if fitted and fitted != "nothing fitted":
            caption += " The curve is fitted to these points: it is not a prediction of them."
        if cov is not None:
            also.append(cmp.source)
    if log:
        caption += " Logarithmic time axis" + (f" ({dropped} point(s) at t ≤ 0 left out)."
                                               if dropped else ".")
    caption += log_theta + _left_out(MAX_SERIES, len(cs), "curves")
    fitted = _fitted(cmp, cov)
    title = "Coverage theta(t)" + (" — FITTED" if fitted and fitted != "nothing fitted" else "")
    canvas.save(fig, base, "coverage", title, caption, also=also)


def is_transfer_curve(t):
    return _numeric(t, "coverage_in_gap", "P_t")


def plot_transfer_curve(canvas, t, results):
    cs = curves(t, x="coverage_in_gap")
    disc = _numeric(t, "P_t_disc_guests")
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax2 = ax.twinx() if disc else None
    handles = []
    for k, c in enumerate(cs[:MAX_SERIES]):
        name = f" ({c.label})" if c.label else ""
        x = _f(t, "coverage_in_gap", c.rows)
        handles += ax.plot(x, _f(t, "P_t", c.rows), "o-", color=f"C{k}", label=f"P_t{name}")
        if disc:
            handles += ax2.plot(x, _f(t, "P_t_disc_guests", c.rows), "s--",
                                color=f"C{k}" if len(cs) > 1 else "C1",
                                markerfacecolor="none", label=f"P_t_disc_guests{name}")
    ax.set_xlabel("coverage in the gap theta_gap")
    ax.set_ylabel("P_t (a pressed guest bonds and sticks)")
    ax.set_xlim(0, 1.02)  # the levels within the whole range of coverages
    ax.set_ylim(bottom=0)
    if disc:
        ax2.set_ylabel("P_t_disc_guests = <p rho_l² / r_g²>")
        ax2.set_ylim(bottom=0)
        ax2.grid(False)
    ax.legend(handles=handles, fontsize=8, loc="best")
    caption = (f"{t.source}: P_t, the mean over the collisions of the probability that the pressed "
               "guest bonds and sticks, at each coverage level at which the collisions' forces "
               "were shared (circles"
               + (", left axis); P_t_disc_guests, the same weighted by the loaded disc in guest "
                  "areas rho_l² / r_g² (squares, right axis)" if disc else ")")
               + ". The coverage model interpolates linearly between the levels and holds the "
               "end values beyond." + _left_out(MAX_SERIES, len(cs), "curves"))
    canvas.save(fig, t, "transfer_curve", "Transfer probability P_t against the coverage in "
                "the gap", caption)


# --- quality ---------------------------------------------------------------------------------


def is_quality(t):
    return t.has("t", "Q") and not t.is_text("t") and not t.is_text("Q")


def plot_quality(canvas, t, results):
    # One axes for every curve: the curves of a sweep are compared, not looked at apart. The
    # bounds a component may add (Q_hex, Q_rnd: Q with the extreme site counts) are drawn thin
    # in the curve's colour.
    cs = curves(t, x="t")
    bounds = [n for n in t.names if n.startswith("Q_") and not t.is_text(n)]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    drawn = []  # the Q values drawn, for the choice of the y axis
    for k, c in enumerate(cs[:MAX_SERIES]):
        x = t.columns["t"][c.rows]
        ax.plot(x, t.columns["Q"][c.rows], "o-" if len(c.rows) < 30 else "-", color=f"C{k}",
                markersize=3, label=c.label or "Q")
        drawn.append(t.columns["Q"][c.rows])
        for b, style in zip(bounds, ("--", ":", "-.")):
            ax.plot(x, t.columns[b][c.rows], style, color=f"C{k}", linewidth=0.9,
                    label=f"{c.label}: {b}" if c.label else b)
            drawn.append(t.columns[b][c.rows])
    # Requested times often run from seconds to hours: a log time axis beyond two decades (the
    # same rule as the y axis, _fraction_axis); t = 0 is then not shown.
    log_t = _spans_decades([t.columns["t"]])
    if log_t:
        ax.set_xscale("log")
    ax.set_xlabel(_label("t", t.unit("t")))
    ax.set_ylabel("Q (coated fraction of the host surface)")
    log_q = _fraction_axis(ax, drawn, "Q", 1.02)
    ax.legend(fontsize=8)
    caption = (f"Q against time from {t.source} ({t.rows} rows, {len(cs)} curve(s))"
               + (f"; thin lines: {', '.join(bounds)}" if bounds else "") + "."
               + (" Logarithmic time axis (the times span more than two decades)." if log_t
                  else "")
               + log_q + _left_out(MAX_SERIES, len(cs), "curves"))
    canvas.save(fig, t, "quality", "Coating quality Q(t)", caption)


# --- collision log ---------------------------------------------------------------------------


def is_collision_log(t):
    return t.has("pair", "normal_velocity", "max_normal_force") and t.is_text("pair")


def plot_collisions(canvas, t, results):
    stiffness = "; ".join(f"{k} = {v}" for k, v in sorted(t.meta.items())
                          if k.startswith("stiffness") or k == "contact_model")
    for column, kind, what in (("normal_velocity", "collision_velocity", "normal impact velocity"),
                               ("max_normal_force", "collision_force", "peak normal force")):

        def draw(sub, cs, glabel, column=column, what=what, kind=kind):
            fig, ax = plt.subplots(figsize=(8, 4.5))
            data = [sub.columns[column][c.rows] for c in cs[:MAX_SERIES]]
            bins = _log_bins(data)
            for c, d in zip(cs, data):
                pair = dict(c.key).get("pair")
                _step_hist(ax, d, bins, c.label.replace("pair = ", "") or "all",
                           color=canvas.pair_color(pair))
            _log_x(ax)
            ax.set_xlabel(_label(what, sub.unit(column)))
            ax.set_ylabel("collisions per bin")
            ax.legend(fontsize=8)
            counts = ", ".join(f"{c.label.replace('pair = ', '')} {len(c.rows)}" for c in cs)
            title = f"Collision {what} distribution" + (f" — {glabel}" if glabel else "")
            caption = (f"{sub.rows} collisions in {t.source} ({counts}); log-spaced bins."
                       + (f" The peak force depends on the contact stiffness: {stiffness}."
                          if stiffness and kind == "collision_force" else "")
                       + _left_out(MAX_SERIES, len(cs), "pairs"))
            return title, caption

        _for_groups(canvas, t, kind, draw, by=("pair",))


# --- guest-host bonds ------------------------------------------------------------------------


def _theories(t):
    return [n[len("F_vdw_"):] for n in t.names
            if n.startswith("F_vdw_") and not re.fullmatch(r"F_vdw_q\d+", n)]


def is_bonds(t):
    return t.has("max_normal_force") and bool(_theories(t))


def _separation_force(results, t, sub, theory):
    """The separation force a theory's attraction is compared with: the bond summary's row for
    the theory (same node, same sweep point) when there is one, else the table's F_sep_<theory>
    column; None when neither exists."""
    for s in results.tables:
        if s.node != t.node or not s.has("theory", "F_sep") or not s.is_text("theory"):
            continue
        for i in range(s.rows):
            if s.columns["theory"][i] != theory:
                continue
            if ("coverage" in s.columns and "coverage" in sub.columns and sub.rows
                    and s.columns["coverage"][i] != sub.columns["coverage"][0]):
                continue  # another coverage level's row
            if all(c in sub.columns and sub.rows and sub.columns[c][0] == s.columns[c][i]
                   for c in s.sweep):
                name = s.columns["separation_theory"][i] if s.has("separation_theory") else theory
                return float(s.columns["F_sep"][i]), f"F_sep ({name})"
    col = f"F_sep_{theory}"
    if col in sub.columns and sub.rows:
        return float(np.median(sub.columns[col])), f"F_sep ({theory})"
    return None


def _one_level(t):
    """The rows of a bonds table at one coverage level, the highest (the most guests sharing each
    force), and the caption's sentence on it: the levels are the same collisions evaluated
    again, so drawing them together would count each collision once per level. A table without
    a coverage column is used whole."""
    if "coverage" not in t.columns or t.is_text("coverage") or not t.rows:
        return t, ""
    cov = t.columns["coverage"].astype(float)
    levels = np.unique(cov[np.isfinite(cov)])
    if len(levels) <= 1:
        shared = len(levels) == 1 and levels[0] != 0
        return t, (f" The forces are shared at coverage level {fmt(levels[0])}." if shared
                   else "")
    top = levels[-1]
    view = _Subset(t, np.nonzero(cov == top)[0], keep_sweep=True)
    return view, (f" Coverage level {fmt(top)} only, the highest of the {len(levels)} levels "
                  f"({', '.join(fmt(v) for v in levels)}) at which the same collisions were "
                  "evaluated (the key numbers give the bonded fraction at every level).")


def plot_bonds(canvas, t_all, results):
    t, level_note = _one_level(t_all)
    theories = _theories(t)
    radii = [n for n in t.names if (n.startswith("a_") or n == "r_p") and t.unit(n) == "m"]
    depths = [n for n in t.names if (n.startswith("H_") or n.startswith("delta_"))
              and t.unit(n) == "m"]
    try:
        guest_radius = float(t.meta.get("guest_radius", "nan"))
    except ValueError:
        guest_radius = float("nan")

    def deformation(sub, cs, glabel):
        panels = [p for p in ((radii, "contact radius"), (depths, "depth / approach")) if p[0]]
        fig, axes = plt.subplots(1, len(panels), figsize=(5 * len(panels) + 1, 4.5), squeeze=False)
        for ax, (cols, what) in zip(axes[0], panels):
            data = [sub.columns[c] for c in cols]
            bins = _log_bins(data)
            for c, d in zip(cols, data):
                _step_hist(ax, d, bins, c)
            if np.isfinite(guest_radius) and what == "contact radius":
                ax.axvline(guest_radius, color="k", linestyle="--", linewidth=1,
                           label=f"guest radius {fmt(guest_radius, 'm')}")
            _log_x(ax)
            ax.set_xlabel(_label(what, "m"))
            ax.set_ylabel("collisions per bin")
            ax.legend(fontsize=7)
        title = "Guest deformation per contact theory" + (f" — {glabel}" if glabel else "")
        caption = (f"{sub.rows} collisions in {t.source}: contact radius and depth of a guest "
                   "carrying each collision's peak force, per theory; log-spaced bins."
                   + level_note)
        return title, caption

    def vdw(sub, cs, glabel):
        n = len(theories)
        cols_n = min(3, n)
        rows_n = (n + cols_n - 1) // cols_n
        fig, axes = plt.subplots(rows_n, cols_n, figsize=(4 * cols_n + 1, 3.3 * rows_n + 0.6),
                                 squeeze=False)
        data = [sub.columns["F_vdw_" + th] for th in theories]
        seps = [_separation_force(results, t, sub, th) for th in theories]
        bins = _log_bins(data + [np.array([s[0]]) for s in seps if s])
        notes = []
        for k, (th, d, sep) in enumerate(zip(theories, data, seps)):
            ax = axes[k // cols_n][k % cols_n]
            _step_hist(ax, d, bins, f"F_vdw_{th}")
            if sep:
                ax.axvline(sep[0], color="C3", linestyle="--", linewidth=1.2,
                           label=f"{sep[1]} = {fmt(sep[0], 'N')}")
            bonded = f"bonded_{th}"
            if bonded in sub.columns and sub.rows:
                frac = float(np.mean(sub.columns[bonded]))
                ax.set_title(f"{th}: bonded {100 * frac:.3g} %", fontsize=10)
                notes.append(f"{th} {100 * frac:.3g} %")
            else:
                ax.set_title(th, fontsize=10)
            _log_x(ax)
            ax.set_xlabel(_label("vdW attraction", "N"), fontsize=9)
            ax.legend(fontsize=7)
        for k in range(n, rows_n * cols_n):
            axes[k // cols_n][k % cols_n].set_visible(False)
        title = "vdW force per theory against the separation force" + (
            f" — {glabel}" if glabel else "")
        caption = (f"{sub.rows} collisions in {t.source}: the vdW attraction with each theory's "
                   "contact radius; the dashed line is the force that separates the guest "
                   "(a guest stays bonded when its attraction exceeds it)."
                   + (f" Bonded: {', '.join(notes)}." if notes else "") + level_note)
        return title, caption

    if radii or depths:
        _for_groups(canvas, t, "deformation", deformation)
    _for_groups(canvas, t, "vdw_force", vdw)


# --- DEM observables -------------------------------------------------------------------------


def is_number_density(t):
    return t.has("time", "species", "cell", "fraction") and t.is_text("species")


def plot_number_density(canvas, t, results):
    def draw(sub, cs, glabel):
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for k, c in enumerate(cs[:MAX_SERIES]):
            cell = sub.columns["cell"][c.rows].astype(int)
            frac = sub.columns["fraction"][c.rows].astype(float)
            time = sub.columns["time"][c.rows].astype(float)
            cells = np.unique(cell)
            mean = np.array([frac[cell == j].mean() for j in cells])
            last = time == time.max()
            final = np.array([frac[last & (cell == j)].mean() if np.any(last & (cell == j))
                              else np.nan for j in cells])
            name = c.label.replace("species = ", "")
            ax.plot(mean, cells, "o-", color=f"C{k}", label=f"{name}: mean over time")
            ax.plot(final, cells, "s--", color=f"C{k}", alpha=0.7,
                    label=f"{name}: at t = {fmt(time.max(), sub.unit('time'))}")
        ax.set_xlabel("fraction of the species in the cell")
        ax.set_ylabel("cell (0 = bottom)")
        ax.yaxis.set_major_locator(MaxNLocator(integer=True))
        ax.legend(fontsize=8)
        samples = len(np.unique(sub.columns["time"])) if sub.rows else 0
        title = "Number density per species" + (f" — {glabel}" if glabel else "")
        caption = (f"{t.source}: {samples} samples; {t.meta.get('cells', '')}".rstrip("; ")
                   + "." + _left_out(MAX_SERIES, len(cs), "species"))
        return title, caption

    _for_groups(canvas, t, "number_density", draw, by=("species",))


def is_field(t):
    return t.has("where", "x", "z", "B_peak", "grad_B_peak") and t.is_text("where")


def plot_field(canvas, t, results):
    """dem.device's field table: |B| amplitude on the box's vertical mid-plane (a map)."""

    def draw(sub, cs, glabel):
        where = sub.columns["where"]
        on = where == "slice"
        x = sub.columns["x"][on].astype(float)
        z = sub.columns["z"][on].astype(float)
        b = sub.columns["B_peak"][on].astype(float)
        xs, zs = np.unique(x), np.unique(z)
        grid = np.full((len(zs), len(xs)), np.nan)
        for xi, zi, bi in zip(x, z, b):
            grid[np.searchsorted(zs, zi), np.searchsorted(xs, xi)] = bi
        fig, ax = plt.subplots(figsize=(5, 6))
        mesh = ax.pcolormesh(xs * 1e3, zs * 1e3, grid * 1e3, shading="nearest", cmap="viridis")
        fig.colorbar(mesh, ax=ax, label="|B| amplitude [mT]")
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("z [mm] (up)")
        ax.set_aspect("equal")
        centre = sub.columns["B_peak"][where == "centre"].astype(float)
        c_text = f"{centre[0] * 1e3:.4g} mT at the box centre; " if len(centre) else ""
        title = "The coil's field on the box's mid-plane" + (f" — {glabel}" if glabel else "")
        caption = (f"{t.source}: {c_text}range {np.nanmin(grid) * 1e3:.4g}–"
                   f"{np.nanmax(grid) * 1e3:.4g} mT on the slice y = box/2 "
                   f"(largest |B| over a period; current {t.meta.get('current', '?')}).")
        return title, caption

    _for_groups(canvas, t, "field", draw)


def is_speed_distributions(t):
    return (t.has("time", "species", "translational_lower", "translational_upper",
                  "translational_count") and t.is_text("species"))


def plot_speed_distributions(canvas, t, results):
    parts = [p for p in ("translational", "rotational")
             if t.has(p + "_lower", p + "_upper", p + "_count")]

    def draw(sub, cs, glabel):
        fig, axes = plt.subplots(1, len(parts), figsize=(5 * len(parts) + 1, 4), squeeze=False)
        for ax, part in zip(axes[0], parts):
            for c in cs[:MAX_SERIES]:
                lower = sub.columns[part + "_lower"][c.rows].astype(float)
                upper = sub.columns[part + "_upper"][c.rows].astype(float)
                counts = sub.columns[part + "_count"][c.rows].astype(float)
                order = np.argsort(lower, kind="stable")
                edges = np.append(lower[order], upper[order][-1])
                ax.stairs(counts[order], edges, label=c.label.replace("species = ", ""))
            ax.set_xlabel(_label(f"|{'v' if part == 'translational' else 'omega'}|",
                                 sub.unit(part + "_lower")))
            ax.set_ylabel("particles per bin")
            ax.legend(fontsize=8)
        title = "Particle speed distributions" + (f" — {glabel}" if glabel else "")
        caption = (f"{t.source}: histograms of the particle speeds per species and sample time."
                   + _left_out(MAX_SERIES, len(cs), "histograms"))
        return title, caption

    _for_groups(canvas, t, "speed_distributions", draw, by=("species", "time"))


def is_mean_speeds(t):
    return t.has("time", "species", "translational") and t.is_text("species")


def plot_mean_speeds(canvas, t, results):
    cols = [c for c in ("translational", "rotational") if c in t.columns]

    def draw(sub, cs, glabel):
        fig, axes = plt.subplots(1, len(cols), figsize=(5 * len(cols) + 1, 4), squeeze=False)
        for ax, col in zip(axes[0], cols):
            for c in cs[:MAX_SERIES]:
                ax.plot(sub.columns["time"][c.rows], sub.columns[col][c.rows],
                        label=c.label.replace("species = ", ""))
            ax.set_xlabel(_label("time", sub.unit("time")))
            ax.set_ylabel(_label(f"mean {col} speed", sub.unit(col)))
            ax.legend(fontsize=8)
        title = "Mean speeds per species" + (f" — {glabel}" if glabel else "")
        return title, f"{t.source} ({t.rows} rows)." + _left_out(MAX_SERIES, len(cs), "species")

    _for_groups(canvas, t, "mean_speeds", draw, by=("species",))


def is_displacement(t):
    return t.has("time", "species", "mean_displacement") and t.is_text("species")


def plot_displacement(canvas, t, results):
    def draw(sub, cs, glabel):
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for c in cs[:MAX_SERIES]:
            ax.plot(sub.columns["time"][c.rows], sub.columns["mean_displacement"][c.rows],
                    label=c.label.replace("species = ", ""))
        ax.set_xlabel(_label("time after the switch-on", sub.unit("time")))
        ax.set_ylabel("mean displacement [particle diameters]")
        ax.legend(fontsize=8)
        title = "Mean displacement per species" + (f" — {glabel}" if glabel else "")
        caption = (f"{t.source}: the mean distance from the position at the switch-on over the "
                   "particle diameter (thesis Fig. 4.7)." + _left_out(MAX_SERIES, len(cs), "species"))
        return title, caption

    _for_groups(canvas, t, "displacement", draw, by=("species",))


def is_mixing_index(t):
    return t.has("time", "lacey")


def plot_mixing_index(canvas, t, results):
    def draw(sub, cs, glabel):
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for c in cs[:MAX_SERIES]:
            ax.plot(sub.columns["time"][c.rows], sub.columns["lacey"][c.rows], "o-", ms=3)
        ax.axhline(0.0, color="0.6", lw=0.8)
        ax.axhline(1.0, color="0.6", lw=0.8, ls="--")
        ax.set_xlabel(_label("time after the switch-on", sub.unit("time")))
        ax.set_ylabel("Lacey mixing index M")
        title = "Mixing of magnets and hosts" + (f" — {glabel}" if glabel else "")
        caption = (f"{t.source}: Lacey's index of the magnets among all particles over "
                   f"{t.meta.get('cells', 'the cells')} (0 segregated, about 1 random; no points "
                   "where it is undefined).")
        return title, caption

    _for_groups(canvas, t, "mixing_index", draw)


def is_sobol_indices(t):
    return t.has("input", "S1", "ST") and t.is_text("input") and "N" not in t.columns


def is_sobol_convergence(t):
    return t.has("N", "input", "S1", "ST") and t.is_text("input")


def plot_sobol_convergence(canvas, t, results):
    """uq.sobol's convergence table: each input's total index at N/4, N/2 and N base rows."""
    names = np.asarray(t.columns["input"]).astype(str)
    n = t.columns["N"].astype(float)
    st = t.columns["ST"].astype(float)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    order = list(dict.fromkeys(names))
    last = n == n.max()
    order.sort(key=lambda k: -float(st[last & (names == k)][0]))
    for i, k in enumerate(order):
        m = names == k
        ls = "-" if i < 10 else ":"
        ax.plot(n[m], st[m], "o" + ls, ms=3, label=k)
    ax.set_xscale("log", base=2)
    ax.set_xlabel("base rows N")
    ax.set_ylabel("total Sobol index ST")
    ax.legend(fontsize=7, ncol=2)
    title = "Convergence of the Sobol indices"
    caption = (f"{t.source}: the total index of each input estimated from the first N/4, N/2 and "
               "N base rows; estimates that still move between N/2 and N need more points.")
    canvas.save(fig, t, "sobol_convergence", title, caption)


def plot_sobol_indices(canvas, t, results):
    """uq.sobol's indices as a tornado chart: total and first-order index per input, with the
    bootstrap intervals, the most influential input on top."""

    def draw(sub, cs, glabel):
        names = list(sub.columns["input"])
        st = sub.columns["ST"].astype(float)
        s1 = sub.columns["S1"].astype(float)
        order = np.argsort(st)
        fig, ax = plt.subplots(figsize=(7, 1.2 + 0.45 * len(names)))
        y = np.arange(len(names))

        def err(col, lo, hi):
            if not sub.has(lo, hi):
                return None
            v = sub.columns[col].astype(float)[order]
            return [v - sub.columns[lo].astype(float)[order], sub.columns[hi].astype(float)[order] - v]

        ax.barh(y + 0.2, st[order], height=0.4, xerr=err("ST", "ST_low", "ST_high"),
                label="total ST", color="C0", capsize=3)
        ax.barh(y - 0.2, s1[order], height=0.4, xerr=err("S1", "S1_low", "S1_high"),
                label="first order S1", color="C1", capsize=3)
        ax.set_yticks(y)
        ax.set_yticklabels([names[i] for i in order])
        ax.set_xlabel("Sobol index")
        ax.axvline(0, color="0.5", lw=0.8)
        ax.legend(fontsize=8)
        title = "Sensitivity: Sobol indices" + (f" — {glabel}" if glabel else "")
        caption = (f"{t.source}: output {t.meta.get('output', '?')}, N = {t.meta.get('N', '?')} "
                   f"base rows; bars: the estimates, whiskers: the bootstrap intervals. "
                   f"{t.meta.get('method', '')}")
        return title, caption

    _for_groups(canvas, t, "sobol_indices", draw)


def is_statistics_band(t):
    """uq.statistics with group_by: per group value (e.g. theta at each t) its summary rows."""
    by = t.meta.get("group_by", "")
    return (by and t.has(by, "statistic", "value", "low", "high") and t.is_text("statistic")
            and _numeric(t, by, "value"))


def plot_statistics_band(canvas, t, results):
    """The band of a sampled output against the group column: the 5-95 % quantiles shaded, the
    median and the mean drawn (the Q(t) band of a sampled coverage)."""
    by, out = t.meta["group_by"], t.meta.get("output", "value")
    stat = np.asarray(t.columns["statistic"]).astype(str)
    x_all = t.columns[by].astype(float)
    v = t.columns["value"].astype(float)

    def pick(name):
        m = stat == name
        return x_all[m], v[m]

    x, q05 = pick("q05")
    _, q50 = pick("q50")
    _, q95 = pick("q95")
    xm, mean = pick("mean")
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.fill_between(x, q05, q95, alpha=0.3, color="C0", label="5-95 % of the samples")
    ax.plot(x, q50, "o-", color="C0", ms=3, label="median")
    ax.plot(xm, mean, "x--", color="C1", ms=4, label="mean")
    ax.set_xlabel(_label(by, t.unit(by)))
    ax.set_ylabel(_label(out, t.unit("value")))
    if by == "t" and float(np.nanmax(x)) / max(float(np.nanmin(x)), 1e-300) > 20:
        ax.set_xscale("log")
    ax.legend(fontsize=8)
    title = f"Band of {out} over the sampled inputs"
    caption = (f"{t.source}: the spread of {out} over the design's points ({t.meta.get('n', '?')} "
               f"per {by}): quantiles of the samples, not a confidence interval of one model.")
    canvas.save(fig, t, "statistics_band", title, caption)


def is_statistics_values(t):
    """uq.statistics's values (no groups): a histogram and an empirical CDF."""
    out = t.meta.get("output", "")
    return (out and not t.meta.get("group_by") and list(t.columns) == [out]
            and _numeric(t, out))


def plot_statistics_values(canvas, t, results):
    out = t.meta["output"]
    y = np.sort(t.columns[out].astype(float))
    y = y[np.isfinite(y)]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4))
    a1.hist(y, bins=max(5, min(40, int(np.sqrt(len(y))))), color="C0")
    a1.set_xlabel(_label(out, t.unit(out)))
    a1.set_ylabel("samples")
    a2.plot(y, (np.arange(len(y)) + 0.5) / len(y), color="C0")
    a2.set_xlabel(_label(out, t.unit(out)))
    a2.set_ylabel("fraction of samples below")
    stats = _sibling(results, t, lambda s: s.has("statistic", "value"))
    if stats is not None:
        names = list(np.asarray(stats.columns["statistic"]).astype(str))
        for q, ls in (("q05", ":"), ("q50", "--"), ("q95", ":")):
            if q in names:
                val = float(stats.columns["value"][names.index(q)])
                for ax in (a1, a2):
                    ax.axvline(val, color="C1", ls=ls, lw=1)
    title = f"Distribution of {out} over the sampled inputs"
    caption = (f"{t.source}: {len(y)} values (the design's points); lines: the 5, 50 and 95 % "
               "quantiles of the statistics table.")
    canvas.save(fig, t, "statistics_values", title, caption)


# --- MD --------------------------------------------------------------------------------------


def is_md_history(t):
    return t.has("time", "relative_velocity") and not t.is_text("relative_velocity")


def plot_md_history(canvas, t, results):
    cols = ["relative_velocity"] + (["separation"] if "separation" in t.columns else [])

    def draw(sub, cs, glabel):
        fig, axes = plt.subplots(1, len(cols), figsize=(5 * len(cols) + 1, 4), squeeze=False)
        for ax, col in zip(axes[0], cols):
            for c in cs[:MAX_SERIES]:
                ax.plot(sub.columns["time"][c.rows], sub.columns[col][c.rows],
                        label=c.label or None)
            ax.set_xlabel(_label("time", sub.unit("time")))
            ax.set_ylabel(_label(col.replace("_", " "), sub.unit(col)))
            if any(c.label for c in cs):
                ax.legend(fontsize=8)
        title = "MD relative velocity against time" + (f" — {glabel}" if glabel else "")
        caption = (f"{t.source}: centre-of-mass relative speed (and separation) of the two "
                   f"particles, {t.rows} samples." + _left_out(MAX_SERIES, len(cs), "runs"))
        return title, caption

    # One axes for every run: the runs of a velocity sweep are compared on one time axis.
    title, caption = draw(t, curves(t, x="time"), "")
    canvas.save(plt.gcf(), t, "md_relative_velocity", title, caption)


# --- sticking law --------------------------------------------------------------------------


def is_ladder_fit(t):
    return t.has("diameter", "v_md", "v_fit", "v_law")


def is_sticking_ladder(t):
    return (t.has("diameter", "v_crit", "v_law") and not t.is_text("v_crit")
            and len(np.unique(t.columns["diameter"])) >= 2)


def _ladder_axes(t, diameter, v, low, high, fit=None, note=""):
    order = np.argsort(diameter, kind="stable")
    d, v = diameter[order], v[order]
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    ax.errorbar(d, v, yerr=[v - low[order], high[order] - v], fmt="o", color="C0", capsize=3,
                label="MD (md.critical_velocity)")
    ax.plot(d, t.columns["v_law"][order].astype(float), "-", color="C1",
            label="Thornton & Ning V_s (LJ crystal's E*, rho, w)")
    if fit is not None:
        ax.plot(d, fit[order], "--", color="C2", label="calibrated law" + note)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(_label("particle diameter D", t.unit("diameter")))
    ax.set_ylabel(_label("critical sticking velocity", t.unit("v_law")))
    ax.legend(fontsize=8)
    return fig


def plot_ladder_fit(canvas, t, results):
    d = t.columns["diameter"].astype(float)
    v = t.columns["v_md"].astype(float)
    se = t.columns["v_md_ln_error"].astype(float) if "v_md_ln_error" in t.columns else 0 * v
    fig = _ladder_axes(t, d, v, v * np.exp(-se), v * np.exp(se), t.columns["v_fit"].astype(float))
    canvas.save(fig, t, "sticking_ladder", "Critical sticking velocity against size: MD and law",
                f"{t.source}: MD v_crit (geometric mean over seeds, +-1 standard error in ln) "
                f"against the particle diameter, with Thornton & Ning's V_s for the same spheres "
                f"and the law calibrated on these points ({t.rows} sizes).")


def plot_sticking_ladder(canvas, t, results):
    d = t.columns["diameter"].astype(float)
    v = t.columns["v_crit"].astype(float)
    ok = v > 0
    sub = _Subset(t, np.nonzero(ok)[0])
    low = sub.columns["v_stick"].astype(float) if "v_stick" in t.columns else v[ok]
    high = sub.columns["v_nonstick"].astype(float) if "v_nonstick" in t.columns else v[ok]
    fig = _ladder_axes(sub, d[ok], v[ok], low, high)
    canvas.save(fig, t, "sticking_ladder", "Critical sticking velocity against size: MD and law",
                f"{t.source}: MD v_crit (bars: the seeds' brackets) against the particle "
                f"diameter, with Thornton & Ning's V_s for the same spheres "
                f"({int(ok.sum())} of {t.rows} sizes bracketed).")


# --- a swept scalar against its swept parameters --------------------------------------------


def _distinct(values):
    """The distinct values in the order first seen (text sweeps such as patch_count: [once,
    both] keep the workflow's order)."""
    return list(dict.fromkeys(v.item() if isinstance(v, np.generic) else v for v in values))


def _varying_sweep(t):
    """The swept columns that take more than one value, in the table's column order: the order
    the workflow names them in (the provenance lists them alphabetically)."""
    return [c for c in t.names if c in t.sweep and len(_distinct(t.columns[c])) > 1]


def is_swept_scalar(t):
    """A swept node's scalar output, stored as a table: the port's values, one per sweep point,
    beside the swept parameters' columns and nothing else."""
    return (bool(t.sweep) and _numeric(t, t.port) and set(t.names) == {t.port, *t.sweep}
            and bool(_varying_sweep(t)))


def plot_swept_scalar(canvas, t, results):
    """The scalar against the first swept parameter, one line per value of the second. Further
    swept parameters are held: one figure per combination of their values (pooled, a line would
    pass through several values at one x)."""
    port = t.port
    swept = _varying_sweep(t)
    x_name, series, held = swept[0], swept[1:2], swept[2:]
    text_x = t.is_text(x_name)
    # x positions: the values themselves, or for text values their places in the sweep's order
    x_values = _distinct(t.columns[x_name]) if text_x else sorted(_distinct(t.columns[x_name]))
    series_values = _distinct(t.columns[series[0]]) if series else []
    single = [f"{c} = {fmt(t.columns[c][0], t.unit(c))}" for c in t.names
              if c in t.sweep and c not in swept]  # swept with one value: the same everywhere
    groups = curves(_Subset(t, np.arange(t.rows)), by=held, distinguish=False)
    for i, g in enumerate(groups[:MAX_FIGURES]):
        sub = _Subset(t, g.rows)
        cs = curves(sub, by=series, distinguish=False)
        fig, ax = plt.subplots(figsize=(7, 4.5))
        ys, left_out = [], 0
        for c in cs[:MAX_SERIES]:
            xs = sub.columns[x_name][c.rows]
            xs = (np.array([x_values.index(v) for v in xs], dtype=float) if text_x
                  else xs.astype(float))
            y = sub.columns[port][c.rows].astype(float)
            ok = np.isfinite(xs) & np.isfinite(y)
            left_out += int(np.sum(~ok))
            order = np.argsort(xs[ok], kind="stable")
            # a series value keeps its colour in every figure of the table
            k = series_values.index(dict(c.key)[series[0]]) if series else 0
            # text values are not ordered: points, not a line between them
            ax.plot(xs[ok][order], y[ok][order], "o" if text_x else "o-", color=f"C{k % 10}",
                    markersize=5 if text_x else 4, label=c.label or None)
            ys.append(y[ok])
        if text_x:
            ax.set_xticks(range(len(x_values)))
            ax.set_xticklabels([str(v) for v in x_values])
            ax.set_xlim(-0.5, len(x_values) - 0.5)
        # log axes beyond two decades (as the Q(t) plots), and only when every value is
        # positive: a value <= 0 would silently vanish from a log axis
        log_x = not text_x and min(x_values) > 0 and _spans_decades([x_values])
        log_y = all(np.all(y > 0) for y in ys) and _spans_decades(ys)
        if log_x:
            ax.set_xscale("log")
        if log_y:
            ax.set_yscale("log")
        ax.set_xlabel(_label(x_name, t.unit(x_name)))
        ax.set_ylabel(_label(port, t.unit(port)))
        if series:
            ax.legend(fontsize=8)
        title = f"{port} against {x_name}" + (f" — {g.label}" if g.label else "")
        caption = (f"{t.source}: {port} at each sweep point ({sub.rows} of {t.rows}) against "
                   f"{x_name}" + (f", one {'colour' if text_x else 'line'} per value of "
                                  f"{series[0]}" if series else "") + ".")
        if held:
            caption += (f" {', '.join(held)} held: one figure per value"
                        + (" combination" if len(held) > 1 else "") + f", this one {g.label}.")
        if single:
            caption += f" At every point {', '.join(single)}."
        if log_x or log_y:
            axes = " and ".join(a for a, yes in ((x_name, log_x), (port, log_y)) if yes)
            caption += (f" Logarithmic {axes} ax{'e' if log_x and log_y else 'i'}s (more than "
                        "two decades).")
        if left_out:
            caption += f" {left_out} point(s) with a non-finite value left out."
        caption += _left_out(MAX_SERIES, len(cs), f"values of {series[0]}" if series else "")
        caption += _left_out(MAX_FIGURES, len(groups), "held values") if i == 0 else ""
        canvas.save(fig, t, "swept_scalar", title, caption,
                    index=i if len(groups) > 1 else None)


PLOTTERS = [
    (is_coverage, plot_coverage),
    (is_comparison, plot_coverage),  # only when its node has no coverage table
    (is_transfer_curve, plot_transfer_curve),
    (is_quality, plot_quality),
    (is_collision_log, plot_collisions),
    (is_bonds, plot_bonds),
    (is_number_density, plot_number_density),
    (is_mean_speeds, plot_mean_speeds),
    (is_speed_distributions, plot_speed_distributions),
    (is_field, plot_field),
    (is_displacement, plot_displacement),
    (is_mixing_index, plot_mixing_index),
    (is_sobol_indices, plot_sobol_indices),
    (is_sobol_convergence, plot_sobol_convergence),
    (is_statistics_values, plot_statistics_values),
    (is_statistics_band, plot_statistics_band),
    (is_md_history, plot_md_history),
    (is_ladder_fit, plot_ladder_fit),
    (is_sticking_ladder, plot_sticking_ladder),
    (is_swept_scalar, plot_swept_scalar),
]


def plot_all(results, out_dir):
    """Draws every recognised table; returns the figures, the sources plotted and the problems."""
    canvas = Canvas(out_dir, pair_colors(results))
    plotted, problems = set(), []
    # In the order of PLOTTERS (the product's answer, Q(t), first), each table once. A table
    # that cannot be drawn is reported on the page; it does not cost the others their plots.
    for matches, plot in PLOTTERS:
        for table in results.tables:
            if table.rows and table.source not in plotted and matches(table):
                plotted.add(table.source)
                try:
                    plot(canvas, table, results)
                    # A figure may show other tables too (a coverage plot its headline and
                    # comparison): they are plotted, and not drawn again on their own.
                    plotted.update(s for f in canvas.figures for s in f.also)
                except Exception as e:  # noqa: BLE001 - any failure is reported, not fatal
                    problems.append(f"{table.source}: cannot plot ({type(e).__name__}: {e})")
                    plt.close("all")
    return canvas.figures, plotted, problems
