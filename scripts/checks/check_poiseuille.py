#!/usr/bin/env python3
"""Poiseuille check (examples/03_poiseuille): the SPH velocity profile against the series solution
of Morris, Fox & Zhu (1997) (examples/03_poiseuille/reference_morris1997.md).

  * transient: the centre-line velocity at t = 0.1, 0.25, 0.5 and 1 decay times tau = L^2/(pi^2 nu)
    (at the snapshot nearest to each; the series is evaluated at that snapshot's own time),
    relative to the series value there; tolerance 3 %;
  * steady state: the L2 error of the whole profile at the last snapshot (at least 4 tau)
    against the series at that time, ||v - v_ref|| / ||v_ref||; tolerance 2 %;
  * where the walls act (information): the zeros of the least-squares parabola through the last
    profile, as offsets from the interfaces in dp (+ into the fluid, - into the wall).

The plates' interfaces are taken from the particles (dp/2 in front of the innermost wall rows), F
from the case's gravity x and nu from Visco. The profile is the mean vx of each lattice row of
fluid particles. Prints a table; exits 1 outside tolerance.

usage: check_poiseuille.py RUNDIR [--plot out.png] [--steady-tol 0.02] [--centre-tol 0.03]"""
import argparse
import glob
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import checklib  # noqa: E402
import sphpart  # noqa: E402


def series(z, t, L, nu, F, terms=200):
    """Morris et al. (1997) eq. for plates at z = 0 and z = L, fluid at rest at t = 0."""
    z = np.asarray(z, dtype=float)
    v = F / (2 * nu) * z * (L - z)
    for n in range(terms):
        k = 2 * n + 1
        v -= 4 * F * L * L / (nu * math.pi ** 3 * k ** 3) * np.sin(math.pi * z * k / L) * \
            math.exp(-(k * math.pi) ** 2 * nu * t / (L * L))
    return v


def case_values(rundir):
    _, c, par = checklib.read_case(rundir)
    return dict(dp=float(c.get("dp")), F=float(c.find("gravity").get("x")), nu=float(par["Visco"]),
                boundary=par["Boundary"], slip=par["SlipMode"])


def profile(fields, dp):
    """(z of each fluid row, mean vx of the row)."""
    fluid = fields["type"] == 2
    z = fields["pos"][fluid, 2]
    vx = fields["vel"][fluid, 0]
    rows = np.floor((z - z.min()) / dp + 0.5).astype(np.int64)
    keys = np.unique(rows)
    zs = np.array([z[rows == k].mean() for k in keys])
    vs = np.array([vx[rows == k].mean() for k in keys])
    return zs, vs


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("rundir")
    ap.add_argument("--plot", help="write the profiles to this PNG")
    ap.add_argument("--steady-tol", type=float, default=0.02)
    ap.add_argument("--centre-tol", type=float, default=0.03)
    a = ap.parse_args()

    cs = case_values(a.rundir)
    dp, F, nu = cs["dp"], cs["F"], cs["nu"]
    parts = sorted(glob.glob(os.path.join(a.rundir, "Part_*.bin")), key=lambda p: int(p.rsplit("_", 1)[1][:-4]))
    snaps = [sphpart.read(p) for p in parts]
    info0, f0 = snaps[0]
    bound = f0["type"] != 2
    fz = f0["pos"][f0["type"] == 2, 2]
    bz = f0["pos"][bound, 2]
    z_lo = bz[bz < fz.min()].max() + 0.5 * dp   # interface of the lower plate
    z_hi = bz[bz > fz.max()].min() - 0.5 * dp   # interface of the upper plate
    L = z_hi - z_lo
    vmax = F * L * L / (8 * nu)
    tau = L * L / (math.pi ** 2 * nu)
    times = np.array([s[0]["time"] for s in snaps])

    rows, ok = [], True
    for frac in (0.1, 0.25, 0.5, 1.0):
        k = int(np.argmin(np.abs(times - frac * tau)))
        t = times[k]
        zs, vs = profile(snaps[k][1], dp)
        vc = float(np.interp(0.5 * L, zs - z_lo, vs))
        ref = float(series(0.5 * L, t, L, nu, F))
        err = abs(vc - ref) / abs(ref)
        passed = err <= a.centre_tol and abs(t - frac * tau) <= 0.1 * frac * tau
        ok &= passed
        rows.append((f"centre v at t={t:.3f} s ({frac:g} tau)", f"{ref:.5g} m/s", f"{vc:.5g} m/s",
                     f"{100 * err:.2f}%", f"{100 * a.centre_tol:.0f}%", passed))

    t_end = times[-1]
    zs, vs = profile(snaps[-1][1], dp)
    vref = series(zs - z_lo, t_end, L, nu, F)
    l2 = float(np.sqrt(np.sum((vs - vref) ** 2) / np.sum(vref ** 2)))
    steady = t_end >= 4 * tau
    passed = l2 <= a.steady_tol and steady
    ok &= passed
    rows.append((f"profile L2 at t={t_end:.3f} s ({t_end / tau:.1f} tau)", "0", f"{l2:.4g}", f"{100 * l2:.2f}%",
                 f"{100 * a.steady_tol:.0f}%", passed))
    vc = float(np.interp(0.5 * L, zs - z_lo, vs))
    rows.append(("centre v at the end / vmax (info)", f"{float(series(0.5 * L, t_end, L, nu, F)) / vmax:.4f}",
                 f"{vc / vmax:.4f}", "", "", True))
    # Where the walls act: the zeros of the least-squares parabola through the final rows. A wall
    # model that holds the fluid off the wall (DBC's gap) or lets it slip moves them off the
    # interfaces; shown as information (a result, not a tolerance).
    c2, c1, c0 = np.polyfit(zs - z_lo, vs, 2)
    disc = c1 * c1 - 4 * c2 * c0
    if c2 < 0 and disc > 0:
        r = sorted(np.roots([c2, c1, c0]).real)
        rows.append(("effective no-slip walls, lower and upper (+: into the fluid; info)", "0, 0 dp",
                     f"{r[0] / dp:+.2f}, {(L - r[1]) / dp:+.2f} dp", "", "", True))
    excl = snaps[-1][0]["excluded"]
    rows.append(("excluded particles", "0", str(excl), str(excl), "0", excl == 0))
    ok &= excl == 0

    print(f"Poiseuille: L = {L:.4f} m ({len(zs)} particles across, dp = {dp:g} m), nu = {nu:g} m^2/s, "
          f"F = {F:g} m/s^2, vmax = {vmax:.4g} m/s, Re = {vmax * L / nu:.3g}, tau = {tau:.4f} s, "
          f"Boundary={cs['boundary']} SlipMode={cs['slip']}")
    if not steady:
        print(f"  the run ends at {t_end:.3f} s < 4 tau = {4 * tau:.3f} s: not steady yet (make TMAX=...)")
    checklib.print_table(rows, [40, 13, 13, 9, 11, 5])

    if a.plot:
        def rows_of(fields):
            zs, vs = profile(fields, dp)
            return zs - z_lo, vs
        checklib.plot_channel_profiles(a.plot, snaps, times, tau, L, vmax, lambda z, t: series(z, t, L, nu, F), rows_of,
                                       f"Poiseuille, Re = {vmax * L / nu:.2g}: SPH (dots) vs series (lines)",
                                       "vx / vmax", "z / L")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
