"""What the example checks (scripts/checks/check_*.py) share: reading the run's case.xml and the
post-processing CSVs, and printing the result table (quantity, reference, result, error, tolerance, pass/fail).

print_table also writes the table to WORK/check.csv (columns as TABLE_HEAD, pass = pass|FAIL),
which scripts/validate reads. WORK is the parent of the check's run folder: the first command-line
argument that is a folder holding case.xml (examples run `check_X.py WORK/run ...`). The
environment variable SPH_CHECK_CSV names another file; SPH_CHECK_CSV= (empty) writes none."""
import csv
import math
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np

TABLE_HEAD = ("quantity", "reference", "result", "error", "tolerance", "pass")

_written = set()  # check.csv files this process has written (a second table is appended)


def read_case(rundir):
    """The run's case.xml (written by solve, docs/FORMATS.md): (root element, <constants> element,
    {parameter key: value string})."""
    root = ET.parse(os.path.join(rundir, "case.xml")).getroot()
    par = {q.get("key"): q.get("value") for q in root.find("parameters").iter("parameter")}
    return root, root.find("constants"), par


def read_csv(path):
    """A CSV written by gauges/forces: '#' comment lines, a header line, then numbers (empty = NaN).
    Returns (header, rows as a 2D array)."""
    header, rows = None, []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line.startswith("#") or not line:
                continue
            if header is None:
                header = line.split(",")
                continue
            rows.append([float(v) if v else math.nan for v in line.split(",")])
    return header, np.array(rows)


def check_csv_path(argv=None):
    """Where the result table goes as CSV: $SPH_CHECK_CSV, else the parent of the run folder
    argument, else None (no run folder among the arguments)."""
    if "SPH_CHECK_CSV" in os.environ:
        return os.environ["SPH_CHECK_CSV"] or None
    for arg in (sys.argv[1:] if argv is None else argv):
        if arg.startswith("-"):
            continue
        if os.path.isfile(os.path.join(arg, "case.xml")):
            return os.path.join(os.path.dirname(os.path.abspath(arg.rstrip("/"))), "check.csv")
    return None


def write_table_csv(rows, path):
    """Writes rows (as print_table takes them) to path; appends if this process wrote it before.
    Written to a temporary file and renamed, so a half-written table never looks complete."""
    old = []
    if path in _written and os.path.exists(path):
        with open(path, newline="") as f:
            old = list(csv.reader(f))[1:]
    tmp = f"{path}.tmp{os.getpid()}"
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(TABLE_HEAD)
        w.writerows(old)
        for r in rows:
            w.writerow([str(c) for c in r[:5]] + ["pass" if r[5] else "FAIL"])
    os.replace(tmp, path)
    _written.add(path)


def print_table(rows, widths):
    """rows: (quantity, reference, result, error, tolerance, passed) tuples; widths: 6 column widths.
    Also writes the rows to check.csv (see the module's doc); a failure there only warns."""
    print("  ".join(h.ljust(w) for h, w in zip(TABLE_HEAD, widths)))
    for r in rows:
        cells = list(r[:5]) + ["pass" if r[5] else "FAIL"]
        print("  ".join(str(c).ljust(w) for c, w in zip(cells, widths)))
    path = check_csv_path()
    if path:
        try:
            write_table_csv(rows, path)
        except OSError as e:
            print(f"checklib: could not write {path}: {e}", file=sys.stderr)


def plot_channel_profiles(path, snaps, times, tau, gap, scale, series_at, profile_of, title, xlabel, ylabel):
    """The channel checks' figure: the row profiles (dots) at 0.1, 0.25, 0.5 and 1 decay times tau
    and at the end, with the series (lines). series_at(z, t) gives the series' vx at heights z
    above the lower interface; profile_of(fields) the rows' heights above it and their mean vx;
    vx is shown divided by `scale`, z by `gap`."""
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 3.6), dpi=90)
    zz = np.linspace(0, gap, 200)
    for frac in (0.1, 0.25, 0.5, 1.0, None):
        k = len(snaps) - 1 if frac is None else int(np.argmin(np.abs(times - frac * tau)))
        zs, vs = profile_of(snaps[k][1])
        line, = ax.plot(series_at(zz, times[k]) / scale, zz / gap, lw=1)
        ax.plot(vs / scale, zs / gap, "o", ms=3, color=line.get_color(), label=f"t = {times[k]:.2f} s")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path)
