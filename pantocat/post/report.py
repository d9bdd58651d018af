"""``report.html``: one self-contained page per run folder or study folder (images embedded as
base64, no external CSS, JS or fonts: it opens offline and can be mailed as one file)."""
from __future__ import annotations

import base64
import html
import json
import shlex
from pathlib import Path

from .output import write_text

RUN_FIGURES = (("contact_force.png", "Contact force along the line"),
               ("uplift.png", "Contact-wire uplift at the supports"),
               ("render/still_max_force.png", "The instant of the maximum contact force (pantocat render)"))
STATS = (("mean_N", "mean", "N"), ("std_N", "σ", "N"), ("stat_max_N", "mean + 3σ", "N"),
         ("stat_min_N", "mean − 3σ", "N"), ("max_N", "actual max", "N"), ("min_N", "actual min", "N"),
         ("contact_loss_pct", "contact loss", "%"))

_CSS = """
body{font-family:system-ui,-apple-system,'Segoe UI',Helvetica,Arial,sans-serif;margin:2em auto;max-width:1100px;
color:#222;line-height:1.4;padding:0 1em}
h1{font-size:1.5em;margin-bottom:.2em}h2{font-size:1.15em;margin-top:1.6em;border-bottom:1px solid #ddd}
table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ccc;padding:.25em .6em;text-align:right}
th{background:#f3f3f3}td.l,th.l{text-align:left}.pass{color:#176617}.fail{color:#b00;font-weight:bold}
figure{margin:1em 0}figure img{max-width:100%;border:1px solid #eee}figcaption{color:#555;font-size:.9em}
pre{background:#f7f7f7;padding:.8em;overflow:auto;font-size:.85em}code{background:#f3f3f3;padding:0 .2em}
.muted{color:#666}
"""


def _img(path: Path, caption: str) -> str:
    data = base64.b64encode(path.read_bytes()).decode("ascii")
    return (f'<figure><img alt="{html.escape(caption)}" src="data:image/png;base64,{data}">'
            f"<figcaption>{html.escape(caption)}</figcaption></figure>")


def _page(title: str, body: list[str]) -> str:
    return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<title>{html.escape(title)}</title><style>{_CSS}</style></head><body>\n"
            + "\n".join(body) + "\n</body></html>\n")


def _table(header: list[str] | None, rows: list[list[str]], left: int = 1) -> str:
    def cells(tag, values):
        return "".join(f'<{tag}{" class=l" if i < left else ""}>{v}</{tag}>' for i, v in enumerate(values))

    return ("<table>" + ("<tr>" + cells("th", header) + "</tr>" if header else "")
            + "".join("<tr>" + cells("td", r) + "</tr>" for r in rows) + "</table>")


def _f(v, fmt: str = ".1f") -> str:
    return "–" if v is None else format(v, fmt)


def statistics_rows(summary: dict) -> list[list[str]]:
    rows = []
    for p in summary["pantographs"]:
        entries = [(html.escape(p["name"]), p["stats"])] + [(f"&nbsp;&nbsp;{html.escape(s['name'])}", s["stats"])
                                                           for s in p.get("strips", [])]
        rows += [[name] + [_f(st[k], ".2f" if k == "contact_loss_pct" else ".1f") for k, _, _ in STATS]
                 for name, st in entries]
    return rows


def summary_rows(s: dict) -> list[list[str]]:
    sec = s["analysis_section_m"]
    rows = [("simulation file", html.escape(str(s.get("file", "")))), ("catenary", html.escape(s["catenary"])),
            ("speed", f"{s['speed_kmh']:.0f} km/h (wave speed {s['wave_speed_kmh']:.0f} km/h)"),
            ("solver", f"{html.escape(s['solver'])}, time step {1e3 * s['time_step_s']:g} ms"),
            ("analysis section", f"{sec[0]:g} – {sec[1]:g} m, filter {s['filter_hz']:g} Hz"),
            ("simulated / wall time", f"{s['simulated_time_s']:.2f} s / {s['wall_time_s']:.1f} s "
                                      f"(real-time factor {_f(s['real_time_factor'], '.2f')})"),
            ("steps, Newton iterations per step", f"{s['steps']}, {s['newton_iterations_per_step']:.2f}"),
            ("max uplift at the supports of the section", f"{_f(s['uplift_max_mm'])} mm")]
    return [[k, v] for k, v in rows]


def run_command(summary: dict, folder: Path) -> str:
    sim = summary.get("file") or "SIM.yaml"
    return f"pantocat run {shlex.quote(str(sim))} --out {shlex.quote(str(folder))}"


def run_report_html(folder: str | Path, summary: dict | None = None) -> str:
    folder = Path(folder)
    summary = summary or json.loads((folder / "summary.json").read_text())
    resolved = folder / "resolved_config.json"
    body = [f"<h1>{html.escape(summary['name'])}</h1>",
            f'<p class="muted">pantocat run report · {html.escape(str(folder))}</p>',
            "<h2>Summary</h2>", _table(None, summary_rows(summary)),
            "<h2>EN 50317 contact-force statistics (analysis section, filtered)</h2>",
            _table(["pantograph"] + [f"{label} [{unit}]" for _, label, unit in STATS], statistics_rows(summary)),
            "<h2>Figures</h2>"]
    body += [_img(folder / f, c) for f, c in RUN_FIGURES if (folder / f).is_file()]
    body += ["<h2>Reproduce</h2>", f"<pre>{html.escape(run_command(summary, folder))}</pre>"]
    if resolved.is_file():
        body += ["<h2>Resolved configuration</h2>",
                 "<p class=muted>SI units, files resolved, defaults filled in (resolved_config.json)</p>",
                 f"<details><summary>show</summary><pre>{html.escape(resolved.read_text())}</pre></details>"]
    return _page(summary["name"], body)


def write_run_report(folder: str | Path, summary: dict | None = None) -> Path:
    return write_text(Path(folder) / "report.html", run_report_html(folder, summary))


def _case_folders(folder: Path) -> list[Path]:
    return sorted((p for p in folder.iterdir() if (p / "summary.json").is_file()),
                  key=lambda p: json.loads((p / "summary.json").read_text())["speed_kmh"])


def study_report_html(folder: str | Path, kind: str, command: str) -> str:
    """A validation or sweep folder: the study's table, its figure, then every case."""
    folder = Path(folder)
    body = []
    if kind == "validation":
        v = json.loads((folder / "validation.json").read_text())
        title = v["study"]
        body += [f"<h1>{html.escape(title)}</h1>", f'<p class="muted">{html.escape(v["source"])}</p>',
                 f"<h2>Acceptance ranges: all pass: {'yes' if v['all_pass'] else 'no'}</h2>"]
        for c in v["cases"]:
            rows = [[html.escape(q["name"]), f"{q['value']:.2f} {html.escape(q['unit'])}",
                     f"{q['range'][0]:g} – {q['range'][1]:g} {html.escape(q['unit'])}",
                     '<span class="pass">yes</span>' if q["pass"] else '<span class="fail">no</span>']
                    for q in c["quantities"]]
            body += [f"<p><b>{c['speed_kmh']:.0f} km/h</b></p>", _table(["quantity", "value", "range", "pass"], rows)]
    else:
        s = json.loads((folder / "sweep.json").read_text())
        title = s["sweep"]
        body += [f"<h1>{html.escape(title)}</h1>", f'<p class="muted">{html.escape(str(s["simulation"]))}</p>']
        if (folder / "sweep.png").is_file():
            body.append(_img(folder / "sweep.png", "EN 50317 statistics and uplift against speed"))
    cases = _case_folders(folder)
    rows = []
    for c in cases:
        sm = json.loads((c / "summary.json").read_text())
        for p in sm["pantographs"]:
            st = p["stats"]
            rows.append([f'<a href="{html.escape(c.name)}/report.html">{html.escape(c.name)}</a>', html.escape(p["name"]),
                         f"{sm['speed_kmh']:.0f}"] + [_f(st[k], ".2f" if k == "contact_loss_pct" else ".1f")
                                                      for k, _, _ in STATS] + [_f(sm["uplift_max_mm"])])
    body += ["<h2>Cases</h2>", _table(["case", "pantograph", "speed [km/h]"]
                                      + [f"{label} [{unit}]" for _, label, unit in STATS] + ["uplift [mm]"], rows, 2)]
    for c in cases:
        sm = json.loads((c / "summary.json").read_text())
        body.append(f"<h2>{html.escape(c.name)}: {html.escape(sm['name'])}</h2>")
        body += [_img(c / f, c_) for f, c_ in RUN_FIGURES[:1] if (c / f).is_file()]
    body += ["<h2>Reproduce</h2>", f"<pre>{html.escape(command)}</pre>"]
    return _page(title, body)


def write_study_report(folder: str | Path, kind: str, command: str) -> Path:
    return write_text(Path(folder) / "report.html", study_report_html(folder, kind, command))
