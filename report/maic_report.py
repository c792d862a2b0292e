#!/usr/bin/env python3
"""maic report: turns DIR/results.h5 (written by `maic run FILE -o DIR`) into PNG plots and an
HTML page that embeds them with the key numbers and the provenance.

Run by `maic report DIR [-o OUT]`, or directly: python3 maic_report.py DIR [-o OUT].
The page goes to OUT/index.html (default DIR/report). Which plots are drawn depends only on the
columns of the tables in the file (see maicreport/plots.py), so any workflow's results work.
The file is read with the Python module maic when this Python imports it (`maic report` puts
its own build's on PYTHONPATH), else with h5py (maicreport/results.py).

Exit status: 0 written; 2 DIR, results.h5 or OUT unusable (nothing written); 3 a Python
package is missing; 1 any other failure.
"""

import argparse
import os
import shutil
import sys
import tempfile
from pathlib import Path

# The modules this program needs and the Debian packages that provide them.
NEEDED = [("numpy", "python3-numpy"), ("matplotlib", "python3-matplotlib"),
          ("h5py", "python3-h5py")]
MARKER = ".maic-report"  # marks a directory this program wrote, so that it may replace it


def check_modules():
    missing = []
    for module, package in NEEDED:
        try:
            __import__(module)
        except ImportError:
            missing.append((module, package))
    if missing:
        names = ", ".join(m for m, _ in missing)
        packages = " ".join(p for _, p in missing)
        print(f"error: maic report needs the Python modules {names}, which {sys.executable} "
              f"cannot import. On Debian: apt-get install {packages}", file=sys.stderr)
        sys.exit(3)


def fail(message, status=2):
    print(f"error: {message}", file=sys.stderr)
    sys.exit(status)


def replace_dir(tmp, out):
    """Puts the finished report in place; an earlier report there is replaced, anything else is
    left alone (the caller has refused already)."""
    if out.exists():
        shutil.rmtree(out)
    os.replace(tmp, out)


def main(argv):
    ap = argparse.ArgumentParser(prog="maic report", description=__doc__.split("\n\n")[0])
    ap.add_argument("dir", help="output directory of `maic run` (holds results.h5)")
    ap.add_argument("-o", "--output", help="where to write the report (default: DIR/report)")
    args = ap.parse_args(argv)

    d = Path(args.dir)
    if not d.is_dir():
        fail(f"no such directory '{d}' (give the output directory of `maic run FILE -o DIR`)")
    results_file = d / "results.h5"
    if not results_file.is_file():
        fail(f"'{results_file}' not found: write it with `maic run FILE -o {d}`")
    out = Path(args.output) if args.output else d / "report"
    if out.exists() and (not out.is_dir() or (any(out.iterdir()) and not (out / MARKER).exists())):
        fail(f"'{out}' exists and is not a report written by maic report; choose another with -o")

    check_modules()
    from maicreport.numbers import key_numbers
    from maicreport.page import write_page
    from maicreport.plots import plot_all
    from maicreport.results import ReportError, joined_label, load

    try:
        results = load(results_file)
    except ReportError as e:
        fail(str(e))
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.tmp-", dir=out.parent))
    try:
        figures, plotted, problems = plot_all(results, tmp)
        for p in problems:
            print(f"warning: {p}", file=sys.stderr)
        keys = key_numbers(results)
        # an answer computed over a sweep's joined instances says so wherever it is shown
        for k in keys:
            label = joined_label(results, k.source) if k.source else ""
            if label:
                k.note = label + (". " + k.note if k.note else "")
        for f in figures:
            label = joined_label(results, f.source)
            if label:
                f.caption = label + ". " + f.caption
        write_page(tmp / "index.html", results, keys, figures, plotted, problems, tmp)
        (tmp / MARKER).write_text("written by maic report\n")
        os.chmod(tmp, 0o755)
        replace_dir(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    print(f"report: {out / 'index.html'} ({len(figures)} plots)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
