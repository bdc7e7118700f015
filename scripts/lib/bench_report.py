#!/usr/bin/env python3
"""The table, CSV and floors of scripts/bench, from its per-run "name value" files.

Per step (Symplectic: two half-steps) the solver runs 2 neighbour lists, 2 interactions,
(new mDBC) 2 boundary corrections, a predictor and a corrector. The pass times come from the
backend's timings() (CUDA events around each pass, summed over warm-up + timed steps, so per
step = total / all steps); "rest" = wall time per step over the same steps - those (host work,
the dt sync, the run log, launch gaps).

Floors (docs/PERFORMANCE.md explains the counts):
  pairs      counted by make_dambreak_case (host cell list, the 27-cell stencil of 2h cells)
  flops      read off solver/physics/pair_terms.h and mdbc.h, FMA = 2 flops:
             fluid-fluid pair 90 FP32, fluid-boundary pair 60 FP32, boundary (DBC continuity)
             pair 30 FP32, mDBC ghost pair 80 FP32 (FP32 sums about rho0 since v4; 20 FP32 + 60 FP64
             before); every candidate of the walk
             8 FP32 (r_ij and |r_ij|^2 from the cell-relative float4 positions, v1 on)
  bytes      each array a pass must touch read or written once (see BYTES below)
Uses only the standard library (a GPU machine may have a bare python3).
"""
import argparse
import csv
import math
import glob
import os
import sys

FLOP_FLUID_FLUID = 90
FLOP_FLUID_BOUND = 60
FLOP_BOUND = 30
FLOP_GHOST_SP = 80  # the ghost sums in FP32 about rho0 (v4); they were 20 FP32 + 60 FP64
FLOP_GHOST_DP = 0
SP_FLOP_CANDIDATE = 8

# Bytes per particle and pass, each array read or written once (solver/cuda/*.cu as of issue 7):
#   neighbour list: keys (read x 16 + excl 1, write x 16 + key 4), identity values 4, radix sort
#     of key+index (read+write 16 once), the order copied out (8), gather of the permuted arrays
#     (read+write each once + the index 4) and the copy back of those under 16 bytes:
#     DBC arrays id 4, mk 2, type 1, excl 1, x 16, v+rho 16, x^n 16, (v,rho)^n 16 = 72 B (8 B
#     copied back); new mDBC + normal 12, boundmode 1, tangential velocity 12 = 97 B (33 B back),
#     + the cells' fluid flags (read type 1 + x 16)
#   interaction: read x 16, v+rho 16 (+ mDBC boundmode 1, tangential velocity 12),
#     write ace+drho 16
#   mDBC correction (boundary particles): read x 16, normal 12, v+rho 16, type 1, mk 2; write
#     rho 16 (v+rho), tangential velocity 12, boundmode 1; plus type 1 of every particle
#   predictor: read x, v+rho, ace+drho, type, excl (50); write x^n, (v,rho)^n, x, v+rho, excl (65)
#   corrector: read excl, (v,rho)^n, rho, ace+drho, type, x^n, x (82); write x, v+rho, excl (33)
def wall_model(model):
    """The wall model of a case name: dbc, mdbc, dbc_floating (the obstacle floating) -> dbc."""
    return model.split("_")[0]


def bytes_per_particle_step(model, boundary_fraction):
    model = wall_model(model)
    permuted, back, flags = (72, 8, 0) if model == "dbc" else (97, 33, 17)
    neighbours = 37 + 4 + 16 + 8 + 2 * permuted + 2 * back + 4 + flags
    interaction = 48 if model == "dbc" else 61
    mdbc = 0 if model == "dbc" else 1 + 76 * boundary_fraction
    return 2 * neighbours + 2 * interaction + 2 * mdbc + 115 + 115


def read_kv(path):
    d = {}
    if not os.path.exists(path):
        return d
    with open(path) as f:
        for line in f:
            parts = line.split(None, 1)
            if len(parts) == 2:
                d[parts[0]] = parts[1].strip()
    return d


def num(d, k, default=None):
    try:
        return float(d[k])
    except (KeyError, ValueError):
        return default


def work_per_step(model, s):
    """Pairs, candidates, FP32 and FP64 flops of one step (two interactions)."""
    model = wall_model(model)
    ff = s["stat_fluid_fluid_pairs"]
    fb = s["stat_fluid_pairs"] - ff
    if model == "dbc":
        bound = s["stat_bound_pairs"]
        bound_cand = s["stat_bound_candidates"]
        ghost = ghost_cand = 0
    else:  # new mDBC: boundary particles with a normal skip the continuity walk
        bound = s["stat_bound_pairs_no_normal"]
        bound_cand = s["stat_bound_candidates_no_normal"]
        ghost = s["stat_ghost_pairs"]
        ghost_cand = s["stat_ghost_candidates"]
    pairs = 2 * (ff + fb + bound + ghost)
    cand = 2 * (s["stat_fluid_candidates"] + bound_cand + ghost_cand)
    sp = 2 * (FLOP_FLUID_FLUID * ff + FLOP_FLUID_BOUND * fb + FLOP_BOUND * bound + FLOP_GHOST_SP * ghost) + \
        SP_FLOP_CANDIDATE * cand
    dp = 2 * FLOP_GHOST_DP * ghost
    return pairs, cand, sp, dp


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--results", required=True, help="folder of per-run files (scripts/bench)")
    ap.add_argument("--ceilings", default="", help="bench_ceilings output")
    ap.add_argument("--csv", required=True)
    ap.add_argument("--floors", required=True)
    a = ap.parse_args()

    ceil = read_kv(a.ceilings) if a.ceilings else {}
    bw = num(ceil, "copy_bytes_per_s")
    fp32 = num(ceil, "fp32_flops_per_s")
    fp64 = num(ceil, "fp64_flops_per_s")

    rows = []
    for path in sorted(glob.glob(os.path.join(a.results, "*.txt"))):
        d = read_kv(path)
        s = {k: float(v) for k, v in d.items() if k.startswith("stat_")}
        n = int(num(d, "particles", 0))
        model = d.get("model", "?")
        coefh = float(d.get("coefh", "1.0"))
        r = {"model": model, "dp": d.get("dp", ""), "coefh": coefh, "h_over_dp": coefh * math.sqrt(3.0), "particles": n}
        if "skipped" in d:
            r["status"] = "skipped (time budget)"
            rows.append(r)
            continue
        warm = int(num(d, "warmup", 0))
        steps = int(num(d, "steps", 0))
        timed = num(d, "timed_wall_s")
        rc = int(num(d, "solve_rc", -1))
        r["steps"] = steps
        r["status"] = "ok" if rc == 0 and timed else "failed (rc=%d)" % rc
        if "stat_fluid_pairs" in s:
            pairs, cand, sp, dpf = work_per_step(model, s)
            r["mean_neighbours_fluid"] = s["stat_fluid_pairs"] / max(s["stat_fluid"], 1)
            r["pairs_per_step"] = pairs
            r["candidates_per_step"] = cand
            r["fp32_flop_per_step"] = sp
            r["fp64_flop_per_step"] = dpf
            bfrac = s.get("stat_boundary", 0) / max(n, 1)
            r["bytes_per_particle_step"] = bytes_per_particle_step(model, bfrac)
        r["mem_backend_B_per_particle"] = num(d, "mem_backend_per_particle")
        r["mem_getinfo_B_per_particle"] = num(d, "mem_getinfo_per_particle")
        peak, idle = num(d, "smi_peak_mib"), num(d, "smi_idle_mib")
        r["smi_used_MiB"] = peak - idle if peak is not None and idle is not None else None
        if timed and steps:
            ms = 1e3 * timed / steps
            r["ms_per_step"] = ms
            r["particle_steps_per_s"] = n * steps / timed
            if "pairs_per_step" in r:
                r["pairs_per_s"] = r["pairs_per_step"] * steps / timed
            allsteps = warm + steps
            split = 0.0
            for key, name in (("neighbours", "pass_neighbours_s"), ("interaction", "pass_interaction_s"),
                              ("mdbc", "pass_mdbc_s"), ("integration", "pass_integration_s")):
                v = num(d, name)
                r["ms_" + key] = 1e3 * v / allsteps if v is not None else None
                split += r["ms_" + key] or 0.0
            # The pass times cover warm-up + timed steps: set them against the same steps' wall time.
            allwall = num(d, "all_wall_s")
            r["ms_rest"] = (1e3 * allwall / allsteps if allwall else ms) - split
            s1, mid = num(d, "step1_wall_s"), num(d, "mid_step_wall_s")
            r["ms_step1"] = 1e3 * s1 if s1 is not None else None
            r["ms_mid_step"] = 1e3 * mid if mid is not None else None
            r["dt_last"] = num(d, "dt_last")
        for k in ("lists_rebuilds", "lists_steps", "lists_mean_entries", "lists_max_entries", "lists_mb"):
            r[k] = num(d, k)  # solve's neighbour-list line (none: the lists were not used)
        # Floors of this run's work on this card.
        if bw and "bytes_per_particle_step" in r:
            r["floor_memory_ms"] = 1e3 * r["bytes_per_particle_step"] * n / bw
        if fp32 and fp64 and "fp32_flop_per_step" in r:
            r["floor_fp32_ms"] = 1e3 * r["fp32_flop_per_step"] / fp32
            r["floor_fp64_ms"] = 1e3 * r["fp64_flop_per_step"] / fp64
        fl = [r.get(k) for k in ("floor_memory_ms", "floor_fp32_ms", "floor_fp64_ms") if r.get(k)]
        if fl:
            r["floor_ms"] = max(fl)
            if r.get("ms_per_step"):
                r["gap"] = r["ms_per_step"] / r["floor_ms"]
        rows.append(r)
    order = {"dbc": 0, "mdbc": 1}
    rows.sort(key=lambda r: (r["particles"], order.get(r["model"], 2)))

    cols = ["model", "dp", "coefh", "h_over_dp", "particles", "steps", "status", "ms_per_step", "particle_steps_per_s", "pairs_per_s",
            "mean_neighbours_fluid", "pairs_per_step", "candidates_per_step", "mem_backend_B_per_particle",
            "mem_getinfo_B_per_particle", "smi_used_MiB", "ms_neighbours", "ms_interaction", "ms_mdbc",
            "ms_integration", "ms_rest", "ms_step1", "ms_mid_step", "dt_last", "fp32_flop_per_step",
            "fp64_flop_per_step", "bytes_per_particle_step", "floor_memory_ms", "floor_fp32_ms", "floor_fp64_ms",
            "floor_ms", "gap", "lists_rebuilds", "lists_steps", "lists_mean_entries", "lists_max_entries", "lists_mb"]
    with open(a.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if r.get(k) is None else r.get(k)) for k in cols})

    def g(r, k, fmt):
        v = r.get(k)
        return "-" if v is None else fmt % v

    hs = sorted({"%.2f" % r["h_over_dp"] for r in rows})
    print("GPU benchmark on %s: SPHERIC Test 2 dam break, h = %s dp, Wendland, Symplectic (ms per full step)"
          % (ceil.get("device", "?"), " / ".join(hs)))
    hdr = "%-5s %10s %5s %8s %9s %9s %5s %6s %6s %7s %7s %6s %6s %6s  %s" % (
        "model", "particles", "steps", "ms/step", "p-steps/s", "pairs/s", "nbrs", "B/p", "B/p*", "neighb",
        "interact", "mdbc", "integr", "rest", "status")
    print(hdr)
    for r in rows:
        print("%-5s %10d %5s %8s %9s %9s %5s %6s %6s %7s %7s %6s %6s %6s  %s" % (
            r["model"], r["particles"], r.get("steps", "-"), g(r, "ms_per_step", "%.2f"),
            g(r, "particle_steps_per_s", "%.3g"), g(r, "pairs_per_s", "%.3g"), g(r, "mean_neighbours_fluid", "%.0f"),
            g(r, "mem_backend_B_per_particle", "%.0f"), g(r, "mem_getinfo_B_per_particle", "%.0f"),
            g(r, "ms_neighbours", "%.2f"), g(r, "ms_interaction", "%.2f"), g(r, "ms_mdbc", "%.2f"),
            g(r, "ms_integration", "%.2f"), g(r, "ms_rest", "%.2f"), r["status"]))
    print("B/p: backend's device_bytes() per particle; B/p*: cudaMemGetInfo difference around setup+upload+1 pass")
    by = {(r["particles"], r["model"]): r for r in rows}
    for (n, model), r in sorted(by.items()):
        if model == "mdbc" and (n, "dbc") in by and r.get("ms_per_step") and by[(n, "dbc")].get("ms_per_step"):
            print("new mDBC / DBC step time at %d particles: %.2f" % (n, r["ms_per_step"] / by[(n, "dbc")]["ms_per_step"]))
    for (n, model), r in sorted(by.items()):  # make_dambreak_case --floating: the obstacle a floating body
        fixed = by.get((n, wall_model(model)))
        if model.endswith("_floating") and fixed and r.get("ms_per_step") and fixed.get("ms_per_step"):
            print("%s: floating / fixed obstacle step time at %d particles: %.3f (target <= 1.1, issue 25)" % (
                wall_model(model), n, r["ms_per_step"] / fixed["ms_per_step"]))

    with open(a.floors, "w") as f:
        f.write("ceilings: copy %s B/s, fp32 %s flop/s, fp64 %s flop/s (bench_ceilings)\n" % (
            ceil.get("copy_bytes_per_s", "?"), ceil.get("fp32_flops_per_s", "?"), ceil.get("fp64_flops_per_s", "?")))
        f.write("%-5s %10s %12s %12s %10s %10s %8s %9s %9s %9s %9s %6s\n" % (
            "model", "particles", "pairs/step", "cand/step", "fp32 GF", "fp64 GF", "B/p-step", "mem ms", "fp32 ms",
            "fp64 ms", "meas ms", "gap"))
        for r in rows:
            if "pairs_per_step" not in r:
                continue
            f.write("%-5s %10d %12.4g %12.4g %10.4g %10.4g %8.0f %9s %9s %9s %9s %6s\n" % (
                r["model"], r["particles"], r["pairs_per_step"], r["candidates_per_step"],
                r["fp32_flop_per_step"] / 1e9, r["fp64_flop_per_step"] / 1e9, r["bytes_per_particle_step"],
                g(r, "floor_memory_ms", "%.2f"), g(r, "floor_fp32_ms", "%.2f"), g(r, "floor_fp64_ms", "%.2f"),
                g(r, "ms_per_step", "%.2f"), g(r, "gap", "%.1f")))
    with open(a.floors) as f:
        print(f.read(), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
