#!/usr/bin/env python3
"""Writes docs/VALIDATION.md (and README.md's validation section) from the run folders kept by
scripts/validate, or from the tarballs it packs into results/validation/. A set (e.g. full-gpu)
that no source holds keeps its section of the existing report as it stands, with its plots, so
the report can be rebuilt from the results of one set while the others' results are elsewhere.
Standard library only; matplotlib, where importable, draws the speed-against-error plots (skipped
without it).

usage: validate_report.py [--out docs/VALIDATION.md] [--no-readme] DIR|TARBALL [DIR|TARBALL ...]
       validate_report.py --splice-recorded [--out docs/VALIDATION.md]   (scripts/long_run --record; the dam break's recorded runs)"""
import argparse
import csv
import glob
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import tarfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

README_BEGIN = "<!-- validation-begin (written by scripts/lib/validate_report.py) -->"
README_END = "<!-- validation-end -->"
METHOD_NAMES = {"dbc": "DBC", "mdbc": "mDBC SlipMode 1", "mdbc-noslip": "new mDBC no-slip",
                "mdbc-freeslip": "new mDBC free-slip"}
# The short ctest versions of three checks; ctest -R with these names runs them.
CI_GUARDS = [  # (check, test, source, CPU seconds of one run measured on a 2-core machine, 1 thread)
    ("still water (hydrostatics, rest)", "StillWater.HydrostaticPressureAndRestAfter2s", "tests/solver/test_still_water.cpp", 31),
    ("still water with the bump, new mDBC (wall pressure)", "MdbcE2e.StillWaterWithBumpIsHydrostaticAtTheWall",
     "tests/mdbc_e2e/test_mdbc_e2e.cpp", 36),
    ("Poiseuille, new mDBC no-slip (series solution)", "MdbcE2e.PoiseuilleNoSlipFollowsTheSeries",
     "tests/mdbc_e2e/test_mdbc_e2e.cpp", 2),
    ("dam break (2D surge front, Martin & Moyce 1952)", "DamBreak.SurgeFrontFollowsMartinMoyce",
     "tests/solver/test_dam_break.cpp", 52),
    ("long still-water run, new mDBC, 2000 of its 10^5 steps (hydrostatics 1 %, surface 0.25 dp)",
     "LongRun.StillWaterNewMdbc2000Steps", "scripts/long_run", 8),
]


# ---------------------------------------------------------------- reading results

def read_check_csv(path):
    """check.csv (scripts/checks/checklib.py) as a list of dicts, or None when absent."""
    if not os.path.isfile(path):
        return None
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return [dict(quantity=r["quantity"], reference=r["reference"], result=r["result"], error=r["error"],
                 tolerance=r["tolerance"], **{"pass": r["pass"].strip().lower() == "pass"}) for r in rows]


_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def parse_error(text):
    """'1.20%' -> (1.2, '%'); '+0.012 s' -> (0.012, 's'); '' -> (None, '')."""
    m = _NUMBER.search(text or "")
    if not m:
        return None, ""
    return abs(float(m.group(0))), text[m.end():].strip()


def headline(summary):
    """The headline error of a run: among the check rows whose quantity starts with the case's
    METRIC, the one with the largest |error| (a row without a number, e.g. 'never', counts as worst)."""
    key = summary.get("metric_key") or ""
    rows = [r for r in (summary.get("rows") or []) if key and r["quantity"].startswith(key)]
    if not rows:
        return None

    def badness(r):
        v, _ = parse_error(r["error"])
        return float("inf") if v is None else v
    worst = max(rows, key=badness)
    v, unit = parse_error(worst["error"])
    return dict(quantity=worst["quantity"], error=worst["error"] or worst["result"], value=v, unit=unit,
                passed=worst["pass"], matched=len(rows))


def _extract(tarball):
    stem = os.path.basename(tarball)
    for ext in (".tar.gz", ".tgz", ".tar"):
        if stem.endswith(ext):
            stem = stem[: -len(ext)]
    dest = os.path.join(ROOT, "out", "validate", "imported", stem)
    if os.path.exists(dest):
        shutil.rmtree(dest)
    os.makedirs(dest)
    with tarfile.open(tarball) as tar:
        for m in tar.getmembers():
            if m.name.startswith("/") or ".." in m.name.split("/") or not (m.isfile() or m.isdir()):
                raise SystemExit(f"validate_report: {tarball}: unsafe member {m.name}")
        tar.extractall(dest)
    return dest


CFG_KEYS = ("QUICK_DPS", "QUICK_VARS", "FULL_DPS", "FULL_VARS", "METHODS", "METRIC", "PLOT")


def read_cfg(path):
    """Sources the shell file in bash and returns its CFG_KEYS as strings."""
    script = '. "$1" || exit 3; for v in ' + " ".join(CFG_KEYS) + '; do printf "%s=%s\\0" "$v" "${!v}"; done'
    out = subprocess.run(["bash", "-c", script, "validate.cfg", path], capture_output=True, text=True)
    if out.returncode != 0:
        raise RuntimeError(f"{path}: sourcing failed: {out.stderr.strip()}")
    cfg = {}
    for item in out.stdout.split("\0"):
        if "=" in item:
            k, v = item.split("=", 1)
            cfg[k] = v.strip()
    return cfg


def cfg_dps(case, mode):
    """The spacings examples/CASE/validate.cfg lists now for MODE (QUICK or FULL); [] if none."""
    path = os.path.join(ROOT, "examples", case, "validate.cfg")
    return read_cfg(path).get(f"{mode}_DPS", "").split() if os.path.isfile(path) else []


def load_sets(sources):
    """{setid: dict(info=merged set.json, runs=[summary with 'dir'])} from folders and tarballs."""
    sets = {}
    for src in sources:
        if os.path.isfile(src) and (src.endswith((".tar.gz", ".tgz", ".tar"))):
            src = _extract(src)
        if not os.path.isdir(src):
            raise SystemExit(f"validate_report: {src}: neither a folder nor a .tar.gz")
        roots = [dp for dp, _d, files in os.walk(src) if "set.json" in files]
        if not roots:
            raise SystemExit(f"validate_report: {src}: no set.json below it (not a scripts/validate folder)")
        for root in roots:
            with open(os.path.join(root, "set.json")) as f:
                info = json.load(f)
            sid = info["setid"]
            entry = sets.setdefault(sid, dict(info=dict(info, calls=[], cases={}, not_run=[]), runs={}))
            merged = entry["info"]
            for c in info.get("calls", []):
                if not any(c["command"] == d["command"] and c["started"] == d["started"] for d in merged["calls"]):
                    merged["calls"].append(c)
            merged["calls"].sort(key=lambda c: c["started"])
            merged["wall_s"] = sum(c.get("wall_s") or 0 for c in merged["calls"])
            for k in ("device_name", "commit", "host"):
                if info.get(k) and info[k] not in str(merged.get(k)).split(" | "):
                    merged[k] = f"{merged[k]} | {info[k]}"
            if info.get("jobs") and info["jobs"] not in merged.setdefault("jobs_seen", []):
                merged["jobs_seen"].append(info["jobs"])
            for case, ci in info.get("cases", {}).items():
                if ci.get("status") == "run" or case not in merged["cases"]:
                    merged["cases"][case] = ci
            for n in info.get("not_run", []):
                if n not in merged["not_run"]:
                    merged["not_run"].append(n)
            for dp, _d, files in os.walk(root):
                if "summary.json" in files:
                    with open(os.path.join(dp, "summary.json")) as f:
                        s = json.load(f)
                    s["dir"] = dp
                    entry["runs"][(s["case"], s["method"], s["dp"])] = s
    for e in sets.values():
        # A spacing is kept when the case's validate.cfg lists it now or it is among the newest call's
        # runs of that case and method; older runs at spacings dropped from the set since are
        # superseded (e.g. 06's dp 0.025).
        mode = e["info"]["setid"].split("-")[0].upper()
        for case, method in {k[:2] for k in e["runs"]}:
            listed = [float(d) for d in cfg_dps(case, mode)]
            keys = [k for k in e["runs"] if k[:2] == (case, method)]
            last_start = max(e["runs"][k].get("started", "") for k in keys)
            newest_call = max((c["started"] for c in e["info"]["calls"] if c["started"] <= last_start), default="")
            for key in keys:
                if listed and not any(abs(float(key[2]) - v) <= 1e-9 * v for v in listed) \
                        and e["runs"][key].get("started", "") < newest_call:
                    del e["runs"][key]
        # a run that one call had no time for and another call made is not "not run"
        e["info"]["not_run"] = [n for n in e["info"]["not_run"]
                                if (n["case"], n["method"], n["dp"]) not in e["runs"]]
        e["runs"] = sorted(e["runs"].values(), key=lambda s: (s["case"], method_rank(s["method"]), -float(s["dp"])))
    return sets


def method_rank(m):
    return {"dbc": 0, "mdbc": 1, "mdbc-noslip": 2, "mdbc-freeslip": 3}.get(m, 9)


def method_group(s):
    if s.get("new_mdbc"):
        return "new"
    return "dbc" if s.get("boundary") == "1" or s["method"] == "dbc" else "mdbc"


# ---------------------------------------------------------------- plots

def have_matplotlib():
    try:
        import matplotlib  # noqa: F401
        return True
    except ImportError:
        return False


def plot_speed_error(runs, case, metric, device, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    pts = [(s, headline(s)) for s in runs]
    pts = [(s, h) for s, h in pts if h and h["value"] is not None and s.get("solve_wall_s")]
    if not pts:
        return False
    positive = [h["value"] for _s, h in pts if h["value"] > 0]
    floor = min(positive) / 3 if positive else 1e-3
    unit = pts[0][1]["unit"]
    fig, ax = plt.subplots(figsize=(5.2, 3.6), dpi=90)
    for m in sorted({s["method"] for s, _h in pts}, key=method_rank):
        mine = sorted([(s, h) for s, h in pts if s["method"] == m], key=lambda p: float(p[0]["dp"]), reverse=True)
        xs = [s["solve_wall_s"] for s, _h in mine]
        ys = [max(h["value"], floor) for _s, h in mine]
        line, = ax.plot(xs, ys, "-", lw=1, label=METHOD_NAMES.get(m, m))
        for (s, h), x, y in zip(mine, xs, ys):
            ax.plot([x], [y], "o", ms=6, color=line.get_color(),
                    mfc=line.get_color() if s["status"] == "pass" else "white")
            ax.annotate(f"dp {dp_str(s['dp'])}", (x, y), textcoords="offset points", xytext=(4, 3), fontsize=6)
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter
    for axis, scale in ((ax.xaxis, ax.set_xscale), (ax.yaxis, ax.set_yscale)):
        scale("log")
        axis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
        axis.set_major_formatter(FuncFormatter(lambda v, _pos: f"{v:g}"))
        axis.set_minor_formatter(NullFormatter())
    ax.set_xlabel("solver wall time (s)")
    ax.set_ylabel("headline error" + (f" ({unit})" if unit else ""))
    ax.set_title(f"{case}: worst '{metric}' error against wall time ({device})\n"
                 "filled = whole check passes, hollow = fails", fontsize=8)
    ax.legend(fontsize=7)
    ax.grid(True, which="both", lw=0.3, alpha=0.5)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return True


def read_series(path):
    """(header, columns) of a gauges/forces CSV ('#' comments, a header line, numbers; empty = NaN)."""
    header, cols = None, None
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            if header is None:
                header = line.split(",")
                cols = [[] for _ in header]
                continue
            for c, v in zip(cols, line.split(",")):
                c.append(float(v) if v else float("nan"))
    return header, cols


def plot_series_fallback(s, path):
    """Where a run has no check plot (no matplotlib where it ran, no snapshots here): its gauge and
    force series as they are, without the reference."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    files = [os.path.join(s["dir"], d, f) for d, f in (("gauges", "press.csv"), ("gauges", "level.csv"),
                                                        ("forces", "forces.csv"))]
    files = [f for f in files if os.path.isfile(f)]
    if not files:
        return False
    fig, axs = plt.subplots(1, len(files), figsize=(4 * len(files), 3), dpi=90, squeeze=False)
    for ax, f in zip(axs[0], files):
        header, cols = read_series(f)
        if not header:
            continue
        for name, col in list(zip(header, cols))[1:9]:
            if name.startswith("wet_"):
                continue
            ax.plot(cols[0], col, lw=0.8, label=name)
        ax.set_xlabel(header[0])
        ax.set_title(os.path.relpath(f, s["dir"]), fontsize=8)
        ax.legend(fontsize=6)
    fig.suptitle(f"{s['case']} {s['method']} dp {s['dp']}: SPH series only (the check wrote no plot)", fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return True


def rebuild_check_plot(s):
    """Re-runs the check for its plot where the run folder still holds the snapshots (the check's
    table is not rewritten: SPH_CHECK_CSV is empty)."""
    cmd = s.get("check_cmd")
    if not cmd or not os.path.isfile(os.path.join(s["dir"], "run", "Part_0000.bin")):
        return None
    args = shlex.split(cmd)
    args[0] = sys.executable
    # runs recorded before the checks moved to scripts/checks/
    args = [re.sub(r"/scripts/(check_\w+\.py)$", r"/scripts/checks/\1", a) if not os.path.exists(a) else a
            for a in args]
    env = dict(os.environ, SPH_CHECK_CSV="")
    try:
        subprocess.run(args, capture_output=True, timeout=600, env=env)
    except (OSError, subprocess.SubprocessError):
        return None
    plots = [a for a in args if a.endswith(".png")]
    if plots and os.path.isfile(plots[-1]):
        return os.path.relpath(plots[-1], s["dir"])
    return None


# ---------------------------------------------------------------- markdown

def dp_str(dp):
    return f"{float(dp):.4g}"


def cell(text):
    return str(text).replace("|", "\\|").replace("\n", " ")


def fmt_wall(s):
    return f"{s['solve_wall_s']:.1f}" if s.get("solve_wall_s") is not None else "-"


def device_cell(s):
    if s["device"] == "cpu":
        return f"CPU, {s['threads']} thread{'s' if (s.get('threads') or 1) > 1 else ''}" if s.get("threads") else "CPU"
    return s.get("device_name") or "GPU"


def headline_table(entry, link=True):
    """One line per case: the headline error of each method group at the case's finest dp."""
    info, runs = entry["info"], entry["runs"]
    out = ["| case | headline error (check row) | finest dp | DBC | mDBC SlipMode 1 | new mDBC | new mDBC passes, all dps |",
           "|---|---|---|---|---|---|---|"]
    for case in sorted(info["cases"]):
        ci = info["cases"][case]
        mine = [s for s in runs if s["case"] == case]
        if ci.get("status") != "run" or not mine:
            budget = [n for n in info.get("not_run", []) if n["case"] == case]
            why = "not run (the call's --budget was spent)" if budget else f"skipped: {ci.get('reason', 'no runs')}"
            out.append(f"| {case} | {cell(why)} | | | | | |")
            continue
        finest = min(float(s["dp"]) for s in mine)
        cells = {}
        for grp in ("dbc", "mdbc", "new"):
            rs = [s for s in mine if method_group(s) == grp and float(s["dp"]) == finest]
            parts = []
            for s in rs:
                h = headline(s)
                val = h["error"] if h else "n/a"
                tag = f"{METHOD_NAMES.get(s['method'], s['method'])}: " if grp == "new" and len(rs) > 1 else ""
                parts.append(f"{tag}{val} {'pass' if s['status'] == 'pass' else '**' + s['status'] + '**'}")
            cells[grp] = "; ".join(parts) or "-"
        new = [s for s in mine if method_group(s) == "new"]
        npass = f"{sum(s['status'] == 'pass' for s in new)}/{len(new)}" if new else "-"
        name = f"[{case}](#{anchor(info['setid'], case)})" if link else case
        quantities = {h["quantity"] for h in (headline(s) for s in mine) if h}
        metric = quantities.pop() if len(quantities) == 1 else (f"{ci.get('metric')}..." if ci.get("metric") else "-")
        out.append(f"| {name} | {cell(metric)} | {finest:.4g} | {cell(cells['dbc'])} | {cell(cells['mdbc'])} | "
                   f"{cell(cells['new'])} | {npass} |")
    return out


def anchor(setid, case):
    return re.sub(r"[^a-z0-9_-]", "", f"{setid}-{case}".lower().replace(" ", "-"))


def case_section(entry, case, figdir, report_dir, can_plot):
    info, runs = entry["info"], entry["runs"]
    ci = info["cases"][case]
    sid = info["setid"]
    mine = [s for s in runs if s["case"] == case]
    out = [f'<a id="{anchor(sid, case)}"></a>', f"### {case} ({sid})", ""]
    if ci.get("status") != "run" or not mine:
        budget = [n for n in info.get("not_run", []) if n["case"] == case]
        if budget:
            out += [f"Not run: {', '.join(n['method'] + ' dp ' + n['dp'] for n in budget)} ({budget[0]['reason']}).", ""]
        else:
            out += [f"Skipped: {ci.get('reason', 'no runs')}.", ""]
        return out
    by_vars = {}  # runs from several calls may have run with other make variables than the case's now
    for r in mine:
        by_vars.setdefault(r.get("vars", ci.get("vars")) or "(none)", []).append(r)
    if len(by_vars) > 1:
        vars_text = "; ".join(f"`{v}` ({', '.join(METHOD_NAMES.get(r['method'], r['method']) + ' dp ' + r['dp'] for r in rs)})"
                              for v, rs in by_vars.items())
    else:
        vars_text = f"`{next(iter(by_vars))}`"
    out += [f"Headline error: the check row starting with `{ci.get('metric')}` (the worst of the matching rows). "
            f"Extra make variables: {vars_text}.", "",
            "| method | dp (m) | particles | steps | wall time (s) | device | error metric | pass/fail |",
            "|---|---|---|---|---|---|---|---|"]
    for s in mine:
        h = headline(s)
        metric = f"{h['error']} ({h['quantity']})" if h else "n/a"
        status = "pass" if s["status"] == "pass" else f"**{s['status']}**"
        out.append(f"| {cell(METHOD_NAMES.get(s['method'], s['method']))} | {dp_str(s['dp'])} | {s.get('particles', '-')} | "
                   f"{s.get('steps', '-')} | {fmt_wall(s)} | {cell(device_cell(s))} | {cell(metric)} | {status} |")
    for n in info.get("not_run", []):
        if n["case"] == case:
            out.append(f"| {cell(METHOD_NAMES.get(n['method'], n['method']))} | {dp_str(n['dp'])} | | | | | not run: "
                       f"{cell(n['reason'])} | - |")
    out.append("")
    notes = []
    for s in mine:
        fails = [r for r in (s.get("rows") or []) if not r["pass"]]
        what = "; ".join(f"{r['quantity']}: {r['result']} vs {r['reference']} (error {r['error'] or '-'}, "
                         f"tolerance {r['tolerance'] or '-'})" for r in fails)
        extra = "; ".join(s.get("notes") or [])
        if what or extra:
            notes.append(f"- {METHOD_NAMES.get(s['method'], s['method'])}, dp {dp_str(s['dp'])}: "
                         + "; ".join(x for x in (what, extra) if x))
        if s["status"] == "ERROR" and s.get("log_tail"):
            notes.append("  last lines of make.log: `" + cell(" / ".join(ln.strip() for ln in s["log_tail"][-4:]))[:400] + "`")
    if notes:
        out += ["Failed check rows:", ""] + notes + [""]
    rel = os.path.relpath(figdir, report_dir)
    if can_plot:
        png = f"{sid}_{case}_speed_error.png"
        if plot_speed_error(mine, case, ci.get("metric"), device_cell(mine[0]), os.path.join(figdir, png)):
            out += [f"![{case}: error against wall time]({rel}/{png})", ""]
    else:
        out += ["(No speed-against-error plot: matplotlib was not importable when this report was written; "
                "`scripts/validate --report-only` on a machine with it draws it.)", ""]
    finest = min(float(s["dp"]) for s in mine)
    shown = []
    for grp in ("new", "dbc"):
        cands = [s for s in mine if method_group(s) == grp and float(s["dp"]) == finest]
        for s in cands[:1]:
            plot = s.get("plot")
            if (not plot or not os.path.isfile(os.path.join(s["dir"], plot))) and can_plot:
                plot = rebuild_check_plot(s)
            if plot and os.path.isfile(os.path.join(s["dir"], plot)):
                png = f"{sid}_{case}_{s['method']}_dp{s['dp']}.png"
                shutil.copyfile(os.path.join(s["dir"], plot), os.path.join(figdir, png))
                shown.append(f"![{case}, {METHOD_NAMES.get(s['method'], s['method'])}, dp {dp_str(s['dp'])}]({rel}/{png})")
            elif can_plot and plot_series_fallback(s, os.path.join(figdir, f"{sid}_{case}_{s['method']}_dp{s['dp']}.png")):
                png = f"{sid}_{case}_{s['method']}_dp{s['dp']}.png"
                shown.append(f"![{case}, {METHOD_NAMES.get(s['method'], s['method'])}, dp {dp_str(s['dp'])}, series only]"
                             f"({rel}/{png})")
            else:
                shown.append(f"(no comparison plot for {METHOD_NAMES.get(s['method'], s['method'])} dp {s['dp']}: "
                             "the check wrote none)")
    if shown:
        out += ["Comparison plots of the check (finest dp; new mDBC, then DBC):", ""] + shown + [""]
    return out


def shown_command(cmd):
    """A call's command without the options that only say where its files went (--report, --work,
    --results, --no-readme): those name folders of the machine it ran on."""
    return re.sub(r" --(?:report|work|results)(?:=| )\S+| --no-readme\b", "", cmd)


def set_header(entry):
    info, runs = entry["info"], entry["runs"]
    wall = info.get("wall_s") or 0
    cpu_s = sum(s.get("total_wall_s") or 0 for s in runs)
    new = [s for s in runs if s.get("new_mdbc")]
    calls = info.get("calls", [])
    out = [f"## {info['setid']}: {len(runs)} run{'' if len(runs) == 1 else 's'} on {info.get('device_name')}", "",
           f"- {' or '.join(str(j) for j in info.get('jobs_seen') or [info.get('jobs')])} run(s) at a time"
           + (" (wall times of runs that shared the device are longer than alone)"
              if max(info.get("jobs_seen") or [info.get("jobs") or 1]) > 1 else "")
           + (f", THREADS={info['threads']}" if info.get("threads") else "")
           + f", commit {info.get('commit')}, host {info.get('host')}",
           f"- wall time of the whole set: {wall / 60:.1f} min"
           + (f" in {len(calls)} calls" if len(calls) > 1 else "") + f" (runs added up: {cpu_s / 60:.1f} min)"]
    for c in calls:
        out.append(f"- `{shown_command(c['command'])}`: started {c['started']}, {c.get('wall_s', 0) / 60:.1f} min, "
                   f"cases {', '.join(c.get('cases', [])) or '-'}")
    out += [f"- pass: {sum(s['status'] == 'pass' for s in runs)}, fail: {sum(s['status'] == 'FAIL' for s in runs)}, "
            f"errors: {sum(s['status'] == 'ERROR' for s in runs)}; new mDBC passing: "
            f"{sum(s['status'] == 'pass' for s in new)}/{len(new)}"
            + (f"; not run (time budget): {len(info['not_run'])}" if info.get("not_run") else ""), ""]
    return out


LONG_RUNS = os.path.join(ROOT, "docs", "validation")  # long_run_dp<DP>.md, one per spacing recorded


def recorded_lines(pattern, none_text):
    """The lines of docs/validation's files matching `pattern`, one after the other (or none_text)."""
    recorded = sorted(glob.glob(os.path.join(LONG_RUNS, pattern))) if os.path.isdir(LONG_RUNS) else []
    out = []
    for path in recorded:
        with open(path) as f:
            out += f.read().rstrip("\n").split("\n") + [""]
    return out if recorded else [none_text, ""]


def long_run_section():
    """'## Long run': what scripts/long_run checks and its last recorded result at each spacing
    (docs/validation/long_run_dp<DP>.md, written by `scripts/long_run --record`)."""
    out = ["## Long run", "",
           "`scripts/long_run` runs a 2D still-water tank (0.4 m wide, 0.3 m of water, "
           "`scripts/lib/long_still_water_Def.xml`) with the new mDBC (no-slip) for 10^5 time steps on the CPU and "
           "checks that it stays hydrostatic: the pressure at four probes (0.1-0.7 of the depth, mid-tank; the mean "
           "of the last 1000 steps) within 1 % of rho0 g (H - z), no particle excluded, the free surface within "
           "0.25 dp of where it started (`scripts/checks/check_long_run.py`), at dp 0.01 m by default (1200 fluid "
           "particles, 30 over the depth). The ctest "
           "`LongRun.StillWaterNewMdbc2000Steps` runs it for 2000 steps.", ""]
    return out + recorded_lines("long_run_dp*.md", "No result recorded yet (`scripts/long_run --record`).")


def dambreak_whole_section():
    """'## The whole dam break': examples/06 to 6 s against every measured trace, its recorded runs
    (docs/validation/dambreak3d_whole_dp<DP>.md, each written from a run's check table by hand, with
    its figure beside it)."""
    out = ["## The whole dam break (06, to 6 s)", "",
           "examples/06_dambreak3d with the experiment's 1 m walls, run to 6 s (the return wave's second "
           "impact near 4.8 s), checked against all eight measured pressure traces and the four heights "
           "(`scripts/checks/check_dambreak3d.py`; examples/06_dambreak3d/README.md gives the rows, their "
           "tolerances and sources). Too long for `scripts/validate --full` under the device's 10-minute "
           "limit at dp 0.01, so each run is recorded on its own.", ""]
    return out + recorded_lines("dambreak3d_whole_dp*.md", "No run recorded yet.")


def floating_gpu_section():
    """'## Floating bodies on the GPU': examples/08 and 09 at the spacings the CPU sets do not reach, each
    recorded run (docs/validation/floating_gpu_*.md, written from the runs' check tables by hand)."""
    out = ["## Floating bodies on the GPU (08, 09)", "",
           "examples/08_floating_box and 09_floating_waves at finer spacings than the quick set's, solved on the "
           "GPU machine and checked here (`scripts/checks/check_floating_box.py`, `check_floating_waves.py`); "
           "the rows, tolerances and sources are in each example's README.", ""]
    return out + recorded_lines("floating_gpu_*.md", "No run recorded yet.")


RECORDED_SECTIONS = {"## Long run": long_run_section, "## The whole dam break (06, to 6 s)": dambreak_whole_section,
                     "## Floating bodies on the GPU (08, 09)": floating_gpu_section}


def splice_recorded(report):
    """Replaces the report's recorded sections (RECORDED_SECTIONS; each added before '## Running it'
    where missing) with what docs/validation holds now."""
    with open(report) as f:
        lines = f.read().split("\n")
    for heading, section in RECORDED_SECTIONS.items():
        start = next((i for i, l in enumerate(lines) if l == heading), None)
        if start is None:
            start = end = next(i for i, l in enumerate(lines) if l == "## Running it")
        else:
            end = next((i for i in range(start + 1, len(lines)) if lines[i].startswith("## ")), len(lines))
        lines[start:end] = section()
    tmp = report + f".tmp{os.getpid()}"
    with open(tmp, "w") as f:
        f.write("\n".join(lines))
    os.replace(tmp, report)
    print(f"validate_report: {report}: recorded sections written ({', '.join(RECORDED_SECTIONS)})")
    return 0


def running_section():
    return ["## Running it", "",
            "```",
            "scripts/validate --quick                  # CPU, 2 runs at a time, THREADS=1 (about 15 min on 2 cores)",
            "scripts/validate --quick --cases 01,03    # some cases only; --jobs N, --work DIR, --list",
            "scripts/validate --full --device gpu      # the finer spacings, on a machine with an NVIDIA GPU",
            "scripts/validate --report-only out/validate/quick-cpu results/validation/*.tar.gz",
            "```", "",
            "Each call adds its cases to its set's folder (`out/validate/quick-cpu`, `out/validate/full-gpu`) "
            "and packs the report's inputs (check tables, summaries, the check plots and the gauge/force CSVs; "
            "no snapshots) into `results/validation/validation-<set>-<cases>.tar.gz` after every run "
            "(`--results DIR` or `$SPH_RESULTS` elsewhere). Neither folder is kept in git: the report is. "
            "`--report-only` rebuilds it from run folders and tarballs; a set that none of them holds keeps "
            "its section as it stands. Where the GPU machine lacks the build's libraries (CGAL, VTK), "
            "`scripts/gpu/pack_tools` bundles the tools with them, and `SPH_BIN=<bundle>/bin "
            "scripts/validate --full --device gpu` runs the set there; `--budget S` and `--methods`/`--dps` "
            "split the set into calls that fit a time limit.", "",
            "The whole `--full` set is about 25 minutes of H100 time with 5-6 runs sharing the card (on "
            "2026-12-13 two calls of 9.1 and 7.4 minutes made 33 of its 36 runs; the longest single runs are "
            "04 at dp 0.0031, about 5 minutes each when shared, and 05 at D/dp 39.3, 2.5 minutes); under a limit of 10 minutes a "
            "command it takes three calls, e.g. `--cases 04 --jobs 3`, `--cases 01,05 --jobs 6` and "
            "`--cases 02,03,06 --jobs 6`.", ""]


def ci_section():
    out = ["## CI guards (ctest)", "",
           "Short ctest versions of the still-water, Poiseuille and dam-break checks run in CI on the CPU "
           "(`ctest -R NAME`; CPU time of one run on a 2-core machine, one thread; the 3D SPHERIC Test 2 case has no "
           "ctest of its own, its 2D dam-break counterpart guards the free-surface front):", "",
           "| check | ctest | source | CPU time |", "|---|---|---|---|"]
    out += [f"| {a} | `{b}` | `{c}` | {d} s |" for a, b, c, d in CI_GUARDS]
    return out + [""]


def update_readme(sets, figdir, primary):
    path = os.path.join(ROOT, "README.md")
    if not os.path.isfile(path):
        return
    with open(path) as f:
        text = f.read()
    if README_BEGIN not in text or README_END not in text:
        print(f"validate_report: {path} has no validation markers; left alone", file=sys.stderr)
        return
    entry = sets[primary]
    lines = [README_BEGIN, "",
             f"Headline of `docs/VALIDATION.md` ({primary}, {entry['info'].get('device_name')}; "
             f"`scripts/validate --quick` on a CPU, `--full` on a GPU): the headline error of each wall model at "
             "each case's finest spacing of the set, pass/fail of the whole check table.", ""]
    lines += headline_table(entry, link=False)
    pick = None
    for case in ("03_poiseuille", "01_still_water"):
        p = os.path.join(figdir, f"{primary}_{case}_speed_error.png")
        if os.path.isfile(p):
            pick = p
            break
    if pick is None:
        cand = sorted(f for f in os.listdir(figdir) if f.startswith(primary) and f.endswith("_speed_error.png"))
        pick = os.path.join(figdir, cand[0]) if cand else None
    if pick:
        lines += ["", f"![speed against error]({os.path.relpath(pick, ROOT)})"]
    lines += ["", README_END]
    start = text.index(README_BEGIN)
    end = text.index(README_END) + len(README_END)
    new = text[:start] + "\n".join(lines) + text[end:]
    tmp = path + f".tmp{os.getpid()}"
    with open(tmp, "w") as f:
        f.write(new)
    os.replace(tmp, path)


_SET_HEADING = re.compile(r"^## (\S+): \d+ runs? on ")


def kept_sections(report, rebuilt):
    """{setid: lines} of the sets in the existing report that are not among `rebuilt`: each from its
    '## <set>: N runs on ...' heading to the next '## ' heading."""
    if not os.path.isfile(report):
        return {}
    with open(report) as f:
        lines = f.read().split("\n")
    kept, sid = {}, None
    for line in lines:
        if line.startswith("## "):
            m = _SET_HEADING.match(line)
            sid = m.group(1) if m and m.group(1) not in rebuilt else None
        if sid:
            kept.setdefault(sid, []).append(line)
    return kept


def build(sources, report, readme=True):
    """Writes the report from the sources; re-runs itself under an interpreter with matplotlib when
    this one has none. Returns 0."""
    if not have_matplotlib() and not os.environ.get("SPH_REPORT_NO_REEXEC"):
        for py in (os.environ.get("PY"), "/usr/bin/python3", shutil.which("python3")):
            if py and os.path.realpath(py) != os.path.realpath(sys.executable) and shutil.which(py) and \
                    subprocess.run([py, "-c", "import matplotlib, numpy"], capture_output=True).returncode == 0:
                args = [py, os.path.abspath(__file__), "--out", report] + (["--no-readme"] if not readme else []) + \
                       [os.path.abspath(s) for s in sources]
                return subprocess.run(args, env=dict(os.environ, SPH_REPORT_NO_REEXEC="1")).returncode
    sets = load_sets(sources)
    can_plot = have_matplotlib()
    report = os.path.abspath(report)
    report_dir = os.path.dirname(report)
    figdir = os.path.join(report_dir, "validation")
    os.makedirs(figdir, exist_ok=True)
    kept = kept_sections(report, set(sets))
    order = sorted(set(sets) | set(kept), key=lambda sid: (not sid.startswith("full"), sid))
    for sid in sets:
        if can_plot:
            for f in os.listdir(figdir):
                if f.startswith(sid + "_") and f.endswith(".png"):
                    os.remove(os.path.join(figdir, f))
    lines = ["# Validation: speed against error", "",
             "Written by `scripts/validate` (through `scripts/lib/validate_report.py`); do not edit by hand. Rebuild "
             "from the kept run folders or packed results with `scripts/validate --report-only DIR|TARBALL ...` "
             "(the results are not in git: `scripts/validate` packs them into `results/validation/`; a set that "
             "no source holds keeps its section as it stands).",
             "",
             "Each example runs with each wall model of its `validate.cfg` at each particle spacing "
             "(`make -C examples/NN ... check`). *wall time* is the solver's (the last `walltime` of "
             "`run/runlog.csv`; gencase, post-processing and the check come on top); *particles* counts fluid and "
             "boundary particles at t = 0; *error metric* is the case's headline row of the check table "
             "(`METRIC` in `validate.cfg`, the worst of the rows that start with it); *pass/fail* is the whole "
             "check table (every row within its tolerance). New mDBC means Boundary=2 with SlipMode 2 (no-slip) "
             "or 3 (free-slip); `scripts/validate` exits non-zero when one of those runs fails. DBC and mDBC "
             "SlipMode 1 failures (the gap, the wall pressure, the wall shear) are results.", ""]
    for sid in order:
        if sid in kept:
            lines += kept[sid]
            print(f"validate_report: {sid}: no source given, its section kept as it stands")
            continue
        entry = sets[sid]
        lines += set_header(entry)
        lines += [f"### Headline ({sid})", ""] + headline_table(entry) + [""]
        for case in sorted(entry["info"]["cases"]):
            lines += case_section(entry, case, figdir, report_dir, can_plot)
    lines += long_run_section() + dambreak_whole_section() + floating_gpu_section() + running_section() + ci_section()
    tmp = report + f".tmp{os.getpid()}"
    with open(tmp, "w") as f:
        f.write("\n".join(lines))
    os.replace(tmp, report)
    print(f"validate_report: wrote {report}" + ("" if can_plot else " (no plots: matplotlib missing)"))
    if readme and os.path.abspath(report) == os.path.join(ROOT, "docs", "VALIDATION.md"):
        if order[0] in sets:
            update_readme(sets, figdir, order[0])
        else:
            print(f"validate_report: README.md's validation section left alone (its set, {order[0]}, was kept)")
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sources", nargs="*")
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "VALIDATION.md"))
    ap.add_argument("--no-readme", action="store_true")
    ap.add_argument("--splice-recorded", dest="splice_recorded", action="store_true",
                    help="only rewrite the report's recorded sections ('Long run', 'The whole dam break', 'Floating "
                         "bodies on the GPU') from docs/validation/long_run_dp*.md, dambreak3d_whole_dp*.md and "
                         "floating_gpu_*.md")
    a = ap.parse_args()
    if a.splice_recorded:
        return splice_recorded(a.out)
    if not a.sources:
        ap.error("give the run folders or tarballs to build the report from")
    return build(a.sources, a.out, readme=not a.no_readme)


if __name__ == "__main__":
    sys.exit(main())
