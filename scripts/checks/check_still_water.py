#!/usr/bin/env python3
"""Still-water check at the last snapshot:
  - interior pressure against rho0 g (H - z) at the gauges;
  - wall pressure: the pressure at the floor interface (Shepard sum of fluid and wall particles
    with the case's kernel, volume-weighted, switched-off mDBC particles left out, at points dp/2
    apart on the flat floor, 2h from walls and the bump) against rho0 g (H - z_i);
  - gap: the mean height of the lowest fluid particle of each lattice column over the flat floor
    above the interface, against its value at t = 0 (dp/2 where the floor lies on the lattice);
  - the spurious fluid speed against sqrt(g H).
Prints a table; exits 1 outside tolerance.

usage: check_still_water.py RUNDIR GAUGEDIR [--ptol 0.02] [--vtol 0.01] [--gap-tol 0.25]
                            [--floor-z 0] [--floor-x 0:0.85,1.35:2.2]
H is the free surface measured by the level gauge (level.csv). The floor's first particle layer
lies on --floor-z (examples/01: the drawn polyline), so its interface is at floor-z + dp/2."""
import argparse
import glob
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import checklib  # noqa: E402
import sphpart  # noqa: E402


def read_series(path):
    """CSV written by `gauges`: '#' comment lines naming each column's position, then a header."""
    positions, rows, header = {}, [], None
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line.startswith("#"):
                m = re.match(r"#\s*(\w+) at x=(\S+) y=(\S+) (?:z=(\S+)|from)", line)
                if m:
                    positions[m.group(1)] = tuple(float(v) for v in m.groups()[1:] if v is not None)
                continue
            if header is None:
                header = line.split(",")
                continue
            rows.append([float(v) if v else math.nan for v in line.split(",")])
    return header, np.array(rows), positions


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("rundir")
    ap.add_argument("gaugedir")
    ap.add_argument("--ptol", type=float, default=0.02, help="relative pressure tolerance (default 0.02)")
    ap.add_argument("--vtol", type=float, default=0.01, help="max speed over sqrt(gH) (default 0.01)")
    ap.add_argument("--gap-tol", type=float, default=0.25,
                    help="tolerance in dp on the gap's growth from t = 0 (default 0.25)")
    ap.add_argument("--floor-z", type=float, default=0.0, help="z of the floor's first particle layer (default 0)")
    ap.add_argument("--floor-x", default="0:0.85,1.35:2.2",
                    help="x ranges of the flat floor, a:b,c:d (default examples/01's: 0:0.85,1.35:2.2)")
    a = ap.parse_args()

    g = 9.81
    _, const, par = checklib.read_case(a.rundir)
    attrs = const.attrib
    rho0, dp, h = float(attrs["rho0"]), float(attrs["dp"]), float(attrs["h"])
    cubic = par["Kernel"] == "1"  # 1 cubic spline, 2 Wendland

    lh, level, _ = read_series(os.path.join(a.gaugedir, "level.csv"))
    surface = level[-1, 1]
    ph, press, pos = read_series(os.path.join(a.gaugedir, "press.csv"))
    t_last = press[-1, 0]
    names = [h.split("[")[0].replace("p_", "") for h in ph[1:]]

    rows = []
    ok = True
    zs = [pos[n][2] for n in pos if n.startswith("P")]
    bottom = min(zs) - 0.1 * (surface - min(zs)) / 0.9 if zs else 0.0
    for k, name in enumerate(sorted(pos, key=lambda n: int(n[1:]) if n[1:].isdigit() else 0)):
        if not name.startswith("P"):
            continue
        z = pos[name][2]
        ref = rho0 * g * (surface - z)
        val = press[-1, 1 + k]
        err = abs(val - ref) / ref if ref > 0 else math.inf
        passed = err <= a.ptol
        ok &= passed
        rows.append((f"pressure at z={z:.3f} m", f"{ref:.1f} Pa", f"{val:.1f} Pa", f"{100 * err:.2f}%",
                     f"{100 * a.ptol:.1f}%", passed))

    parts = sorted(glob.glob(os.path.join(a.rundir, "Part_*.bin")), key=lambda q: int(q.rsplit("_", 1)[1][:-4]))
    info, fields = sphpart.read(parts[-1])
    fluid = fields["type"] == 2
    vmax = float(np.max(np.linalg.norm(fields["vel"][fluid], axis=1))) if fluid.any() else 0.0
    depth = surface - bottom
    vref = math.sqrt(g * depth)
    passed = vmax <= a.vtol * vref
    ok &= passed
    rows.append(("max fluid speed / sqrt(gH)", "0", f"{vmax:.4g} m/s", f"{100 * vmax / vref:.3f}%",
                 f"{100 * a.vtol:.1f}%", passed))
    # Wall pressure and gap over the flat floor.
    zi = a.floor_z + 0.5 * dp
    ranges = [tuple(float(v) for v in r.split(":")) for r in a.floor_x.split(",")]
    xs_f = fields["pos"][fluid][:, 0]
    zs_f = fields["pos"][fluid][:, 2]
    # The wall pressure as a sensor sees it: the kernel average over fluid and wall particles
    # (volume m/rho weights), the new mDBC's switched-off particles left out (boundmode 6: off).
    allp = np.ones(len(fields["type"]), bool)
    if "boundmode" in fields:
        allp &= ~((fields["type"] != 2) & (fields["boundmode"] == 6))
    xs_a, zs_a = fields["pos"][allp, 0], fields["pos"][allp, 2]
    rho_a = fields["rho"][allp]
    if "press" in fields:
        p_a = fields["press"][allp]
    else:
        B, gamma = float(attrs["B"]), float(attrs.get("gamma", 7))
        p_a = B * ((rho_a / rho0) ** gamma - 1)
    vol_a = np.where(fields["type"][allp] == 2, float(attrs["mass_fluid"]), float(attrs["mass_bound"])) / rho_a

    def shepard(x, z):
        q = np.hypot(xs_a - x, zs_a - z) / h
        near = q < 2
        qn = q[near]
        if cubic:
            w = np.where(qn < 1, 1 - 1.5 * qn ** 2 + 0.75 * qn ** 3, 0.25 * (2 - qn) ** 3)
        else:
            w = (1 - 0.5 * qn) ** 4 * (2 * qn + 1)
        w = w * vol_a[near]
        return float(np.sum(w * p_a[near]) / np.sum(w)) if w.sum() > 0 else math.nan

    def lowest_per_column(pos, typ):
        """Lowest fluid particle of each lattice column (nodes at multiples of dp) over the flat floor."""
        xs, zs = pos[typ == 2, 0], pos[typ == 2, 2]
        cols = np.rint(xs / dp).astype(int)
        low = {}
        for lo, hi in ranges:
            sel = (cols * dp > lo + 2 * h) & (cols * dp < hi - 2 * h)
            for col, z in zip(cols[sel], zs[sel]):
                low[col] = min(z, low.get(col, math.inf))
        return float(np.mean([z - zi for z in low.values()])) / dp if low else math.nan

    ref = rho0 * g * (surface - zi)
    worst, worst_x, worst_val = 0.0, None, None
    for lo, hi in ranges:
        for x in np.arange(lo + 2 * h, hi - 2 * h + 1e-9, 0.5 * dp):
            val = shepard(x, zi)
            err = abs(val - ref) / ref if math.isfinite(val) else math.inf
            if err > worst or worst_x is None:
                worst, worst_x, worst_val = err, x, val
    passed = worst <= a.ptol
    ok &= passed
    rows.append((f"wall pressure at the floor (worst, x={worst_x:.3f} m)", f"{ref:.1f} Pa", f"{worst_val:.1f} Pa",
                 f"{100 * worst:.2f}%", f"{100 * a.ptol:.1f}%", passed))
    # The gap against the lattice's own at t = 0 (dp/2 where the floor lies on the lattice; less
    # where the drawn floor falls between lattice rows).
    _, first = sphpart.read(parts[0])
    gap0 = lowest_per_column(first["pos"], first["type"])
    gap = lowest_per_column(fields["pos"], fields["type"])
    passed = abs(gap - gap0) <= a.gap_tol
    ok &= passed
    rows.append(("gap: lowest fluid above the floor interface", f"{gap0:.3f} dp (t=0)", f"{gap:.3f} dp",
                 f"{gap - gap0:+.3f} dp", f"{a.gap_tol:g} dp", passed))

    excluded = info["excluded"]
    rows.append(("excluded particles", "0", str(excluded), str(excluded), "0", excluded == 0))
    ok &= excluded == 0

    print(f"still water at t = {t_last:.3f} s, free surface z = {surface:.4f} m (level gauge)")
    checklib.print_table(rows, [48, 12, 14, 10, 9, 6])
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
