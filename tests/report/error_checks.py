"""The `errors` step: a missing DIR or results.h5, no usable Python, a module missing, a file
that is not a results file, a table that cannot be drawn, a run that failed: each a clear
error (or a note on the page), and no partial report left behind."""

import os
import shutil
import sys
import tempfile
from pathlib import Path

import h5py

import coating_results
from harness import check, run, seal
from page_reading import check_page


def step_errors(a):
    a.work.mkdir(parents=True, exist_ok=True)
    scratch = Path(tempfile.mkdtemp(prefix="errors-", dir=a.work))
    try:
        _errors(a, scratch)
    finally:
        shutil.rmtree(scratch)


def _errors(a, d):
    p = run([a.maic, "report", d / "nope"], expect=2)
    check("no such directory" in p.stderr and "maic run" in p.stderr, p.stderr)
    empty = d / "empty"
    empty.mkdir()
    p = run([a.maic, "report", empty], expect=2)
    check("results.h5' not found" in p.stderr and "maic run" in p.stderr, p.stderr)
    check(not (empty / "report").exists(), "a report dir was created for a missing results.h5")

    # A results file is needed for the Python checks to be reached.
    good = d / "good"
    good.mkdir()
    coating_results.write(a.work / "small" / "results.h5", good / "results.h5")
    seal(a, good)

    p = run([a.maic, "report", good, "--python", d / "no-python"], expect=1)
    for word in ("cannot run", "python3-matplotlib", "python3-h5py", "apt-get install"):
        check(word in p.stderr, f"'{word}' not in: {p.stderr}")

    # A Python whose h5py does not import: the message names that module's package only.
    fake = d / "fake-modules" / "h5py"
    fake.mkdir(parents=True)
    (fake / "__init__.py").write_text("raise ImportError('h5py hidden by the test')\n")
    wrapper = d / "python-without-h5py"
    wrapper.write_text(f"#!/bin/sh\nPYTHONPATH={fake.parent} exec {sys.executable} \"$@\"\n")
    wrapper.chmod(0o755)
    p = run([a.maic, "report", good, "--python", wrapper], expect=1)
    check("cannot import h5py" in p.stderr and "python3-h5py" in p.stderr, p.stderr)
    check("python3-matplotlib" not in p.stderr, f"matplotlib named though present: {p.stderr}")
    # MAIC_PYTHON is honoured the same way.
    env = dict(os.environ, MAIC_PYTHON=str(wrapper))
    p = run([a.maic, "report", good], expect=1, env=env)
    check("cannot import h5py" in p.stderr, p.stderr)
    # The program run directly says the same.
    p = run([wrapper, a.source / "report" / "maic_report.py", good], expect=3)
    check("h5py" in p.stderr and "python3-h5py" in p.stderr, p.stderr)
    check(not (good / "report").exists(), "a report dir was created without h5py")

    # Not HDF5; HDF5 but not a results file: exit 2, nothing written.
    bad = d / "bad"
    bad.mkdir()
    (bad / "results.h5").write_text("not hdf5\n")
    p = run([a.maic, "report", bad], expect=2)
    check("is not an HDF5 file maic can read" in p.stderr, p.stderr)
    other = d / "other"
    other.mkdir()
    with h5py.File(other / "results.h5", "w") as f:  # no user block: no checksum
        f.create_dataset("x", data=[1.0])
    p = run([a.maic, "report", other], expect=2)
    check("has no maic checksum" in p.stderr, p.stderr)
    p = run([a.maic, "seal", other], expect=2)
    check("has no user block of 512 bytes" in p.stderr, p.stderr)
    # HDF5 with a checksum but not a results file: the report's own check
    with h5py.File(other / "results.h5", "w", userblock_size=512) as f:
        f.create_dataset("x", data=[1.0])
    seal(a, other)
    p = run([a.maic, "report", other], expect=2)
    check("not a maic results file" in p.stderr, p.stderr)
    for x in (bad, other):
        check(sorted(p.name for p in x.iterdir()) == ["results.h5"], f"{x}: partial output left")

    # A table that has a plot's columns but cannot be drawn (text fractions): a warning and a
    # note on the page, the other plots still drawn.
    odd = d / "odd"
    odd.mkdir()
    coating_results.write(a.work / "small" / "results.h5", odd / "results.h5")
    with h5py.File(odd / "results.h5", "r+") as f:
        coating_results.output_table(f, "odd", "number_density", [
            ("time", [0.0, 1.0], "s"), ("species", ["host", "host"], "1"),
            ("cell", [0, 1], "1"), ("fraction", ["half", "half"], "1")])
    seal(a, odd)
    p = run([a.maic, "report", odd], expect=0)
    check("warning: odd.number_density: cannot plot" in p.stderr, p.stderr)
    root, kinds = check_page(odd / "report")
    check("odd.number_density: cannot plot" in root.text(), "the plot problem is not on the page")
    check("quality" in kinds, "a table that cannot be drawn cost the others their plots")

    # A run with a failed node (its input file is missing at run time): the page says so and
    # names it.
    wf = d / "failing.yaml"
    wf.write_text(f"""maic: 1
name: report-failing
seed: 1
nodes:
  log:
    plugin: io.read_csv
    params: {{path: {d / 'missing.csv'}, schema: collisions}}
  export:
    plugin: io.write_csv
    params: {{path: x.csv}}
    inputs: {{table: log.table}}
""")
    run([a.maic, "run", wf, "-o", d / "failed", "--no-cache", "-q"], expect=1)
    run([a.maic, "report", d / "failed"], expect=0)
    root, _ = check_page(d / "failed" / "report")
    banner = [n for n in root.walk() if n.attrs.get("class") == "failed"]
    check(banner and "log" in banner[0].text(), "no failure banner naming node 'log'")
    print("ok: every error is clear and leaves nothing behind")
