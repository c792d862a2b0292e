"""maic from Python: validate and run workflows, read their results as numpy arrays with units.

    import maic
    maic.validate("workflows/quickstart.yaml")
    res = maic.run("workflows/quickstart.yaml", "out")      # progress on stderr, as `maic run`
    res.table("log.table")                                   # numpy structured array, .units
    res.dataframe("log", "table")                            # pandas, units in .attrs["units"]
    res.scalar("export.rows")                                # Quantity(value, unit)
    res.provenance["nodes"]                                  # the /provenance tables

The core is the one of the ``maic`` command (its extension ``maic._maic``); docs/python.md.
"""

import os
import sys

from ._errors import Error, InputError, ResultsNotFound, RunError
from . import _maic
from .results import Quantity, Results, Table

__version__ = _maic.__version__
__all__ = ["validate", "run", "plugins", "Results", "Table", "Quantity", "Error", "InputError",
           "RunError", "ResultsNotFound"]


def _paths(plugin_path):
    if isinstance(plugin_path, (str, os.PathLike)):
        plugin_path = [plugin_path]
    return [os.fspath(p) for p in plugin_path]


def validate(path, plugin_path=(), allow_workflow_plugins=False):
    """Checks a workflow as ``maic validate`` does, against the plugins, without running it.

    Returns {"nodes": n, "instances": m, "warnings": [...]} (the warnings are also printed on
    stderr); raises InputError with every error (``.errors``), the first one's file, line and
    column on the exception itself. ``plugin_path``: folders searched for plugins first."""
    return _maic.validate(os.fspath(path), _paths(plugin_path), allow_workflow_plugins)


def _count(name, value, top):
    if isinstance(value, bool) or not isinstance(value, int) or not 1 <= value <= top:
        raise ValueError(f"{name} must be an integer in [1, {top}], got {value!r}")
    return value


def run(path, out, jobs=1, threads=1, no_cache=False, cache=None, plugin_path=(),
        allow_workflow_plugins=False, quiet=False):
    """Validates and runs a workflow as ``maic run FILE -o OUT -j JOBS -t THREADS`` does,
    writing OUT/results.h5, and returns its Results.

    Progress goes to stderr as the command prints it (``quiet``: only warnings and errors).
    ``cache``: the cache folder (default as ``maic run``: $MAIC_CACHE, else ~/.cache/maic);
    ``no_cache``: rerun every node and store nothing. Raises InputError when the workflow is
    invalid (nothing ran); Error when the output or cache folder cannot be used (nothing ran);
    RunError when a node failed (the rest is saved: ``.results``); KeyboardInterrupt on Ctrl-C,
    after the running instances have returned and the finished nodes are saved (results.h5 with
    status "cancelled")."""
    args = (f"{os.fspath(path)!r}, {os.fspath(out)!r}, jobs={jobs}, threads={threads}, "
            f"no_cache={no_cache}")
    command_line = f"{os.path.basename(sys.executable) or 'python'}: maic.run({args})"
    outcome = _maic.run(os.fspath(path), os.fspath(out), _count("jobs", jobs, 1024),
                        _count("threads", threads, 4096), bool(no_cache),
                        os.fspath(cache) if cache else "", _paths(plugin_path),
                        allow_workflow_plugins, bool(quiet), command_line)
    if not quiet:
        for line in outcome["produced"]:
            print(f"  {line}", file=sys.stderr)
    if outcome["exit_code"] != 0:
        raise RunError(outcome["summary"], outcome["results"], outcome["exit_code"])
    if outcome["summary"]:
        print(outcome["summary"], file=sys.stderr)
    return Results(outcome["results"])


def plugins(plugin_path=()):
    """The plugin libraries ``maic plugins`` finds: [{"name", "version", "path", "components":
    [{"name", "version", "doc", "params", "inputs", "outputs"}]}], by library name. Each
    parameter has its type, SI unit, default and doc as ``maic plugins show`` gives them; each
    port its kind and unit or schema columns."""
    return _maic.plugins(_paths(plugin_path))
