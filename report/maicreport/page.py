"""The HTML page: key numbers, the plots, the small tables in full, an inventory of everything in
results.h5 and the provenance. Plain HTML and CSS, no scripts and nothing fetched from the
network, so it opens anywhere and renders the same everywhere. No time of writing appears in it:
the same results give the same page.
"""

import html
import re

import numpy as np

from .numbers import number_cell
from .series import fmt

SMALL_TABLE_ROWS = 30  # tables up to this many rows are shown in full

CSS = """
body { font-family: "DejaVu Sans", Arial, sans-serif; margin: 1.5em auto; max-width: 1100px;
       color: #222; line-height: 1.35; padding: 0 1em; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { border-bottom: 1px solid #bbb; padding-bottom: 0.2em; margin-top: 1.6em; }
h3 { font-size: 1.05em; margin: 1.2em 0 0.3em; }
.summary { color: #555; }
.failed { background: #fde8e8; border: 1px solid #d99; padding: 0.5em 0.8em; }
.scroll { overflow-x: auto; }
table { border-collapse: collapse; font-size: 0.88em; margin: 0.3em 0 0.8em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.5em; text-align: left; vertical-align: top; }
th { background: #f2f2f2; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
.note, figcaption { color: #555; font-size: 0.88em; }
figure { margin: 1em 0 1.6em; }
img { max-width: 100%; height: auto; border: 1px solid #eee; }
pre { background: #f7f7f7; border: 1px solid #ddd; padding: 0.6em; overflow-x: auto;
      font-size: 0.85em; }
"""


def e(text):
    return html.escape(str(text), quote=True)


def _cell(c, tag="td"):
    if c.value is not None:
        return f'<{tag} class="num" data-value="{c.value!r}">{e(c.text)}</{tag}>'
    return f"<{tag}>{e(c.text)}</{tag}>"


def _table(header, rows):
    out = ['<div class="scroll"><table>', "<tr>" + "".join(f"<th>{e(h)}</th>" for h in header)
           + "</tr>"]
    for r in rows:
        out.append("<tr>" + "".join(_cell(c) for c in r) + "</tr>")
    out.append("</table></div>")
    return "\n".join(out)


def _key_numbers(keys):
    if not keys:
        return "<p>No scalar outputs or recognised summary tables.</p>"
    out = []
    for k in keys:
        src = f' <span class="note">({e(k.source)})</span>' if k.source else ""
        out.append(f"<h3>{e(k.title)}{src}</h3>")
        out.append(_table(k.header, k.rows))
        if k.note:
            out.append(f'<p class="note">{e(k.note)}</p>')
    return "\n".join(out)


def _png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


def _plots(figures, out_dir):
    if not figures:
        return "<p>No table in this file has the columns of a known plot.</p>"
    out = []
    for f in figures:
        w, h = _png_size(out_dir / f.file)
        out.append(f'<figure id="{e(f.file[:-4])}" data-plot="{e(f.kind)}" '
                   f'data-source="{e(f.source)}">')
        out.append(f'<img src="{e(f.file)}" alt="{e(f.title)}" width="{w}" height="{h}">')
        out.append(f"<figcaption>{e(f.caption)}</figcaption>")
        out.append("</figure>")
    return "\n".join(out)


def _full_table(t):
    header = [n if t.unit(n) == "1" else f"{n} [{t.unit(n)}]" for n in t.names]
    rows = []
    for i in range(t.rows):
        rows.append([number_cell(t.columns[n][i]) if not t.is_text(n)
                     else number_cell(str(t.columns[n][i])) for n in t.names])
    return _table(header, rows)


def _tables(results):
    small = [t for t in results.tables if 0 < t.rows <= SMALL_TABLE_ROWS]
    if not small:
        return f"<p>No table has {SMALL_TABLE_ROWS} rows or fewer.</p>"
    out = []
    for t in small:
        out.append(f'<h3 id="table-{e(t.source)}">{e(t.source)} '
                   f'<span class="note">({t.rows} rows)</span></h3>')
        out.append(_full_table(t))
        if t.meta:
            items = "".join(f"<tr><th>{e(k)}</th><td>{e(v)}</td></tr>"
                            for k, v in sorted(t.meta.items()))
            out.append(f"<details><summary>metadata</summary><table>{items}</table></details>")
    return "\n".join(out)


def _inventory(results, plotted, keyed):
    rows = []
    for s in results.scalars:
        rows.append([number_cell(s.source), number_cell("scalar"), number_cell(s.value, s.unit),
                     number_cell("key numbers")])
    for t in results.tables:
        shown = [w for w, yes in (("plots", t.source in plotted), ("key numbers", t.source in keyed),
                                  ("tables", 0 < t.rows <= SMALL_TABLE_ROWS)) if yes]
        rows.append([number_cell(t.source), number_cell("table"),
                     number_cell(f"{t.rows} rows × {len(t.names)} columns: "
                                 + ", ".join(t.names)),
                     number_cell(", ".join(shown) if shown else "not shown")])
    if not rows:
        return "<p>The file holds no outputs.</p>"
    return _table(["output", "kind", "content", "shown in"], rows)


def _value_text(value, unit):
    if isinstance(value, np.ndarray):
        return "[" + ", ".join(_value_text(v, unit) for v in value) + "]"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_value_text(v, unit) for v in value) + "]"
    return fmt(value, unit or "1") if not isinstance(value, str) else value


RUN_FIELDS = ["workflow_name", "workflow_path", "status", "command_line", "core_version",
              "git_commit", "host", "start_time", "end_time", "seed", "jobs", "threads"]


def _provenance(results):
    run = results.run
    rows = [[number_cell(k), number_cell(str(run[k]))] for k in RUN_FIELDS if k in run]
    rows += [[number_cell(k), number_cell(str(v))] for k, v in sorted(run.items())
             if k not in RUN_FIELDS]
    out = ["<h3>Run</h3>", _table(["field", "value"], rows)]
    node_rows = []
    for name, n in sorted(results.nodes.items()):
        a = n.attrs
        node_rows.append([number_cell(name), number_cell(str(a.get("component", ""))),
                          number_cell(str(a.get("component_version", ""))),
                          number_cell(str(a.get("status", ""))),
                          number_cell(a.get("instances", 1)),
                          number_cell(str(a.get("joined", "") or a.get("foreach", ""))),
                          number_cell(a.get("threads", 1)),
                          number_cell(a.get("wall_seconds", float("nan")), "s"),
                          number_cell(str(len(n.warnings))),
                          number_cell(str(a.get("error", "")))])
    out += ["<h3>Nodes</h3>",
            _table(["node", "component", "version", "status", "instances",
                    "inputs joined (or foreach)", "threads", "wall", "warnings", "error"],
                   node_rows)]
    for name, n in sorted(results.nodes.items()):
        a = n.attrs
        items = [f"<tr><th>library</th><td>{e(a.get('library_path', ''))} "
                 f"(version {e(a.get('library_version', ''))}, "
                 f"hash {e(a.get('library_hash', ''))})</td></tr>"]
        items += [f"<tr><th>{e(p)}</th><td>{e(_value_text(v, u))}</td></tr>"
                  for p, v, u in n.params]
        items += [f"<tr><th>{e(p)} (swept)</th><td>{e(_value_text(v, u))}</td></tr>"
                  for p, v, u in n.sweep]
        if n.seeds:  # in instance order; unsigned, as the core draws them (results.unsigned64)
            label = "seed" if len(n.seeds) == 1 else f"seeds ({len(n.seeds)} instances)"
            items.append(f"<tr><th>{e(label)}</th>"
                         f"<td>{e(', '.join(str(s) for s in n.seeds))}</td></tr>")
        items += [f"<tr><th>warning</th><td>{e(w)}</td></tr>"
                  for w in distinct_warnings(name, n.warnings)]
        out.append(f"<details><summary>{e(name)}: parameters, library, warnings</summary>"
                   f"<table>{''.join(items)}</table></details>")
    out.append("<h3>Workflow</h3>")
    out.append(f"<details open><summary>{e(run.get('workflow_path', 'workflow'))}</summary>"
               f"<pre>{e(results.workflow)}</pre></details>")
    return "\n".join(out)


def distinct_warnings(node, warnings):
    """Each distinct warning of a node once, in the order first seen, with "(× N)" when it
    occurred N > 1 times: a sweep's instances often give the same warning, which would otherwise
    fill the page. The core prefixes a swept node's warnings with the instance ("node[3]: ");
    a text that recurs is shown without it (the instances differ, the warning does not), one
    that occurs once keeps it."""
    prefix = re.compile(re.escape(node) + r"\[\d+\]: ")
    seen = {}  # text without the prefix -> [first warning as written, count]; in first-seen order
    for w in map(str, warnings):
        m = prefix.match(w)
        key = w[m.end():] if m else w
        if key in seen:
            seen[key][1] += 1
        else:
            seen[key] = [w, 1]
    return [first if n == 1 else f"{key} (× {n})" for key, (first, n) in seen.items()]


def _warnings(results):
    """Every node's warnings in one place: values outside the ranges their sources hold for
    (validity ranges, small-strain limits), time steps near their bound, missing inputs. Each
    distinct one once per node, with its count."""
    rows = [(name, w) for name, n in sorted(results.nodes.items())
            for w in distinct_warnings(name, n.warnings)]
    if not rows:
        return "<p>No node gave a warning.</p>"
    items = "".join(f"<tr><th>{e(name)}</th><td>{e(w)}</td></tr>" for name, w in rows)
    return f'<div class="scroll"><table>{items}</table></div>'


def write_page(path, results, keys, figures, plotted, problems, out_dir):
    run = results.run
    name = run.get("workflow_name") or "results"
    keyed = {k.source for k in keys if k.source}
    status = run.get("status", "")
    banner = ""
    failed = [n for n, r in sorted(results.nodes.items()) if r.attrs.get("status") == "failed"]
    if status not in ("ok", "") or failed:
        lines = "".join(f"<li>{e(n)}: {e(results.nodes[n].attrs.get('error', ''))}</li>"
                        for n in failed)
        banner = (f'<div class="failed"><strong>Run status: {e(status)}.</strong> Outputs of '
                  f"failed nodes, and of nodes downstream of them, are missing.<ul>{lines}</ul>"
                  "</div>")
    commit = run.get("git_commit") or "unknown commit"
    parts = [
        "<!DOCTYPE html>",
        '<html lang="en">',
        "<head>",
        '<meta charset="utf-8">',
        f"<title>maic report: {e(name)}</title>",
        f"<style>{CSS}</style>",
        "</head>",
        "<body>",
        f"<h1>maic report: {e(name)}</h1>",
        f'<p class="summary">{e(results.path)} · run {e(status)} · '
        f"{e(run.get('start_time', ''))} to {e(run.get('end_time', ''))} · "
        f"maic {e(run.get('core_version', ''))} ({e(commit)}) · seed {e(run.get('seed', ''))}"
        "</p>",
        banner,
        '<section id="key-numbers">',
        "<h2>Key numbers</h2>",
        _key_numbers(keys),
        "</section>",
        '<section id="warnings">',
        "<h2>Warnings</h2>",
        _warnings(results),
        "</section>",
        '<section id="plots">',
        "<h2>Plots</h2>",
        "".join(f'<p class="failed">{e(p)}</p>' for p in problems),
        _plots(figures, out_dir),
        "</section>",
        '<section id="tables">',
        "<h2>Small tables in full</h2>",
        _tables(results),
        "</section>",
        '<section id="contents">',
        "<h2>Everything in results.h5</h2>",
        _inventory(results, plotted, keyed),
        "</section>",
        '<section id="provenance">',
        "<h2>Provenance</h2>",
        _provenance(results),
        "</section>",
        '<p class="note">Written by maic report from results.h5 alone; rerun '
        "<code>maic report</code> on the same file for the same page.</p>",
        "</body>",
        "</html>",
        "",
    ]
    path.write_text("\n".join(p for p in parts if p), encoding="utf-8")
