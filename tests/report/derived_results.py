"""Results files derived from WORK/full's with h5py, each in a fresh folder of WORK and sealed
as a user who edits one on purpose would (maic seal): the bonds without a coverage column
(page_checks), and a copy with a second collision log, repeated warnings and signed seeds
(drawn_checks)."""

import contextlib
import shutil

import h5py
import numpy as np

import coating_results
from harness import seal


def _outputs_of(f, nodes):
    """Every output "node.port" of the nodes `nodes` in results file `f`."""
    return [f"{r['node']}.{r['port']}" for r in coating_results.output_rows(f)
            if r["node"] in nodes and r["kind"] != "none"]


@contextlib.contextmanager
def _derived_results(a, full, name):
    """A fresh folder WORK/<name> and a results file written there from parts of FULL's:
    yields (folder, source file, new file); the caller seals it afterwards."""
    d = a.work / name
    if d.exists():
        shutil.rmtree(d)
    d.mkdir()
    with h5py.File(full / "results.h5") as src, \
            h5py.File(d / "results.h5", "w", userblock_size=512) as dst:
        yield d, src, dst


def _no_coverage_column_file(a, full):
    """WORK/no-coverage-column: WORK/full's bonds_shared and log nodes, with the bonds tables as
    impact.guest_host wrote them before coverage levels (no coverage column); sealed."""
    with _derived_results(a, full, "no-coverage-column") as (d, src, dst):
        src.copy(src["provenance"], dst, name="provenance")
        coating_results.copy_outputs(src, dst, _outputs_of(src, ("bonds_shared", "log")))
        for port in ("bonds", "bond_summary"):
            g = dst["nodes/bonds_shared"][port]
            names = g.attrs["columns"]
            names = names.decode() if isinstance(names, bytes) else names
            g.attrs.create("columns", "\n".join(n for n in names.split("\n") if n != "coverage"),
                           dtype=h5py.string_dtype())
            del g["coverage"]
    seal(a, d)
    return d


# A second collision log, without host-host and with a pair WORK/full has not: in a figure's
# own order its pairs would take the first colours, which are host-host's and host-wall's.
EXTRA_PAIRS = ["host-wall", "magnet-host", "magnet-wall", "magnet-host", "host-wall", "host-wall"]
# Its warnings, as a sweep's instances give them: each distinct one once, with its count.
EXTRA_WARNINGS = ["b", "synthetic_log[0]: a", "b", "synthetic_log[1]: a", "synthetic_log[2]: c",
                  "b"]
EXTRA_SHOWN = ["b (× 3)", "a (× 2)", "synthetic_log[2]: c"]
# Seeds at or above 2**63, stored as int64 (negative) as a signed writer would.
BIG_SEEDS = [2**64 - 1, 2**63 + 12345]
RUN_SEED = 2**64 - 3


def signed(seeds):
    """uint64 values as the int64 a signed writer stores (negative at and above 2**63)."""
    return np.array(seeds, dtype=np.uint64).view(np.int64)


def _extras_file(a, full):
    """A copy of WORK/full's collision log, quality, coverage and swept scalar nodes, with a
    second collision log (EXTRA_PAIRS, EXTRA_WARNINGS) and signed seeds (BIG_SEEDS on node
    quality, RUN_SEED as the run's)."""
    with _derived_results(a, full, "extras") as (d, src, dst):
        # (not the coverage nodes' transfer curves, nor quality_constant: time)
        src.copy(src["provenance"], dst, name="provenance")
        coverage = [f"{node}.{port}" for node in ("coverage", "coverage_plain")
                    for port in ("coverage", "comparison", "headline")]
        coating_results.copy_outputs(src, dst, ["log.table", "quality.quality",
                                                "synthetic_quality.quality",
                                                "area_counts.coating_time"] + coverage)
        n = len(EXTRA_PAIRS)
        coating_results.output_table(dst, "synthetic_log", "table", [
            ("pair", EXTRA_PAIRS, "1"), ("normal_velocity", list(np.geomspace(0.01, 1, n)), "m/s"),
            ("max_normal_force", list(np.geomspace(1e-5, 1e-2, n)), "N")])
        prov = dst["provenance"]
        coating_results._record(prov, "synthetic_log", "io.read_csv", warnings=EXTRA_WARNINGS)
        rows, kinds = coating_results.provenance_rows(prov, "instances")
        rows = [dict(r, seed=signed([r["seed"]])[0]) for r in rows if r["node"] != "quality"] + [
            {"node": "quality", "instance": i, "seed": s, "cache_key": ""}
            for i, s in enumerate(signed(BIG_SEEDS))]
        coating_results.set_provenance_rows(prov, "instances", rows, kinds,
                                            dtypes={"seed": np.int64})
        prov.attrs["seed"] = signed([RUN_SEED])[0]
    seal(a, d)
    return d
