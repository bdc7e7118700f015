#!/usr/bin/env python3
"""Cylinder check (examples/05_cylinder): drag of a cylinder in a channel, the Schaefer & Turek
(1996) benchmark 2D-1 geometry (H = 0.41 m, D = 0.1 m, Re = Umean D / nu = 20), made periodic in x
and driven by a body force; reference: examples/05_cylinder/reference_schaefer_turek1996.md
(Cd = 5.57-5.59, Cl = 0.0104-0.0110).

  * Umean: the channel's flow rate over H, Umean = sum_j (m_j/rho_j) vx_j / (L H) over the fluid
    (in a periodic 2D channel the flow rate is the same through every section), the benchmark's
    Umean = 2/3 Umax of its inflow parabola;
  * Cd = 2 Fx / (rho0 Umean^2 D), Cl = 2 Fz / (rho0 Umean^2 D), Fx, Fz per metre from `forces`;
    Re = Umean D / nu; all averaged over the second half of the run (the window: the cylinder's
    wake has formed, about 5 D/Umean, and the wake of its upstream image, which travels 1.85 m at
    about 0.3 m/s on the axis, has not yet reached it, about 6 s);
  * steady: the mean Cd over the window's two halves within 3 % (single outputs scatter by
    +-20 % at D/dp = 8-10: particle noise, the averaged value is the result);
  * Re within 5 % of 20 (the body force only keeps the flow rate near the benchmark's, see the case);
  * the inflow: the profile of vx 0.5 m upstream of the axis against the parabola of the same flow
    rate, RMS / Umax over the window, at most 5 %: the benchmark's inflow is that parabola, so past
    5 % the comparison is not like with like. (The benchmark imposes it 0.2 m upstream, where the
    free periodic flow already feels the cylinder, 5-7 % off the parabola at D/dp = 8: a
    difference between the two problems that this check cannot remove);
  * Cd within the tolerance (default 5 %: the reference's "typical SPH results with good no-slip
    walls: Cd within 2-5 %") of 5.58;
The new mDBC's wall shear: with SlipMode 2 (3) the solver's viscous term uses the tangential part
t_b of the mirrored ghost velocity 2U - u_g (u_g) (docs/DESIGN.md section 5.7), and `forces`
(postproc/lib/wall_force.cpp) does the same since 2026-12-13 (before, it used the wall's own
velocity, 0, and counted the viscous drag about 2x too small). This check still computes that
part itself, as information (a cross-check of forces), sum over fluid-wall pairs of
m_i m_b 4 nu F(r) r^2 / ((rho_i + rho_b)(r^2 + eta^2)) t_b, with u_g the Shepard mean of the
fluid velocity at the ghost node x_b + 2 n_b (Wendland kernel, the case's h), from each snapshot.
Tested on the plates at t = 0 (the initial parabola): forces' sum plus this part against the
exact wall shear 2 mu (4 Umax / H) L (examples/05_cylinder/README.md).
Prints a table; exits 1 outside tolerance.

usage: check_cylinder.py RUNDIR FORCESDIR [--plot cd.png]"""
import argparse
import glob
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import checklib  # noqa: E402
import sphpart  # noqa: E402

CD_REF, CD_BAND = 5.58, "5.57-5.59"
CL_BAND = "0.0104-0.0110"
RE_REF = 20.0


def wendland2d(r, h):
    """W and F (grad W = F r_vec) of the 2D Wendland C2 kernel (docs/DESIGN.md section 3.2)."""
    q = r / h
    ad = 7.0 / (4.0 * math.pi * h * h)
    inside = q < 2
    t = np.where(inside, 1 - 0.5 * q, 0.0)
    return ad * t ** 4 * (2 * q + 1), -5 * ad * t ** 3 / (h * h)


def mdbc_viscous_missing(f, sel_b, cst, nu, no_slip, period):
    """The viscous force on the wall particles sel_b that `forces` leaves out for the new mDBC
    (the t_b part of v_i - t_b), (Fx, Fz) per metre."""
    h, eta2 = float(cst.get("h")), float(cst.get("eta2"))
    mf, mb = float(cst.get("mass_fluid")), float(cst.get("mass_bound"))
    on = sel_b & (np.linalg.norm(f["normal"], axis=1) > 0)
    if "boundmode" in f:
        on &= f["boundmode"] != 6  # kBoundModeOff (dry: mass 0), solver/physics/boundmode.h
    if not on.any():
        return 0.0, 0.0
    # only the fluid near these walls (their ghosts lie within 2 |n| of them), for speed
    reach = 2 * float(np.linalg.norm(f["normal"][on], axis=1).max()) + 2 * h
    lo, hi = f["pos"][on].min(axis=0) - reach, f["pos"][on].max(axis=0) + reach
    fl = f["type"] == 2
    if lo[0] > 0 and hi[0] < period:  # the box does not cross the period ends (x from 0 here)
        fl &= (f["pos"][:, 0] >= lo[0]) & (f["pos"][:, 0] <= hi[0]) & (f["pos"][:, 2] >= lo[2]) & (f["pos"][:, 2] <= hi[2])
    xf, zf = f["pos"][fl, 0], f["pos"][fl, 2]
    vf, rf = f["vel"][fl].astype(float), f["rho"][fl].astype(float)
    fx = fz = 0.0
    for b in np.where(on)[0]:
        xb, zb = f["pos"][b, 0], f["pos"][b, 2]
        n = f["normal"][b].astype(float)
        nh = n / np.linalg.norm(n)
        xg, zg = xb + 2 * n[0], zb + 2 * n[2]
        dx = (xf - xg + 0.5 * period) % period - 0.5 * period
        w, _ = wendland2d(np.hypot(dx, zf - zg), h)
        s = np.sum(mf / rf * w)
        if s <= 0:
            continue
        ug = (mf / rf * w) @ vf / s
        ub = -ug if no_slip else ug
        tb = ub - np.dot(ub, nh) * nh
        dx = (xf - xb + 0.5 * period) % period - 0.5 * period
        dz = zf - zb
        r2 = dx * dx + dz * dz
        _, F = wendland2d(np.sqrt(r2), h)
        lam = mb * 4 * nu * F * r2 / ((rf + float(f["rho"][b])) * (r2 + eta2))
        k = float(np.sum(mf * lam))
        fx += k * tb[0]
        fz += k * tb[2]
    return fx, fz


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("rundir")
    ap.add_argument("forcesdir")
    ap.add_argument("--diameter", type=float, default=0.1, help="cylinder diameter, the interface's (m)")
    ap.add_argument("--height", type=float, default=0.41, help="channel height between the interfaces (m)")
    ap.add_argument("--centre", default="0.2,0.2", help="x,z of the cylinder axis (m)")
    ap.add_argument("--mk", type=int, default=11, help="global mk of the cylinder")
    ap.add_argument("--cd-tol", type=float, default=0.05)
    ap.add_argument("--re-tol", type=float, default=0.05)
    ap.add_argument("--steady-tol", type=float, default=0.03)
    ap.add_argument("--inflow-tol", type=float, default=0.05)
    ap.add_argument("--plot")
    a = ap.parse_args()
    xc, zc = (float(v) for v in a.centre.split(","))
    D, H = a.diameter, a.height

    root, c, par = checklib.read_case(a.rundir)
    dp, rho0 = float(c.get("dp")), float(c.get("rho0"))
    nu = float(par["Visco"])
    dom = root.find("parameters").find("simulationdomain")
    L = float(dom.find("posmax").get("x")) - float(dom.find("posmin").get("x"))

    new_mdbc = par["Boundary"] == "2" and par.get("SlipMode") in ("2", "3")
    no_slip = par.get("SlipMode") == "2"
    parts = sorted(glob.glob(os.path.join(a.rundir, "Part_*.bin")), key=lambda q: int(q.rsplit("_", 1)[1][:-4]))
    tu, um, corr, profs = [], [], [], []
    for q in parts:
        info, f = sphpart.read(q)
        if new_mdbc:
            corr.append(mdbc_viscous_missing(f, f["mk"] == a.mk, c, nu, no_slip, L))

        fl = f["type"] == 2
        mass = f["mass"][fl] if "mass" in f else rho0 * dp * dp
        vol = mass / f["rho"][fl]
        tu.append(info["time"])
        um.append(float(np.sum(vol * f["vel"][fl, 0]) / (L * H)))
        x, z, vx = f["pos"][fl, 0], f["pos"][fl, 2], f["vel"][fl, 0]
        sel = np.abs(x - (xc - 0.5) % L) < 0.5 * dp + 1e-9
        profs.append((z[sel], vx[sel]))
    tu, um = np.array(tu), np.array(um)

    fh, fv = checklib.read_csv(os.path.join(a.forcesdir, "forces.csv"))
    col = {n.split("[")[0]: i for i, n in enumerate(fh)}
    tf, fx, fz = fv[:, 0], fv[:, col["Fx"]].copy(), fv[:, col["Fz"]].copy()
    if new_mdbc:
        corr = np.array(corr)  # forces includes this part itself now; kept as a cross-check
    uf = np.interp(tf, tu, um)
    with np.errstate(divide="ignore", invalid="ignore"):
        cd_t = 2 * fx / (rho0 * uf * uf * D)
        cl_t = 2 * fz / (rho0 * uf * uf * D)
    t_end = tf[-1]
    t0 = 0.5 * t_end
    win = tf >= t0
    U = float(np.mean(uf[win]))
    Cd, Cl = float(np.mean(cd_t[win])), float(np.mean(cl_t[win]))
    Re = U * D / nu
    first, second = win & (tf < 0.75 * t_end), tf >= 0.75 * t_end
    spread = float(abs(np.mean(cd_t[second]) - np.mean(cd_t[first])) / abs(Cd)) if Cd else math.inf
    cd_sd = float(np.std(cd_t[win]))
    rms_in = []
    for tk, uk, (zp, vp) in zip(tu, um, profs):
        if tk >= t0 and zp.size > 2:
            rms_in.append(np.sqrt(np.mean((vp - 6 * uk * zp * (H - zp) / (H * H)) ** 2)) / (1.5 * uk))
    rms_in = float(np.mean(rms_in)) if rms_in else math.nan
    prof = profs[-1] if profs else None

    rows, ok = [], True

    def add(q, ref, res, err, tol, passed):
        nonlocal ok
        ok &= bool(passed)
        rows.append((q, ref, res, err, tol, bool(passed)))

    add(f"steady: Cd of the halves of {t0:.1f}-{t_end:.1f} s differ by", f"<= {100 * a.steady_tol:g}%", f"{100 * spread:.2f}%", "",
        f"{100 * a.steady_tol:g}%", spread <= a.steady_tol)
    add("inflow 0.5 m upstream vs parabola, RMS/Umax", "0", f"{100 * rms_in:.1f}%", "", f"{100 * a.inflow_tol:g}%",
        rms_in <= a.inflow_tol)
    re_err = (Re - RE_REF) / RE_REF
    add("Re = Umean D / nu", f"{RE_REF:g}", f"{Re:.2f}", f"{100 * re_err:+.1f}%", f"{100 * a.re_tol:g}%", abs(re_err) <= a.re_tol)
    cd_err = (Cd - CD_REF) / CD_REF
    add("Cd (Schaefer & Turek 2D-1)", f"{CD_REF} ({CD_BAND})", f"{Cd:.3f}", f"{100 * cd_err:+.1f}%", f"{100 * a.cd_tol:g}%",
        abs(cd_err) <= a.cd_tol)
    add("Cd sd of single outputs in the window (info)", "", f"{cd_sd:.2f}", "", "", True)
    add("Cl (info)", CL_BAND, f"{Cl:.4f}", "", "", True)
    add("Umean (info)", "0.2 m/s", f"{U:.4f} m/s", "", "", True)
    if new_mdbc:
        add("new mDBC t_b part of the viscous force, this check's estimate (info; in forces' Fx)", "",
            f"{np.mean(corr[:, 0]) / max(np.mean(fx[win]), 1e-30) * 100:.0f}% of Fx", "", "", True)
    excl = sphpart.read(parts[-1])[0]["excluded"]
    add("excluded particles", "0", str(excl), "", "0", excl == 0)

    print(f"cylinder (Schaefer-Turek 2D-1, periodic): D = {D:g} m, H = {H:g} m, period {L:g} m, nu = {nu:g} m^2/s, "
          f"dp = {dp:.5g} m (D/dp = {D / dp:.1f}), t = 0-{t_end:.2f} s (averages over {t0:.2f}-{t_end:.2f} s), "
          f"Boundary={par['Boundary']} SlipMode={par['SlipMode']}")
    checklib.print_table(rows, [52, 18, 12, 8, 9, 5])

    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 3, figsize=(11, 3), dpi=90)
        ax[0].plot(tu, um, lw=1)
        ax[0].axhline(0.2, color="k", ls="--", lw=0.8)
        ax[0].set_xlabel("t (s)")
        ax[0].set_ylabel("Umean (m/s)")
        ax[1].plot(tf, cd_t, lw=1, label="SPH")
        ax[1].axhspan(CD_REF * (1 - a.cd_tol), CD_REF * (1 + a.cd_tol), color="0.85", label=f"ref. +-{100 * a.cd_tol:g}%")
        ax[1].axhline(CD_REF, color="k", ls="--", lw=0.8)
        ax[1].set_ylim(0, 2 * CD_REF)
        ax[1].set_xlabel("t (s)")
        ax[1].set_ylabel("Cd")
        ax[1].legend(fontsize=7)
        if prof is not None and prof[0].size > 2:
            o = np.argsort(prof[0])
            ax[2].plot(prof[1][o], prof[0][o], ".", ms=3, label="SPH, 0.5 m upstream")
            zz = np.linspace(0, H, 100)
            ax[2].plot(6 * U * zz * (H - zz) / (H * H), zz, "k--", lw=0.8, label="parabola, same flow rate")
            ax[2].set_xlabel("vx (m/s)")
            ax[2].set_ylabel("z (m)")
            ax[2].legend(fontsize=7)
        fig.suptitle(f"cylinder, Schaefer-Turek 2D-1 in a periodic channel, D/dp = {D / dp:.1f}, "
                     f"Boundary={par['Boundary']} SlipMode={par['SlipMode']}", fontsize=9)
        fig.tight_layout()
        fig.savefig(a.plot)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
