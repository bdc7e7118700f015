#!/usr/bin/env python3
"""Wave-tank check (examples/02_wave_tank): waves from a first-order piston against first-order
(Biesel) wavemaker theory and the linear dispersion relation (examples/02_wave_tank/reference_piston_wavemaker.md),
and no isolated ("dancing") fluid particles on the dry beach.

First-order theory of the whole run: the paddle motion the solver applies (x = S/2 r(t) sin(w t +
phase), r the (1 - cos) ramp) is Fourier-transformed, and every frequency is carried to a gauge with
its own Biesel ratio H/S(kd) and wavenumber (omega^2 = g k tanh kd); evanescent modes are left out
(the gauges stand 2 depths or more from the paddle). This gives the time at which the ramped wave
train has built up at each gauge: the window starts when the theory's one-period height stays within
1 % of H, and ends at the first possible reflection from the beach toe ((2 x_toe - x)/cg), cut to
whole periods. In the window:
  * wave height at each gauge: first-harmonic height 2|a1| of a least-squares fit
    a0 + a1 e^{i w t} (the quantity first-order theory predicts, blind to the free second
    harmonic of a first-order paddle) against the case's H; tolerance 5 %;
  * wave length: from the phase difference of the two gauges' first harmonics over their common
    window, L = 2 pi dx / dphase, against the dispersion relation; tolerance 2 %.
The crest-to-trough height is printed for information. Dancing: at every snapshot, fluid particles
over the beach (x > x_toe) above the still water level with no other fluid particle within 2h; the
largest count over the run must be 0.

Tolerances: the reference's "a working flume reproduces H within 5 % and L within 2 %". Prints a
table; exits 1 outside tolerance.

usage: check_wave_tank.py RUNDIR GAUGEDIR [--toe X] [--plot waves.png]"""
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

G = 9.81


def read_levels(path):
    xs = []
    with open(path) as f:
        for line in f:
            m = re.match(r"#\s*L(\d+) at x=(\S+) y=(\S+) from", line.strip())
            if m:
                xs.append(float(m.group(2)))
    _, rows = checklib.read_csv(path)
    return np.array(xs), rows


def wavenumber(w, d):
    """k with w^2 = g k tanh(k d) (w may be an array; w > 0)."""
    w = np.asarray(w, dtype=float)
    k = np.maximum(w * w / G, 1e-12)
    k = np.maximum(k, w / math.sqrt(G * d))  # shallow-water start: converges from above
    for _ in range(60):
        kd = np.minimum(k * d, 20.0)  # deep water beyond: tanh = 1 to double precision
        f = G * k * np.tanh(kd) - w * w
        df = G * np.tanh(kd) + G * kd / np.cosh(kd) ** 2
        k = k - f / df
    return k


def height_over_stroke(kd):
    kd = np.minimum(kd, 20.0)  # H/S = 2 to double precision beyond
    return 2 * (np.cosh(2 * kd) - 1) / (np.sinh(2 * kd) + 2 * kd)


def ramp(tau, tr):
    if tr <= 0:
        return np.where(tau > 0, 1.0, 0.0)
    return np.where(tau <= 0, 0.0, np.where(tau >= tr, 1.0, 0.5 * (1 - np.cos(math.pi * np.clip(tau, 0, tr) / tr))))


def linear_theory(xs, t_out, H, T, d, ramp_time, phase, t_end):
    """Surface elevation (progressive first-order waves) at the gauges xs for the paddle motion
    up to t_end, then ramped down; sampled at times t_out. Returns array [len(xs), len(t_out)]."""
    w0 = 2 * math.pi / T
    S = H / float(height_over_stroke(wavenumber(w0, d) * d))
    dt = T / 64
    t_pad = t_end + max(2 * ramp_time, 2 * T) + 120.0  # zeros after: no wrap-around into [0, t_end]
    n = int(2 ** math.ceil(math.log2(t_pad / dt)))
    t = np.arange(n) * dt
    down = 1 - ramp(t - t_end, max(ramp_time, T))
    x = 0.5 * S * ramp(t, ramp_time) * down * np.sin(w0 * t + phase)
    X = np.fft.rfft(x)
    w = 2 * math.pi * np.fft.rfftfreq(n, dt)
    eta = np.zeros((len(xs), len(t_out)))
    k = np.zeros_like(w)
    k[1:] = wavenumber(w[1:], d)
    m = np.zeros_like(w)
    m[1:] = height_over_stroke(k[1:] * d)
    for i, xg in enumerate(xs):
        E = 1j * m * X * np.exp(-1j * k * xg)  # eta^ = i (H/S)(w) X^ e^{-ikx}, e^{+iwt} convention
        E[0] = 0
        e = np.fft.irfft(E, n)
        eta[i] = np.interp(t_out, t, e)
    return eta


def fit_first_harmonic(t, eta, w):
    """Least squares eta = c + a cos(wt) + b sin(wt); returns (height 2A, phase theta, mean c) with
    eta ~ c + A cos(wt - theta)."""
    M = np.column_stack([np.ones_like(t), np.cos(w * t), np.sin(w * t)])
    c, a, b = np.linalg.lstsq(M, eta, rcond=None)[0]
    return 2 * math.hypot(a, b), math.atan2(b, a), c


def built_up_time(t, eta, w, T, H, tol=0.01):
    """First time t0 such that the one-period first-harmonic height of eta over [s - T, s] is
    within tol of H for every s >= t0 + T (None if never)."""
    dt = t[1] - t[0]
    nper = max(int(round(T / dt)), 4)
    ok_from = None
    for j in range(nper, len(t)):
        sl = slice(j - nper, j + 1)
        Hs = fit_first_harmonic(t[sl], eta[sl], w)[0]
        if abs(Hs - H) <= tol * H:
            if ok_from is None:
                ok_from = t[j - nper]
        else:
            ok_from = None
    return ok_from


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("rundir")
    ap.add_argument("gaugedir")
    ap.add_argument("--toe", type=float, required=True, help="x of the beach toe (m)")
    ap.add_argument("--htol", type=float, default=0.05)
    ap.add_argument("--ltol", type=float, default=0.02)
    ap.add_argument("--plot")
    a = ap.parse_args()

    root, c, par = checklib.read_case(a.rundir)
    dp, h = float(c.get("dp")), float(c.get("h"))
    seg = root.find("motions").find("motion").find("segment")
    d, H, T = float(seg.get("depth")), float(seg.get("wave_height")), float(seg.get("wave_period"))
    ramp_time = float(seg.get("ramp_time"))
    phase = float(seg.get("wave_phase") or 0)
    w = 2 * math.pi / T
    k = float(wavenumber(w, d))
    L = 2 * math.pi / k
    kd = k * d
    cg = 0.5 * (1 + 2 * kd / math.sinh(2 * kd)) * w / k
    HS = float(height_over_stroke(kd))

    xs, lv = read_levels(os.path.join(a.gaugedir, "level.csv"))
    t = lv[:, 0]
    theory = linear_theory(xs, t, H, T, d, ramp_time, phase, t[-1])
    rows, ok = [], True
    windows, fits = [], []
    for i, x in enumerate(xs):
        name = f"H at gauge {i + 1} (x={x:g} m, 1st harmonic"
        t0 = built_up_time(t, theory[i], w, T, H)
        t1 = min((2 * a.toe - x) / cg, t[-1])
        n = math.floor((t1 - t0) / T + 1e-9) if t0 is not None else 0
        if n < 1:
            rows.append((name + ")", f"{H:.4g} m", "window < 1 T", "", f"{100 * a.htol:.0f}%", False))
            ok = False
            windows.append(None)
            fits.append(None)
            continue
        t0 = t1 - n * T
        sel = (t >= t0 - 1e-9) & (t <= t1 + 1e-9) & np.isfinite(lv[:, 1 + i])
        eta = lv[sel, 1 + i] - d
        Hm, th, c0 = fit_first_harmonic(t[sel], eta, w)
        Ht = fit_first_harmonic(t[sel], theory[i][sel], w)[0]
        windows.append((t0, t1))
        fits.append((th, c0))
        err = abs(Hm - H) / H
        passed = err <= a.htol
        ok &= passed
        rows.append((f"{name}, t {t0:.2f}-{t1:.2f} s)", f"{H:.4g} m", f"{Hm:.4g} m", f"{100 * (Hm - H) / H:+.1f}%",
                     f"{100 * a.htol:.0f}%", passed))
        rows.append((f"  crest-trough at gauge {i + 1} (info)", f"{H:.4g} m", f"{eta.max() - eta.min():.4g} m", "", "", True))
        rows.append((f"  linear theory's 1st harmonic in window (info)", f"{H:.4g} m", f"{Ht:.4g} m", "", "", True))
    if len(xs) >= 2 and windows[0] and windows[1]:
        t0 = max(windows[0][0], windows[1][0])
        t1 = min(windows[0][1], windows[1][1])
        n = math.floor((t1 - t0) / T + 1e-9)
        if n >= 1:
            t0 = t1 - n * T
            sel = (t >= t0 - 1e-9) & (t <= t1 + 1e-9) & np.isfinite(lv[:, 1]) & np.isfinite(lv[:, 2])
            _, th0, _ = fit_first_harmonic(t[sel], lv[sel, 1], w)
            _, th1, _ = fit_first_harmonic(t[sel], lv[sel, 2], w)
            dx = xs[1] - xs[0]
            dphi = (th1 - th0) % (2 * math.pi)
            # the branch nearest to the theory (only matters for dx > L)
            dphi += 2 * math.pi * round((k * dx - dphi) / (2 * math.pi))
            Lm = 2 * math.pi * dx / dphi if dphi > 0 else math.inf
            err = abs(Lm - L) / L
            passed = err <= a.ltol
            rows.append((f"L from phase, gauges 1->2, t {t0:.2f}-{t1:.2f} s", f"{L:.4g} m", f"{Lm:.4g} m",
                         f"{100 * (Lm - L) / L:+.1f}%", f"{100 * a.ltol:.0f}%", passed))
        else:
            rows.append(("L from phase, gauges 1->2", f"{L:.4g} m", "common window < 1 T", "", f"{100 * a.ltol:.0f}%", False))
            passed = False
        ok &= passed

    # dancing: isolated fluid particles over the dry beach
    worst, worst_t = 0, 0.0
    parts = sorted(glob.glob(os.path.join(a.rundir, "Part_*.bin")), key=lambda p: int(p.rsplit("_", 1)[1][:-4]))
    for p in parts:
        info, f = sphpart.read(p)
        fl = f["type"] == 2
        pos = f["pos"][fl]
        near = (pos[:, 0] > a.toe - 2 * h) & (pos[:, 2] > d - 2 * h)  # all that can be within 2h of a candidate
        cand = np.where((pos[:, 0] > a.toe) & (pos[:, 2] > d))[0]
        if cand.size == 0:
            continue
        others = pos[near]
        count = 0
        for j in cand:
            r = np.hypot(others[:, 0] - pos[j, 0], others[:, 2] - pos[j, 2])
            if np.count_nonzero(r < 2 * h) <= 1:  # itself only
                count += 1
        if count > worst:
            worst, worst_t = count, info["time"]
    rows.append(("isolated fluid particles on the dry beach (max)", "0", f"{worst}" + (f" at {worst_t:.2f} s" if worst else ""),
                 str(worst), "0", worst == 0))
    ok &= worst == 0
    excl = sphpart.read(parts[-1])[0]["excluded"]
    rows.append(("excluded particles (info)", "0", str(excl), "", "", True))

    U = H * L * L / d ** 3
    print(f"wave tank: d = {d:g} m, T = {T:g} s, H = {H:g} m; theory kd = {kd:.3f}, L = {L:.4f} m, "
          f"H/S = {HS:.4f}, S = {H / HS:.5f} m, cg = {cg:.3f} m/s, H/L = {H / L:.4f}, Ursell H L^2/d^3 = {U:.2f}; "
          f"dp = {dp:g} m ({H / dp:.1f} per H, {d / dp:.0f} per d, {L / dp:.0f} per L), h = {h / dp:g} dp, "
          f"Boundary={par['Boundary']} SlipMode={par['SlipMode']}")
    checklib.print_table(rows, [52, 10, 16, 7, 9, 5])

    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 3.4), dpi=90)
        for i, x in enumerate(xs):
            line, = ax.plot(t, lv[:, 1 + i] - d, lw=1, label=f"SPH, x = {x:g} m")
            ax.plot(t, theory[i] + (fits[i][1] if fits[i] else 0), ":", lw=1, color=line.get_color(),
                    label=f"first-order theory, x = {x:g} m (mean of the fit added)")
            if windows[i]:
                ax.axvspan(*windows[i], color=line.get_color(), alpha=0.1)
        ax.set_xlabel("t (s)")
        ax.set_ylabel("surface elevation (m)")
        ax.set_title(f"piston waves, d = {d:g} m, T = {T:g} s, H = {H:g} m, dp = {dp:g} m; shaded: windows", fontsize=9)
        ax.legend(fontsize=6, loc="lower left")
        fig.tight_layout()
        fig.savefig(a.plot)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
