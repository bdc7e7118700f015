#!/usr/bin/env python3
"""Couette check (examples/07_couette): the SPH velocity profile of a start-up Couette flow against
the series solution (Morris, Fox & Zhu 1997; examples/07_couette/reference_couette.md).

  * the error at a time is the L2 (RMS over the lattice rows of fluid particles) of the row's mean
    vx minus the series at the row's mean z and the snapshot's own time, relative to U;
  * its tolerance at that time is the same norm for the series of the gap with both walls
    --wall-offset dp (default 0.2) inside the interfaces: what a no-slip wall acting that far from
    its interface costs (0.47 % of U at the end of the default run, 25 particles across);
  * transient: at t = 0.1, 0.25, 0.5 and 1 decay times tau = d^2/(pi^2 nu) (the snapshot nearest
    to each); steady state: at the last snapshot (at least 4 tau);
  * the moving plate: its particles' displacement along x since t = 0, modulo the period, against
    U t modulo the period (the plate slides through the periodic boundary);
  * where the walls act (information): where the straight line fitted to the last profile (less
    the series' decaying part) is 0 and U, as offsets from the interfaces in dp (+: into the fluid).

The interfaces are taken from the particles (dp/2 in front of the innermost wall rows), U from the
moving plate's mvrect motion in the run's case.xml, nu from Visco. The lower plate must be fixed
and the upper one moving. Prints a table; exits 1 outside tolerance.

usage: check_couette.py RUNDIR [--plot out.png] [--wall-offset 0.2]"""
import argparse
import glob
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import checklib  # noqa: E402
import sphpart  # noqa: E402


def series(z, t, d, U, nu, terms=400):
    """Morris et al. (1997): plates at z = 0 (fixed) and z = d (moving at U from t = 0), fluid at rest
    at t = 0: U z/d + (2U/pi) sum_n (-1)^n/n sin(n pi z/d) exp(-n^2 pi^2 nu t/d^2)."""
    z = np.asarray(z, dtype=float)
    v = U * z / d
    for n in range(1, terms + 1):
        decay = math.exp(-(n * math.pi) ** 2 * nu * t / (d * d))
        if decay < 1e-17:
            break
        v = v + 2 * U / (math.pi * n) * (-1) ** n * np.sin(n * math.pi * z / d) * decay
    return v


def shifted_series(z, t, d, U, nu, off):
    """The series for walls `off` inside the interfaces at 0 and d (0 below, U above)."""
    z = np.asarray(z, dtype=float)
    v = series(np.clip(z - off, 0, d - 2 * off), t, d - 2 * off, U, nu)
    return np.where(z <= off, 0.0, np.where(z >= d - off, U, v))


def case_values(rundir):
    root, c, par = checklib.read_case(rundir)
    moving = [b for b in root.find("mktable").iter("mk") if b.get("type") == "moving"]
    if len(moving) != 1:
        sys.exit("check_couette: expected one moving boundary (the upper plate)")
    motion = root.find("motions")[int(moving[0].get("motion"))]
    segs = list(motion.iter("segment"))
    if len(segs) != 1 or segs[0].get("kind") != "mvrect" or float(segs[0].get("start")) != 0:
        sys.exit("check_couette: expected the moving plate to have one mvrect motion from t = 0")
    vel = segs[0].find("velocity")
    U, uz = float(vel.get("x")), float(vel.get("z"))
    if uz != 0 or float(vel.get("y")) != 0:
        sys.exit("check_couette: the plate must move along x")
    dmin, dmax = root.find("parameters/simulationdomain/posmin"), root.find("parameters/simulationdomain/posmax")
    return dict(dp=float(c.get("dp")), h=float(c.get("h")), nu=float(par["Visco"]), U=U, mk=int(moving[0].get("mk")),
                period=float(dmax.get("x")) - float(dmin.get("x")), boundary=par["Boundary"], slip=par["SlipMode"])


def profile(fields, dp, z0):
    """(z of each fluid row, mean vx of the row)."""
    fluid = fields["type"] == 2
    z = fields["pos"][fluid, 2]
    vx = fields["vel"][fluid, 0]
    rows = np.floor((z - z0) / dp).astype(np.int64)
    keys = np.unique(rows)
    return np.array([z[rows == k].mean() for k in keys]), np.array([vx[rows == k].mean() for k in keys])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("rundir")
    ap.add_argument("--plot", help="write the profiles to this PNG")
    ap.add_argument("--wall-offset", type=float, default=0.2,
                    help="the tolerance: the error of walls this many dp inside the interfaces")
    a = ap.parse_args()

    cs = case_values(a.rundir)
    dp, nu, U, period = cs["dp"], cs["nu"], cs["U"], cs["period"]
    parts = sorted(glob.glob(os.path.join(a.rundir, "Part_*.bin")), key=lambda p: int(p.rsplit("_", 1)[1][:-4]))
    snaps = [sphpart.read(p) for p in parts]
    f0 = snaps[0][1]
    fz = f0["pos"][f0["type"] == 2, 2]
    fixed_z = f0["pos"][f0["type"] == 0, 2]
    moving_z = f0["pos"][f0["type"] == 1, 2]
    if not (moving_z.min() > fz.max() and fixed_z.max() < fz.min()):
        sys.exit("check_couette: expected the fixed plate below the fluid and the moving plate above it")
    z_lo = fixed_z.max() + 0.5 * dp   # interface of the fixed plate
    z_hi = moving_z.min() - 0.5 * dp  # interface of the moving plate
    d = z_hi - z_lo
    tau = d * d / (math.pi ** 2 * nu)
    off = a.wall_offset * dp
    times = np.array([s[0]["time"] for s in snaps])

    def l2(k):
        zs, vs = profile(snaps[k][1], dp, z_lo)
        t = times[k]
        ref = series(zs - z_lo, t, d, U, nu)
        err = float(np.sqrt(np.mean((vs - ref) ** 2)) / abs(U))
        tol = float(np.sqrt(np.mean((shifted_series(zs - z_lo, t, d, U, nu, off) - ref) ** 2)) / abs(U))
        return err, tol

    rows, ok = [], True
    for frac in (0.1, 0.25, 0.5, 1.0):
        k = int(np.argmin(np.abs(times - frac * tau)))
        err, tol = l2(k)
        passed = err <= tol and abs(times[k] - frac * tau) <= 0.1 * frac * tau
        ok &= passed
        rows.append((f"start-up profile L2 at t={times[k]:.3f} s ({frac:g} tau)", "0", f"{100 * err:.3f}% U",
                     f"{100 * err:.3f}%", f"{100 * tol:.3f}%", passed))
    t_end = times[-1]
    err, tol = l2(len(snaps) - 1)
    steady = t_end >= 4 * tau
    passed = err <= tol and steady
    ok &= passed
    rows.append((f"profile L2 at t={t_end:.3f} s ({t_end / tau:.1f} tau)", "0", f"{100 * err:.3f}% U",
                 f"{100 * err:.3f}%", f"{100 * tol:.3f}%", passed))

    # The moving plate's particles: displacement along x since t = 0, modulo the period.
    info_end, f_end = snaps[-1]
    mv0 = f0["type"] == 1
    x0 = dict(zip(f0["id"][mv0].tolist(), f0["pos"][mv0, 0].tolist()))
    mv = f_end["type"] == 1
    disp = np.array([(x - x0[i]) % period for i, x in zip(f_end["id"][mv].tolist(), f_end["pos"][mv, 0].tolist())])
    want = (U * t_end) % period
    dev = float(np.max(np.abs((disp - want + 0.5 * period) % period - 0.5 * period)))
    inside = bool(np.all((f_end["pos"][mv, 0] >= 0) & (f_end["pos"][mv, 0] < period)))
    # Position precision: the CPU keeps double; the GPU stores each position as a float offset
    # from its cell (< 2 cells of 2h in 2D), rounding once per step (solver/cuda/cell_position.h):
    # at most steps * 2^-24 * 2 cells, plus 1e-6 dp for the double arithmetic of U t.
    with open(os.path.join(a.rundir, "runlog.csv")) as f:
        steps = sum(1 for _ in f) - 1
    pos_tol = 1e-6 * dp + steps * 2.0 ** -24 * 2 * (2 * cs["h"])
    passed = dev <= pos_tol and inside
    ok &= passed
    rows.append(("moving plate: x shift mod period, max dev", f"{want:.6g} m", f"{np.median(disp):.6g} m",
                 f"{dev / dp:.1e} dp", f"{pos_tol / dp:.1e} dp", passed))

    # Where the walls act: the line through the last profile less the series' decaying part.
    zs, vs = profile(f_end, dp, z_lo)
    zr = zs - z_lo
    steady_part = vs - (series(zr, t_end, d, U, nu) - U * zr / d)
    slope, icpt = np.polyfit(zr, steady_part, 1)
    lo, hi = -icpt / slope, (U - icpt) / slope
    rows.append(("effective no-slip walls, fixed and moving (+: into the fluid; info)", "0, 0 dp",
                 f"{lo / dp:+.3f}, {(d - hi) / dp:+.3f} dp", "", "", True))
    excl = info_end["excluded"]
    rows.append(("excluded particles", "0", str(excl), str(excl), "0", excl == 0))
    ok &= excl == 0

    print(f"Couette: d = {d:.4f} m ({len(zs)} particles across, dp = {dp:g} m), U = {U:g} m/s, nu = {nu:g} m^2/s, "
          f"Re = {abs(U) * d / nu:.3g}, tau = {tau:.4f} s, period {period:g} m, "
          f"Boundary={cs['boundary']} SlipMode={cs['slip']}; tolerance: walls {a.wall_offset:g} dp inside the interfaces")
    if not steady:
        print(f"  the run ends at {t_end:.3f} s < 4 tau = {4 * tau:.3f} s: not steady yet (make TMAX=...)")
    checklib.print_table(rows, [46, 11, 13, 10, 10, 5])

    if a.plot:
        def rows_of(fields):
            zs, vs = profile(fields, dp, z_lo)
            return zs - z_lo, vs
        checklib.plot_channel_profiles(a.plot, snaps, times, tau, d, U, lambda z, t: series(z, t, d, U, nu), rows_of,
                                       f"Couette, Re = {abs(U) * d / nu:.2g}: SPH (dots) vs series (lines)",
                                       "vx / U", "z / d")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
