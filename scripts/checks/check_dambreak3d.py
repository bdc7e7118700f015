#!/usr/bin/env python3
"""3D dam-break check (examples/06_dambreak3d) against SPHERIC Test 2 (Kleefsman et al. 2005),
examples/06_dambreak3d/reference_kleefsman2005.md.

From the gauges' press.csv (points P1-P4, in that order) and level.csv (lines H1, H2, H3, H4). Where
RUNDIR/probes.csv (solve --probe) holds one column per sensor at the gauges' points, the pressure
series of P1-P4 come from it instead: the solver samples them every time step, so the running
means below are true time averages, not means of one sample per snapshot (impact spikes last
less than the 1 ms between snapshots). Means are time-weighted (each sample stands for half the
gaps to its neighbours), which on evenly spaced snapshots is the plain sample mean. The line
under the table's title says which source was used.
  * arrival time at P1-P4: the first sample time the point is wet with p > 10 % of the measured
    first peak; tolerance 0.02 s (5 % of the arrival time; the experiment's arrival is read off a
    1 kHz trace) plus h / U_front, the time the front (U_front = 2.97 m/s, the measured mean speed
    from the gate to the box: 1.1675 m in 0.393 s) takes to cross one smoothing length: a pressure
    probe of kernel radius 2h cannot place the front better than that;
  * first peak at P1-P4: the largest pressure within 0.05 s of the arrival (the measured first
    peaks come 0.016-0.035 s after their arrivals; later surges are other events) of the pressure averaged
    over one acoustic period of the impact layer, T = 4 x 0.161 m / c0 (a centred running mean):
    at c0 = 44 m/s the weakly compressible water rings at about 1/T (70-80 Hz) after the impact, an
    oscillation of +-10 kPa that real water (c = 1480 m/s) does not have at this scale, and single
    samples of it are not the measured peak. A dry sample counts as 0 (gauge): a dry sensor reads
    the atmosphere, so a window over the wetting moment averages what the sensor saw, not only its
    first wet samples (leaving the dry ones out halved the window at the front). Tolerance 40 %
    (the remark: impact peaks scatter by 20-40 % between repetitions). The single-sample maximum is printed beside it.
    The peaks are judged only where the probe resolves its sensor, 2h <= 0.04 m (the spacing of
    P1-P4; dp <= 0.0154 m at h = 1.3 dp): a coarser probe's kernel reaches the next sensors (at
    dp = 0.05, 2h = 0.13 m spans most of the 0.161 m face, and P1 and P2 read 19.6 and 19.4 kPa, one
    value), so its "peak" is a face average of an impact resolved by two or three particle rows,
    printed as information;
  * a sensor less than one dp below the box's discretised top edge sits on the edge at this
    resolution, where the flow separates: its rows are printed as information. The edge is read
    from the particles (the box's top row, mk 11, plus dp/2, above the floor's interface): the
    Makefile draws the box so that its top row is the lattice node nearest 0.161 m, which keeps
    P4 (0.141 m) judged at dp 0.0125 (0.0215 m below the edge) and 0.01 (0.019 m), information at
    0.025 and 0.05 (0.009 m);
  * P1 impulse from the arrival to 0.48 s (information): the validation summary's trace (a rise to
    11.2 kPa at 0.415 s, a fall to the 7-9 kPa plateau by 0.43 s, the plateau to 0.48 s) holds
    about 0.67 kPa s (0.60-0.75 with the plateau's range); unlike a peak, the impulse does not
    depend on the artificial sound speed (it is the momentum the flow brings);
  * P1 plateau: the mean pressure over 0.43-0.48 s against the measured 7-9 kPa, with the same
    20 % scatter on each end (5.6-10.8 kPa);
  * reservoir height H1 at 0.40 s and 0.48 s against 0.459 m and 0.434 m; tolerance 5 %. Heights
    are measured from the floor's fluid/wall interface, dp/2 below the lowest fluid row at t = 0
    (level.csv gives absolute z);
  * H2 and H4: printed (first wet time and the level at the end); validation/ holds no measured
    values for them, so they are information only, not pass/fail.
Pressure is the gauge pressure (Pa) interpolated by `gauges`. Prints a table; exits 1 outside
tolerance.

usage: check_dambreak3d.py RUNDIR GAUGEDIR [--plot pressure.png]"""
import argparse
import glob
import math
import os
import re
import sys

import numpy as np
trapezoid = getattr(np, "trapezoid", None) or np.trapz  # numpy 2 renamed trapz

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import checklib  # noqa: E402
import sphpart  # noqa: E402

REF_P = [  # sensor, arrival (s), first peak (Pa), time of peak (s), height (m)
    ("P1", 0.393, 11200.0, 0.415, 0.021),
    ("P2", 0.410, 8100.0, 0.426, 0.061),
    ("P3", 0.422, 6500.0, 0.457, 0.101),
    ("P4", 0.429, 7200.0, 0.455, 0.141),
]
REF_H1 = [(0.40, 0.459), (0.48, 0.434)]
U_FRONT = (1.992 - 0.8245) / 0.393  # measured mean front speed from the gate to the box face (m/s)
BOX_HEIGHT = 0.161
SENSOR_SPACING = 0.04  # between P1, P2, P3 and P4 (m)
BOX_MK = 11  # the box's global mk (mkbound 1 + 1 + fluidcount 9; DamBreak3D_Def.xml)


def sample_weights(t):
    """The time each sample stands for (half the gaps to its neighbours; the ends' one gap), so
    that a mean over unevenly spaced samples (solver probes: every time step) weighs them by time;
    on evenly spaced samples all weights are equal and the mean is the plain sample mean."""
    if t.size < 2:
        return np.ones_like(t)
    g = np.diff(t)
    return 0.5 * (np.concatenate(([g[0]], g)) + np.concatenate((g, [g[-1]])))


def running_mean(t, p, width):
    """Centred time-weighted running mean of p over `width` seconds (NaN = dry samples are left out)."""
    w = np.where(np.isfinite(p), sample_weights(t), 0.0)
    cw = np.concatenate(([0.0], np.cumsum(w)))
    cwp = np.concatenate(([0.0], np.cumsum(w * np.where(np.isfinite(p), p, 0.0))))
    lo = np.searchsorted(t, t - 0.5 * width - 1e-12, side="left")
    hi = np.searchsorted(t, t + 0.5 * width + 1e-12, side="right")
    den = cw[hi] - cw[lo]
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(den > 0, (cwp[hi] - cwp[lo]) / np.where(den > 0, den, 1.0), np.nan)


def point_coords(path):
    """The points of a gauges press.csv or a solver probes.csv, from their '# Pk at x=.. y=.. z=.. m' lines."""
    pts = []
    with open(path) as f:
        for line in f:
            m = re.match(r"#\s*P(\d+) at x=(\S+) y=(\S+) z=(\S+) m", line)
            if m:
                pts.append(tuple(float(v) for v in m.group(2, 3, 4)))
            elif not line.startswith("#"):
                break
    return pts


def pressure_series(rundir, gaugedir, npts_max):
    """(source line, t, p[n, k], wet[n, k]) of P1-P4: the solver's probes (RUNDIR/probes.csv, sampled
    every time step or every --probe-every steps) when they are the gauges' points, else gauges'
    press.csv (one sample per snapshot)."""
    gpath = os.path.join(gaugedir, "press.csv")
    ph, pr = checklib.read_csv(gpath)
    npts = min(sum(1 for h in ph if h.startswith("p_")), npts_max)
    gpts = point_coords(gpath)[:npts]
    ppath = os.path.join(rundir, "probes.csv")
    why = "no probes.csv in the run folder"
    if os.path.exists(ppath):
        qh, qr = checklib.read_csv(ppath)
        qpts = point_coords(ppath)
        if len(qh) - 1 != npts_max or len(qpts) != npts_max:
            why = f"{ppath} has {len(qh) - 1} probes, not one per sensor P1-P4"
        elif len(gpts) != npts or any(max(abs(a - b) for a, b in zip(g, q)) > 1e-6 for g, q in zip(gpts, qpts)):
            why = f"{ppath}'s probes are not the gauges' points"
        elif qr.ndim != 2 or qr.shape[0] < 2:
            why = f"{ppath} has fewer than two samples"
        else:
            p = qr[:, 1:1 + npts]
            src = f"pressure P1-P4 from the solver's probes, {ppath} ({qr.shape[0]} samples)"
            return src, qr[:, 0], p, np.isfinite(p)
    p = pr[:, 1:1 + npts]
    wet = pr[:, 1 + npts:1 + 2 * npts] > 0.5
    return f"pressure P1-P4 from the snapshots, {gpath} ({pr.shape[0]} samples; {why})", pr[:, 0], p, wet


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("rundir")
    ap.add_argument("gaugedir")
    ap.add_argument("--arrival-tol", type=float, default=0.02)
    ap.add_argument("--peak-tol", type=float, default=0.40)
    ap.add_argument("--level-tol", type=float, default=0.05)
    ap.add_argument("--peak-window", type=float, default=0.05, help="first peak: within this time after the arrival (s)")
    ap.add_argument("--plot")
    a = ap.parse_args()

    _, cst, par = checklib.read_case(a.rundir)
    dp, h, c0 = float(cst.get("dp")), float(cst.get("h")), float(cst.get("c0"))
    t_ac = 4 * BOX_HEIGHT / c0
    arr_tol = a.arrival_tol + h / U_FRONT

    source, t, P, W = pressure_series(a.rundir, a.gaugedir, len(REF_P))
    npts = P.shape[1]
    rows, ok = [], True

    def add(q, ref, res, err, tol, passed, judged=True):
        """A table row; a row that is not judged (information) passes."""
        nonlocal ok
        passed = bool(passed) or not judged
        ok &= passed
        rows.append((q, ref, res, err, tol, passed))

    parts = sorted(glob.glob(os.path.join(a.rundir, "Part_*.bin")), key=lambda q: int(q.rsplit("_", 1)[1][:-4]))
    _, f0 = sphpart.read(parts[0])
    floor = float(f0["pos"][f0["type"] == 2, 2].min()) - 0.5 * dp
    box = f0["mk"] == BOX_MK
    if not box.any():
        sys.exit(f"check_dambreak3d: {parts[0]}: no particle of the box (mk {BOX_MK})")
    box_top = float(f0["pos"][box, 2].max()) + 0.5 * dp - floor
    peaks_resolved = 2 * h <= SENSOR_SPACING + 1e-12

    for i, (name, t_arr, p_peak, t_peak, z_s) in enumerate(REF_P[:npts]):
        judged = box_top - z_s >= dp - 1e-9
        if not judged:
            name = f"{name} (info: {1e3 * (box_top - z_s):.1f} mm below the edge < dp)"

        p = P[:, i]
        wet = W[:, i]
        hit = np.where(wet & (p > 0.1 * p_peak))[0]
        if hit.size == 0:
            add(f"{name} arrival", f"{t_arr:.3f} s", "never", "", f"{arr_tol:.3f} s", False, judged=judged)
            add(f"{name} first peak, {1e3 * t_ac:.0f} ms mean", f"{p_peak / 1e3:.1f} kPa", "-", "", f"{100 * a.peak_tol:.0f}%", False,
                judged=judged and peaks_resolved)
            continue
        ta = t[hit[0]]
        add(f"{name} arrival (p > {0.1 * p_peak / 1e3:.2f} kPa)", f"{t_arr:.3f} s", f"{ta:.3f} s",
            f"{ta - t_arr:+.3f} s", f"{arr_tol:.3f} s", abs(ta - t_arr) <= arr_tol, judged=judged)
        pm = running_mean(t, np.where(wet, p, 0.0), t_ac)
        win = (t >= ta) & (t <= ta + a.peak_window) & wet
        k = np.nanargmax(np.where(win & np.isfinite(pm), pm, -np.inf))
        kr = np.nanargmax(np.where(win, p, -np.inf))
        err = (pm[k] - p_peak) / p_peak
        peak_name = f"{name} first peak, {1e3 * t_ac:.0f} ms mean (at {t[k]:.3f} s; meas. {t_peak:.3f})"
        if not peaks_resolved:
            peak_name += f" (info: 2h = {2 * h:.3f} m > {SENSOR_SPACING} m between sensors)"
        add(peak_name, f"{p_peak / 1e3:.1f} kPa", f"{pm[k] / 1e3:.2f} kPa", f"{100 * err:+.0f}%", f"{100 * a.peak_tol:.0f}%",
            abs(err) <= a.peak_tol, judged=judged and peaks_resolved)
        rows.append((f"{name} single-sample max (info, at {t[kr]:.3f} s)", f"{p_peak / 1e3:.1f} kPa", f"{p[kr] / 1e3:.2f} kPa",
                     f"{100 * (p[kr] - p_peak) / p_peak:+.0f}%", "", True))
        if name == "P1":
            sel = (t >= 0.43) & (t <= 0.48)
            if sel.any() and t[-1] >= 0.48:
                ws = np.where(wet, sample_weights(t), 0.0)[sel]
                m = float(np.sum(ws * np.where(wet[sel], p[sel], 0.0)) / np.sum(ws)) if ws.sum() > 0 else math.nan
                add("P1 plateau mean 0.43-0.48 s", "7-9 kPa", f"{m / 1e3:.2f} kPa", "", "5.6-10.8 kPa",
                    5600 <= m <= 10800, judged=judged)
                imp_sel = (t >= ta) & (t <= 0.48)
                imp = float(trapezoid(np.where(wet[imp_sel], p[imp_sel], 0.0), t[imp_sel]))
                rows.append((f"P1 impulse {ta:.3f}-0.48 s (info; summary trace)", "0.67 kPa s", f"{imp / 1e3:.2f} kPa s",
                             f"{100 * (imp / 670 - 1):+.0f}%", "", True))

    lh, lv = checklib.read_csv(os.path.join(a.gaugedir, "level.csv"))
    tl = lv[:, 0]
    lv[:, 1:] -= floor
    names = ["H1", "H2", "H3", "H4"]
    for tr, href in REF_H1:
        if tl[-1] + 1e-9 < tr:
            add(f"H1 at {tr:.2f} s", f"{href:.3f} m", "run too short", "", f"{100 * a.level_tol:.0f}%", False)
            continue
        hv = float(np.interp(tr, tl, lv[:, 1]))
        err = (hv - href) / href
        add(f"H1 at {tr:.2f} s", f"{href:.3f} m", f"{hv:.3f} m", f"{100 * err:+.1f}%", f"{100 * a.level_tol:.0f}%",
            abs(err) <= a.level_tol)
    add("H1 at 0 s (info)", "0.547 m", f"{lv[0, 1]:.3f} m", "", "", True)
    for j in (1, 3):
        if lv.shape[1] <= 1 + j:
            break
        col = lv[:, 1 + j]
        wet = np.where(np.isfinite(col) & (col > 0.02))[0]
        first = f"{tl[wet[0]]:.3f} s" if wet.size else "dry"
        rows.append((f"{names[j]}: water (> 2 cm) from; level at {tl[-1]:.2f} s (info)", "no data",
                     f"{first}; {col[-1]:.3f} m" if np.isfinite(col[-1]) else f"{first}; dry", "", "", True))

    print(f"SPHERIC Test 2 dam break: dp = {dp:g} m, t = 0-{t[-1]:.3f} s, Boundary={par['Boundary']} "
          f"SlipMode={par['SlipMode']}, heights from the floor interface z = {floor:.4f} m")
    print(f"  (arrival tolerance {a.arrival_tol:g} s + h/U_front = {arr_tol:.3f} s; peaks of the running mean over "
          f"T = 4 x {BOX_HEIGHT} m / c0 = {1e3 * t_ac:.1f} ms, c0 = {c0:.1f} m/s, h = {h:.4g} m)")
    print(f"  {source}")
    checklib.print_table(rows, [58, 10, 12, 7, 9, 5])

    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axs = plt.subplots(1, 2, figsize=(8, 3.2), dpi=90)
        for i, (name, t_arr, p_peak, t_peak, _) in enumerate(REF_P[:npts]):
            wet_i = W[:, i]
            line, = axs[0].plot(t, P[:, i] / 1e3, lw=0.5, alpha=0.5)
            axs[0].plot(t, running_mean(t, np.where(wet_i, P[:, i], 0.0), t_ac) / 1e3, lw=1.2,
                        color=line.get_color(), label=f"{name} SPH, {1e3 * t_ac:.0f} ms mean")
            axs[0].plot([t_peak], [p_peak / 1e3], "*", color=line.get_color(), ms=8)
            axs[0].axvline(t_arr, color=line.get_color(), lw=0.5, ls=":")
        axs[0].set_xlim(0.3, t[-1])
        axs[0].set_xlabel("t (s)")
        axs[0].set_ylabel("p (kPa)")
        axs[0].set_title("box face: SPH; measured peak (*), arrival (:)", fontsize=8)
        axs[0].legend(fontsize=7)
        for j in range(lv.shape[1] - 1):
            axs[1].plot(tl, lv[:, 1 + j], lw=1, label=names[j] if j < 4 else f"L{j}")
        axs[1].plot([0] + [r[0] for r in REF_H1], [0.547] + [r[1] for r in REF_H1], "k*", label="H1 measured")
        axs[1].set_xlabel("t (s)")
        axs[1].set_ylabel("water height above the floor (m)")
        axs[1].legend(fontsize=7)
        fig.suptitle(f"SPHERIC Test 2, dp = {dp:g} m", fontsize=9)
        fig.tight_layout()
        fig.savefig(a.plot)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
