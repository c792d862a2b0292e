"""The `page` step: the report of WORK/full checked against its results file (the key numbers at
full precision, the coverage answer, the Q levels against Alonso's exact inverse, the bonds of
one coverage level, the provenance), then the reports of results derived from it (a bonds table
without a coverage column; drawn_checks' copy with more in it), a byte-identical rerun and a
directory the report did not write."""

import shutil
import types

import h5py
import numpy as np

import coating_results
from derived_results import _no_coverage_column_file
from drawn_checks import _check_extras
from harness import check, fmt4, run
from page_reading import (_caption, _check_seeds, _value, check_page, page_warnings, rows_of,
                          tables_after_headings)

FULL_KINDS = {"coverage", "transfer_curve", "quality", "collision_velocity", "collision_force",
              "deformation", "vdw_force", "number_density", "mean_speeds", "speed_distributions",
              "md_relative_velocity", "sticking_ladder", "swept_scalar"}


def step_page(a):
    full = a.work / "full"
    check((full / "results.h5").is_file(), f"no {full}/results.h5: run the `results` step first")
    out1 = a.work / "page"
    if out1.exists():
        shutil.rmtree(out1)
    p = run([a.maic, "report", full, "-o", out1], expect=0)
    check("index.html" in p.stdout, f"no path printed: {p.stdout}")
    root, kinds = check_page(out1)
    missing = FULL_KINDS - set(kinds)
    check(not missing, f"plots missing from the page: {sorted(missing)}")
    text = " ".join(root.text().split())

    with h5py.File(full / "results.h5") as f:
        _check_inventory(f, text)
        want = _page_expectations(f)
    _check_provenance(root, text, want)
    tables = tables_after_headings(root)
    _check_scalars_and_quality(tables, want)
    _check_quality_levels(tables)
    _check_sticking_and_bonds(tables, want)
    _check_coverage(root, tables, kinds, want.headlines, want.comparison, want.plain_rows,
                    want.shared_bonded)
    _check_collision_and_bond_figures(kinds, want.pairs)

    _check_without_coverage_column(a, full)
    _check_extras(a, full)
    _check_rerun_is_identical(a, full, out1)
    _check_foreign_dir_refused(a, full)
    print(f"ok: {len(list(out1.glob('*.png')))} plots, kinds {sorted(kinds)}")


def _check_inventory(f, text):
    """Every output is listed in the inventory."""
    for row in coating_results.output_rows(f):
        if row["kind"] != "none":
            source = f"{row['node']}.{row['port']}"
            check(source in text, f"{source} is not on the page")


def _page_expectations(f):
    """What WORK/full's page must show, read from its results file `f`."""
    w = types.SimpleNamespace()
    w.run_attrs = {k: (v.decode() if isinstance(v, bytes) else v)
                   for k, v in f["provenance"].attrs.items()}
    w.node_warnings, w.node_seeds = {}, {}
    for row in coating_results.provenance_rows(f["provenance"], "warnings")[0]:
        w.node_warnings.setdefault(row["node"], []).append(row["message"])
    for row in coating_results.provenance_rows(f["provenance"], "instances")[0]:
        w.node_seeds.setdefault(row["node"], []).append(int(row["seed"]))
    w.workflow = f["provenance/workflow"].asstr()[()]
    w.vcrit = float(f["nodes/sticking/critical_velocity/v_crit"][0])
    summary = f["nodes/bonds/bond_summary"]
    w.bonded = {(s, float(z)): float(x) for s, z, x in zip(
        summary["theory"].asstr()[()], summary["vdw_separation"][()],
        summary["fraction_bonded"][()])}
    w.pairs = list(f["nodes/log/table/pair"].asstr()[()])
    w.coating_times = {f"{n}.coating_time": coating_results.scalar_output(f, n, "coating_time")
                       for n in ("area", "kinetic")}
    swept = f["nodes/area_counts/coating_time"]
    w.swept_times = dict(zip(swept["patch_count"].asstr()[()], swept["coating_time"][()]))
    q = f["nodes/quality/quality"]
    w.real_q = list(zip(q["lambda"][()], q["t"][()], q["Q"][()], q["Q_hex"][()]))
    w.headlines = {n: {c: (f[f"nodes/{n}/headline/{c}"].asstr()[()] if c == "quantity"
                           else f[f"nodes/{n}/headline/{c}"][()])
                       for c in ("quantity", "coverage", "t", "t_low", "t_high")}
                   for n in ("coverage", "coverage_plain")}
    cmp = f["nodes/coverage/comparison"]
    comparison = {"rows": len(cmp["t"]), "max": float(np.max(np.abs(cmp["difference"][()]))),
                  "fitted": cmp.attrs["meta:fitted"]}
    comparison["fitted"] = (comparison["fitted"].decode()
                            if isinstance(comparison["fitted"], bytes)
                            else comparison["fitted"])
    w.comparison = comparison
    w.plain_rows = len(f["nodes/coverage_plain/comparison/t"])
    shared = f["nodes/bonds_shared/bond_summary"]
    w.shared_bonded = {(float(c), s): float(x) for c, s, x in zip(
        shared["coverage"][()], shared["theory"].asstr()[()], shared["fraction_bonded"][()])}
    return w


def _check_provenance(root, text, want):
    """The warnings, seeds, run attributes and verbatim workflow of the file on the page."""
    # Every node warning (validity ranges and the like) is in the Warnings section; this run has
    # some (the guest against the MD particles, contact radii beyond small strain).
    check(any(want.node_warnings.values()), "the report test's run gave no warning to show")
    shown = page_warnings(root)
    for node, ws in want.node_warnings.items():
        check(shown.get(node, []) == distinct_warnings(node, ws),
              f"{node}: warnings on the page {shown.get(node)} != the file's, each distinct one "
              f"once: {distinct_warnings(node, ws)}")
    # the swept nodes' instances repeat a warning: shown once, counted
    check(any("(× 2)" in w for ws in shown.values() for w in ws),
          f"no repeated warning shown with its count: {shown}")
    _check_seeds(root, want.node_seeds)
    for key in ("workflow_name", "git_commit", "start_time", "command_line"):
        check(str(want.run_attrs[key]) in text,
              f"provenance {key} '{want.run_attrs[key]}' not on the page")
    pres = [n for n in root.walk() if n.tag == "pre"]
    check(any(n.text() == want.workflow for n in pres), "the verbatim workflow is not on the page")


def _check_scalars_and_quality(tables, want):
    """The scalar outputs, the swept scalar and the coating plugin's Q rows, as the file has
    them."""
    # The scalars: the coating times, at full precision; the hand-written one as printed.
    scalars = {r[0].text(): r[1] for r in rows_of(tables["Scalar outputs"])[1:]}
    for name, value in want.coating_times.items():
        check(_value(scalars[name]) == value, f"{name}: {scalars[name].text()}, file {value}")
    check(_value(scalars["synthetic_area.coating_time"]) == coating_results.COATING_TIME,
          f"coating time {scalars['synthetic_area.coating_time'].text()}")
    check(scalars["synthetic_area.coating_time"].text() == "97.52 s",
          f"coating time shown as '{scalars['synthetic_area.coating_time'].text()}'")

    # A swept scalar (stored as a table): one value per sweep point, beside the swept value.
    rows = rows_of(tables["coating_time per sweep point (area_counts.coating_time)"])[1:]
    check({r[0].text(): _value(r[1]) for r in rows} == want.swept_times,
          f"swept coating times {[[c.text() for c in r] for r in rows]} != {want.swept_times}")

    # The coating plugin's Q at its requested times: every row, in the file's order per curve.
    shown = []
    for r in rows_of(tables["Coating quality at a few times (quality.quality)"])[1:]:
        lam = float(r[0].text().split("=")[1])
        shown.append((lam, _value(r[1]), _value(r[2]), _value(r[3])))
    check(len(shown) == len(want.real_q),
          f"{len(shown)} Q rows shown, the file has {len(want.real_q)}")
    for got, row in zip(shown, want.real_q):
        check(abs(got[0] - row[0]) < 1e-3 * row[0] and got[1:] == tuple(row[1:]),
              f"Q row {got} != file {row}")


def _check_quality_levels(tables):
    """The levels of Q against the exact inverse of Alonso's Q: the report interpolates between
    samples, so this fails if it picks the wrong samples, curve or column."""
    reach = {}
    for heading, table in tables.items():
        if heading.startswith("Time to reach a coating quality"):
            src = heading.split("(")[-1].rstrip(")")
            header = [c.text() for c in rows_of(table)[0]]
            for r in rows_of(table)[1:]:
                reach[(src, r[0].text())] = dict(zip(header[1:], r[1:]))
    expected = {("synthetic_quality.quality", "lambda = 1.1"): coating_results.curves()[0],
                ("synthetic_quality.quality", "lambda = 1.333"): coating_results.curves()[1],
                ("synthetic_quality_const.quality", "—"): coating_results.curves()[2]}
    check(set(expected) <= set(reach), f"quality curves on the page: {sorted(reach)}")
    # Linear interpolation of Q = 1 - exp(-k t) between samples dt apart misplaces a level by
    # at most dt^2 k / 8 (|Q''/Q'| = k), about 0.4 % of dt here; a wrong sample costs dt.
    dt = coating_results.T_END / (coating_results.SAMPLES - 1)
    for key, (_, p_t, gamma_t, n) in expected.items():
        k = 2 * p_t * gamma_t / n
        for level in (0.5, 0.9, 0.99):
            want = coating_results.t_at_q(level, p_t, gamma_t, n)
            got = _value(reach[key][f"t at Q = {level:g}"])
            check(abs(got - want) <= 1.01 * dt**2 * k / 8,
                  f"{key}: t at Q = {level}: {got} s, Alonso's inverse gives {want} s")


def _check_sticking_and_bonds(tables, want):
    """Critical velocity and bonded fractions: the file's numbers, at full precision."""
    cv = rows_of(tables["Critical sticking velocity (sticking.critical_velocity)"])
    col = [c.text() for c in cv[0]].index("v_crit [m/s]")
    check(_value(cv[1][col]) == want.vcrit, f"v_crit {cv[1][col].text()} != {want.vcrit}")
    bf = rows_of(tables["Bonded fraction per contact theory (bonds.bond_summary)"])
    header = [c.text() for c in bf[0]]
    seen = 0
    for r in bf[1:]:
        key = (r[header.index("theory")].text(), _value(r[header.index("vdw_separation [m]")]))
        check(_value(r[header.index("fraction_bonded")]) == want.bonded[key], f"bonded {key}")
        seen += 1
    check(seen == len(want.bonded),
          f"{seen} bonded fractions shown, the file has {len(want.bonded)}")
    # Bonds shared at two coverage levels: one row per level and theory, not pooled.
    bf = rows_of(tables["Bonded fraction per contact theory and coverage level "
                        "(bonds_shared.bond_summary)"])
    header = [c.text() for c in bf[0]]
    got = {(_value(r[header.index("coverage")]), r[header.index("theory")].text()):
           _value(r[header.index("fraction_bonded")]) for r in bf[1:]}
    check(got == want.shared_bonded, f"bonded per level {got} != file {want.shared_bonded}")


def _check_collision_and_bond_figures(kinds, pairs):
    """The collision plots' captions count the rows of each pair; one bonds figure per sweep
    point (two vdW separations)."""
    caption = " ".join(next(k for k in kinds["collision_force"]
                            if k.attrs["data-source"] == "log.table").text().split())
    for pair in sorted(set(pairs)):
        check(f"{pair} {pairs.count(pair)}" in caption,
              f"caption does not count {pairs.count(pair)} {pair}: {caption}")
    for kind in ("vdw_force", "deformation"):
        figs = [k for k in kinds[kind] if k.attrs["data-source"] == "bonds.bonds"]
        check(len(figs) == 2, f"expected one {kind} figure per vdw_separation, got {len(figs)}")


def _check_rerun_is_identical(a, full, out1):
    """A rerun replaces its own report, with the same bytes: same results, same page."""
    out2 = a.work / "page-first"
    if out2.exists():
        shutil.rmtree(out2)
    shutil.copytree(out1, out2)
    run([a.maic, "report", full, "-o", out1], expect=0)
    files1 = sorted(p.name for p in out1.iterdir())
    check(files1 == sorted(p.name for p in out2.iterdir()), "the rerun wrote different files")
    for name in files1:
        check((out1 / name).read_bytes() == (out2 / name).read_bytes(),
              f"{name} differs between two reports of the same results")
    shutil.rmtree(out2)


def _check_foreign_dir_refused(a, full):
    """A directory it did not write is refused and left untouched."""
    foreign = a.work / "foreign"
    foreign.mkdir(exist_ok=True)
    (foreign / "mine.txt").write_text("keep")
    p = run([a.maic, "report", full, "-o", foreign], expect=2)
    check("not a report written by maic report" in p.stderr, p.stderr)
    check([x.name for x in foreign.iterdir()] == ["mine.txt"], "the foreign dir was changed")


def _check_coverage(root, tables, kinds, headlines, comparison, plain_rows, shared_bonded):
    """The coverage answer on the page: the headline first among the key numbers, equal to the
    file's at full precision; the coating times beside it; the coverage plot with the measured
    points, the transfer curve; the bonds plot at one stated coverage level."""
    section = next(n for n in root.walk() if n.attrs.get("id") == "key-numbers")
    headings = [" ".join(n.text().split()) for n in section.walk() if n.tag == "h3"]
    check(headings[0] == "Coverage: the headline (fitted) (coverage.headline)"
          and headings[1] == "Coverage: the headline (coverage_plain.headline)"
          and headings[2] == "Coating times (not coverages)",
          f"the key numbers do not start with the headlines and coating times: {headings[:4]}")
    for node, want in headlines.items():
        heading = next(h for h in tables if h.endswith(f"({node}.headline)"))
        rows = rows_of(tables[heading])
        header = [c.text() for c in rows[0]]
        check(len(rows) - 1 == len(want["quantity"]),
              f"{node}: {len(rows) - 1} headline rows, the file has {len(want['quantity'])}")
        col = {h: header.index(h) for h in header}
        for i, r in enumerate(rows[1:]):
            check(r[col["quantity"]].text() == want["quantity"][i], f"{node} row {i} quantity")
            check(_value(r[col["coverage"]]) == want["coverage"][i], f"{node} row {i} coverage")
            if i == len(rows) - 2:  # the attainable coverage: t_low/t_high are its band
                check(np.isinf(want["t"][i]), f"{node}: the last row's t is not inf")
                check(_value(r[col["coverage 5 %"]]) == want["t_low"][i]
                      and _value(r[col["coverage 95 %"]]) == want["t_high"][i],
                      f"{node}: attainable band {r[col['coverage 5 %']].text()}-"
                      f"{r[col['coverage 95 %']].text()} != file {want['t_low'][i]}-"
                      f"{want['t_high'][i]}")
                check(want["t_low"][i] <= want["coverage"][i] <= want["t_high"][i],
                      f"{node}: the attainable coverage lies outside its band")
                continue
            for c, k in (("t", "t"), ("t 5 %", "t_low"), ("t 95 %", "t_high")):
                if np.isfinite(want[k][i]):
                    check(_value(r[col[c]]) == want[k][i],
                          f"{node} row {i} {c}: {r[col[c]].text()} != file {want[k][i]}")
                else:
                    check(r[col[c]].text().startswith("never"), f"{node} row {i} {c}")
    # The headline's note names the model of its node's coverage table and the fit.
    note = next(n for n in section.walk() if n.tag == "p"
                and n.text().startswith("t: the processing time"))  # coverage.headline's, first
    for part in ("saturation: overlap", "20 bootstrap replicates", "FITTED: loose_in_gap = "):
        check(part in " ".join(note.text().split()), f"'{part}' not in the headline note: "
              f"{note.text()}")
    want_quantities = {"30 % coverage", "50 % coverage", "90 % of the attainable coverage",
                       "attainable coverage (t -> infinity)"}
    check(set(headlines["coverage"]["quantity"]) == want_quantities,
          f"headline rows {list(headlines['coverage']['quantity'])}")

    # The coating times next to the headline, each with what it is.
    ct = {r[0].text(): r for r in rows_of(tables["Coating times (not coverages)"])[1:]}
    for name, what in (("area.coating_time", "lower bound"), ("kinetic.coating_time", "kinetic"),
                       ("synthetic_area.coating_time", "lower bound")):
        check(name in ct, f"{name} not among the coating times: {sorted(ct)}")
        check(what in ct[name][1].text(), f"{name} shown as '{ct[name][1].text()}'")
    check("4.4.1" in ct["area.coating_time"][3].text()
          and "not a coverage" in ct["area.coating_time"][3].text(), "contact-area sentence")
    check("kinetic theory" in ct["kinetic.coating_time"][3].text()
          and "not a coverage" in ct["kinetic.coating_time"][3].text(), "kinetic sentence")
    check(any(k.startswith("area_counts.coating_time (patch_count = ") for k in ct),
          "the swept coating time is not among the coating times")

    # The coverage plots: one per coverage node; the measured points and the fit in the caption
    # of the node that has them, none in the other's.
    figs = {k.attrs["data-source"]: k for k in kinds["coverage"]}
    check(set(figs) == {"coverage.coverage", "coverage_plain.coverage"},
          f"coverage figures of {sorted(figs)}")
    cap = _caption(figs["coverage.coverage"])
    for part in (f"the measured coverage ± its uncertainty ({comparison['rows']} points, "
                 "coverage.comparison)", f"max |theta − measured| = {fmt4(comparison['max'])}",
                 f"fitted: {' '.join(comparison['fitted'].split())}", "Shaded: the 5–95 % band",
                 "attainable coverage (t → ∞) from coverage.headline",
                 "not a prediction of them", "Logarithmic time axis"):
        check(part in cap, f"'{part}' not in the coverage caption: {cap}")
    check(comparison["rows"] == 5 and plain_rows == 0,
          f"comparison rows {comparison['rows']} (5 measured points), {plain_rows} unwired")
    cap = _caption(figs["coverage_plain.coverage"])
    check("measured" not in cap and "attainable coverage (t → ∞)" in cap, cap)
    check({k.attrs["data-source"] for k in kinds["transfer_curve"]}
          == {"coverage.transfer_curve", "coverage_plain.transfer_curve"}, "transfer curves")
    inventory = next(n for n in root.walk() if n.attrs.get("id") == "contents")
    for tr in (n for n in inventory.walk() if n.tag == "tr"):
        cells = [c.text() for c in tr.children if not isinstance(c, str)]
        if cells and cells[0] in ("coverage.comparison", "coverage.headline"):
            check("plots" in cells[-1], f"{cells[0]} shown in '{cells[-1]}', not in the plots")

    # The bonds plot of the shared bonds: the highest level only, said so; its bonded
    # percentages are that level's.
    vdw = [k for k in kinds["vdw_force"] if k.attrs["data-source"] == "bonds_shared.bonds"]
    check(len(vdw) == 1, f"{len(vdw)} vdW figures of bonds_shared")
    cap = _caption(vdw[0])
    check("Coverage level 1 only, the highest of the 2 levels (0.5, 1)" in cap, cap)
    for (level, theory), frac in shared_bonded.items():
        if level == 1.0 and f" {theory} " in cap:
            check(f"{theory} {100 * frac:.3g} %" in cap,
                  f"{theory}: the caption's bonded percentage is not level 1's {frac}: {cap}")


def _check_without_coverage_column(a, full):
    """bonds tables as impact.guest_host wrote them before coverage levels (no coverage column)
    still get their plots and bonded fractions."""
    d = _no_coverage_column_file(a, full)
    run([a.maic, "report", d], expect=0)
    root, kinds = check_page(d / "report")
    for kind in ("vdw_force", "deformation"):
        check(kind in kinds, f"no {kind} plot of bonds without a coverage column")
    cap = _caption(kinds["vdw_force"][0])
    check("Coverage level" not in cap, f"a level named without a coverage column: {cap}")
    tables = tables_after_headings(root)
    check("Bonded fraction per contact theory (bonds_shared.bond_summary)" in tables,
          f"no bonded fractions without a coverage column: {sorted(tables)}")
    shutil.rmtree(d)


def distinct_warnings(node, warnings):
    """A node's warnings as the page should list them: each text once, in the order first seen;
    one that recurs without its instance prefix ("node[3]: ") and with "(× N)"."""
    prefix = f"{node}["
    counts, first = {}, {}
    for w in warnings:
        key = w
        if w.startswith(prefix) and "]: " in w and w[len(prefix):w.index("]: ")].isdigit():
            key = w[w.index("]: ") + 3:]
        counts[key] = counts.get(key, 0) + 1
        first.setdefault(key, w)
    return [first[k] if n == 1 else f"{k} (× {n})" for k, n in counts.items()]
