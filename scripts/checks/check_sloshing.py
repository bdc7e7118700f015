#!/usr/bin/env python3
"""Sloshing check (examples/04_sloshing) against SPHERIC Test 10, water, lateral impact
(examples/04_sloshing/reference_spheric_test10.md).

Geometry as drawn: from the first snapshot (tank at rest) the fluid's extent gives the tank's
interfaces (dp/2 outside the outermost fluid particles: the fluid/wall interface of docs/DESIGN.md section 5.1),
the fill depth and the tank length; both are printed against the reference (93 mm, 900 mm).

Sensor 1 sits on the left wall centred 93 mm above the floor and rolls with the tank, so this
script probes it itself: at each snapshot the tank's roll angle is the least-squares rotation
(about the axis at the origin) that takes the wall particles of the first snapshot to their
present positions; the sensor's points, in the tank's frame, lie on a segment across the sensor's
face (diameter --sensor-d, centred at 93 mm above the floor interface) at --offset in front of the
left wall interface, and are rotated with it. The pressure at a point is the Shepard interpolation
of the fluid particles' pressure (the case's kernel, V = m/rho); a point whose kernel sum is below
0.3 is dry and reads 0 (air). The sensor reads the mean over its points (the area average of a
real sensor face, in 2D a segment).

Time: the sampled signal (one value per snapshot, so TimeOut must be fine) is smoothed by a
centred moving average over the model's own acoustic period of the water layer, 4 d / c0 (d the
fill depth, c0 the case's speed of sound; 20 ms at coefsound 20): a weakly compressible model puts
its water-hammer ringing at c0 / (4 d) = 50 Hz, 75 times lower than real water's, inside the band
of the hydrodynamic impact; averaging over one such period removes that mode and its harmonics
and keeps the slower hydrodynamic pressure the sensor measures (real water rings at 4 kHz). The
width follows from c0 and d only, not from the reference; --filter S overrides it, 0 = raw. Impacts: the sensor's wet episodes (some point wet; dry gaps shorter than T/4 merged: one
episode per roll cycle, from the bore's arrival to the drain) whose largest smoothed pressure
exceeds 15 mbar; that is the impact's peak (its raw peak is printed too). 15 mbar is the weakest
measured impact's mean - 3 sd (37.1 - 3 x 7.3): a slower run-up that wets the sensor by a few cm
(the first roll period gives one of about 6 mbar) is not an impact.
  * the first four peaks against the measured mean +- 2 sd of 100 repetitions;
  * timing: one impact per period, i.e. consecutive impacts T apart within 10 % (0.163 s).
--impacts N checks only the first N peaks (quick runs over a shorter time). Prints a table;
exits 1 outside tolerance.

usage: check_sloshing.py RUNDIR [--period 1.63] [--impacts 4] [--plot sensor1.png]"""
import argparse
import glob
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import checklib  # noqa: E402
import sphpart  # noqa: E402

REF = [(37.1, 7.3), (48.2, 15.0), (46.9, 17.1), (46.4, 13.2)]  # mbar: mean, sd of peaks 1-4
FILL, LENGTH = 0.093, 0.900  # m


def kernel_2d(q, h, kind):
    if kind == 2:  # Wendland C2
        aD = 7.0 / (4 * math.pi * h * h)
        return np.where(q < 2, aD * (1 - 0.5 * q) ** 4 * (2 * q + 1), 0.0)
    aD = 10.0 / (7 * math.pi * h * h)  # cubic spline
    return np.where(q <= 1, aD * (1 - 1.5 * q * q + 0.75 * q ** 3), np.where(q < 2, 0.25 * aD * (2 - q) ** 3, 0.0))


def moving_average(t, p, width):
    """Centred moving average over [t - width/2, t + width/2] (uneven samples allowed)."""
    if width <= 0:
        return p.copy()
    c = np.concatenate([[0.0], np.cumsum(0.5 * (p[1:] + p[:-1]) * np.diff(t))])  # trapezoid integral
    lo = np.clip(t - width / 2, t[0], t[-1])
    hi = np.clip(t + width / 2, t[0], t[-1])
    return (np.interp(hi, t, c) - np.interp(lo, t, c)) / np.maximum(hi - lo, 1e-12)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("rundir")
    ap.add_argument("--period", type=float, default=1.63)
    ap.add_argument("--sensor-z", type=float, default=FILL, help="sensor centre above the floor interface (m)")
    ap.add_argument("--sensor-d", type=float, default=0.0, help="sensor face diameter (m); 0: one point")
    ap.add_argument("--offset", type=float, default=None, help="probe distance in front of the wall interface (m); default dp/2")
    ap.add_argument("--filter", type=float, default=None,
                    help="moving-average width (s); default 4 d / c0 (the water layer's acoustic period); 0: raw samples")
    ap.add_argument("--threshold", type=float, default=15.0, help="impact threshold (mbar)")
    ap.add_argument("--timing-tol", type=float, default=0.10, help="impact spacing tolerance, fraction of T")
    ap.add_argument("--impacts", type=int, default=4, help="how many impact peaks to check (1-4)")
    ap.add_argument("--plot")
    a = ap.parse_args()

    _, c, par = checklib.read_case(a.rundir)
    dp, h, mass = float(c.get("dp")), float(c.get("h")), float(c.get("mass_fluid"))
    kind = int(par["Kernel"])
    T = a.period
    nimp = max(1, min(4, a.impacts))

    parts = sorted(glob.glob(os.path.join(a.rundir, "Part_*.bin")), key=lambda p: int(p.rsplit("_", 1)[1][:-4]))
    info0, f0 = sphpart.read(parts[0])
    fl0 = f0["type"] == 2
    xf = f0["pos"][fl0][:, [0, 2]]
    x_wall = xf[:, 0].min() - dp / 2  # left interface
    z_floor = xf[:, 1].min() - dp / 2
    depth = xf[:, 1].max() + dp / 2 - z_floor
    length = xf[:, 0].max() + dp / 2 - x_wall
    b0 = f0["type"] != 2
    ref_pos = dict(zip(f0["id"][b0].tolist(), f0["pos"][b0][:, [0, 2]]))
    ids0 = np.array(sorted(ref_pos))
    P0 = np.array([ref_pos[i] for i in ids0])
    off = dp / 2 if a.offset is None else a.offset
    npts = 1 if a.sensor_d <= 0 else max(2, int(math.ceil(a.sensor_d / (dp / 4))) + 1)
    zs = z_floor + a.sensor_z + (np.linspace(-a.sensor_d / 2, a.sensor_d / 2, npts) if npts > 1 else np.zeros(1))
    S0 = np.column_stack([np.full(npts, x_wall + off), zs])

    times, press, angles, wet = [], [], [], []
    for p in parts:
        info, f = sphpart.read(p)
        b = f["type"] != 2
        order = np.argsort(f["id"][b])
        ids = f["id"][b][order]
        P = f["pos"][b][order][:, [0, 2]]
        Q0 = P0[np.isin(ids0, ids)]
        Q = P[np.isin(ids, ids0)]
        phi = math.atan2(np.sum(Q0[:, 0] * Q[:, 1] - Q0[:, 1] * Q[:, 0]), np.sum(Q0[:, 0] * Q[:, 0] + Q0[:, 1] * Q[:, 1]))
        cs, sn = math.cos(phi), math.sin(phi)
        fl = f["type"] == 2
        x = f["pos"][fl][:, [0, 2]]
        rho = f["rho"][fl]
        pr = f["press"][fl]
        vals, anywet = [], False
        for s0 in S0:
            s = (s0[0] * cs - s0[1] * sn, s0[0] * sn + s0[1] * cs)
            r = np.hypot(x[:, 0] - s[0], x[:, 1] - s[1])
            near = r < 2 * h
            W = kernel_2d(r[near] / h, h, kind)
            V = mass / rho[near]
            S = float(np.sum(V * W))
            vals.append(float(np.sum(pr[near] * V * W) / S) if S >= 0.3 else 0.0)
            anywet |= S >= 0.3
        times.append(info["time"])
        press.append(np.mean(vals) / 100.0)  # mbar
        angles.append(math.degrees(phi))
        wet.append(anywet)
    t = np.array(times)
    raw = np.array(press)
    c0 = float(c.get("c0"))
    if a.filter is None:
        a.filter = 4 * depth / c0
    p = moving_average(t, raw, a.filter)
    tout = float(np.median(np.diff(t))) if len(t) > 1 else 0.0

    episodes = []  # (peak time, smoothed peak, raw peak)
    idx = np.where(np.array(wet))[0]
    if idx.size:
        breaks = np.where(np.diff(t[idx]) > T / 4)[0]
        for grp in np.split(idx, breaks + 1):
            span = np.arange(grp[0], grp[-1] + 1)
            m = span[int(np.argmax(p[span]))]
            if p[m] > a.threshold:
                episodes.append((t[m], p[m], float(raw[span].max())))

    rows, ok = [], True
    rows.append(("fill depth as drawn (info)", f"{1000 * FILL:.1f} mm", f"{1000 * depth:.1f} mm", "", "", True))
    rows.append(("tank length as drawn (info)", f"{1000 * LENGTH:.1f} mm", f"{1000 * length:.1f} mm", "", "", True))
    for i, (mean, sd) in enumerate(REF[:nimp]):
        if i < len(episodes):
            tp, pk, pr = episodes[i]
            passed = abs(pk - mean) <= 2 * sd
            rows.append((f"impact {i + 1} peak (at {tp:.3f} s)", f"{mean:.1f}+-{2 * sd:.1f} mbar", f"{pk:.1f} mbar",
                         f"{(pk - mean) / sd:+.1f} sd", "2 sd", passed))
            rows.append((f"  impact {i + 1} raw peak (info)", "", f"{pr:.1f} mbar", "", "", True))
        else:
            passed = False
            rows.append((f"impact {i + 1} peak", f"{mean:.1f}+-{2 * sd:.1f} mbar", "no impact", "", "2 sd", False))
        ok &= passed
    for i in range(1, min(len(episodes), nimp)):
        dtp = episodes[i][0] - episodes[i - 1][0]
        passed = abs(dtp - T) <= a.timing_tol * T
        ok &= passed
        rows.append((f"time impact {i} -> {i + 1}", f"{T:.3f} s", f"{dtp:.3f} s", f"{100 * (dtp - T) / T:+.1f}%",
                     f"{100 * a.timing_tol:.0f}%", passed))
    if len(episodes) < nimp:
        ok = False
    rows.append(("impacts found / periods run (info)", f"{t[-1] / T:.1f} periods", str(len(episodes)), "", "", True))
    rows.append(("max roll angle seen (info)", "4.00 deg", f"{np.max(np.abs(angles)):.2f} deg", "", "", True))

    print(f"SPHERIC Test 10 sloshing: dp = {dp:g} m ({depth / dp:.0f} per fill), h = {h / dp:g} dp, t = 0-{t[-1]:.3f} s, "
          f"{len(t)} snapshots (every {1000 * tout:.2f} ms), sensor 1: {npts} point(s) over {1000 * a.sensor_d:g} mm at "
          f"{1000 * off:.2f} mm in front of the wall, z = {1000 * a.sensor_z:g} mm above the floor; c0 = {c0:.2f} m/s, "
          f"moving average {1000 * a.filter:.1f} ms; Boundary={par['Boundary']} SlipMode={par['SlipMode']}")
    if a.filter > 0 and tout > a.filter / 4:
        print(f"warning: snapshots every {1000 * tout:.2f} ms are too coarse for a {1000 * a.filter:g} ms average "
              f"(use TOUT <= {1000 * a.filter / 4:.1f} ms)")
    checklib.print_table(rows, [34, 18, 13, 9, 9, 5])

    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 3.4), dpi=90)
        ax.plot(t, raw, lw=0.5, color="0.7", label="SPH sensor 1, raw samples")
        if a.filter > 0:
            ax.plot(t, p, lw=1.0, color="C0", label=f"SPH sensor 1, {1000 * a.filter:.1f} ms moving average (4 d / c0)")
        for i, (mean, sd) in enumerate(REF[:nimp]):
            if i < len(episodes):
                ax.errorbar([episodes[i][0]], [mean], yerr=[2 * sd], fmt="k_", capsize=3,
                            label="measured mean +- 2 sd" if i == 0 else None)
        ax.set_xlabel("t (s)")
        ax.set_ylabel("p (mbar)")
        top = max([2 * REF[i][0] for i in range(nimp)] + [float(np.max(p)) * 1.1 if len(p) else 0])
        ax.set_ylim(-5, top)
        ax.set_title(f"SPHERIC Test 10, sensor 1, dp = {dp:g} m, Boundary={par['Boundary']} SlipMode={par['SlipMode']}",
                     fontsize=9)
        ax.legend(fontsize=7, loc="upper left")
        fig.tight_layout()
        fig.savefig(a.plot)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
