#!/usr/bin/env python3
"""The table of scripts/bench_scaling from its scaling.csv: for each strong-scaling size and for the
weak scaling, ms a step, the speed-up and the parallel efficiency against the one-rank run (strong:
T1 / (N TN) of the same case; weak: T1 / TN, T1 the one-rank run of one rank's share), and the
exchange's share of the step (solve's "exchange time" line, over every step run, warm-up included)."""
import csv
import sys


def number(row, key):
    try:
        return float(row[key])
    except (KeyError, ValueError):
        return None


def main(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        print(f"{path}: no runs")
        return 1
    out = []
    for kind in ("strong", "weak"):
        runs = [r for r in rows if r["kind"] == kind]
        if not runs:
            continue
        if kind == "strong":
            groups = {}
            for r in runs:
                groups.setdefault(r["target"], []).append(r)
        else:
            groups = {"weak": runs}
        for name, group in groups.items():
            base = next((r for r in group if r["ranks"] == "1" and number(r, "ms_per_step")), None)
            t1 = number(base, "ms_per_step") if base else None
            title = (f"strong scaling, about {float(name):.3g} particles" if kind == "strong"
                     else "weak scaling, about {:.3g} particles a rank".format(float(group[0]["target"]) / int(group[0]["ranks"])))
            out.append(f"{title} ({group[0]['dp'] if kind == 'strong' else 'dp per row'})")
            out.append(f"{'ranks':>5} {'particles':>11} {'dp':>9} {'ms/step':>9} {'speed-up':>8} {'efficiency':>10} "
                       f"{'exch ms':>8} {'halo ms':>8} {'share':>6}  status")
            for r in sorted(group, key=lambda r: int(r["ranks"])):
                n = int(r["ranks"])
                tn = number(r, "ms_per_step")
                status = "ok" if r["rc"] == "0" and tn else f"failed (rc {r['rc']})"
                speed = eff = "-"
                if t1 and tn:
                    if kind == "strong":
                        speed, eff = f"{t1 / tn:.2f}", f"{100 * t1 / (n * tn):.1f} %"
                    else:
                        speed, eff = f"{n * t1 / tn:.2f}", f"{100 * t1 / tn:.1f} %"
                ex = number(r, "exchange_s")
                all_steps = number(r, "all_steps")
                halo = [number(r, k) for k in ("refresh_s", "id_map_s")]
                ex_ms = halo_ms = share = "-"
                if ex is not None and None not in halo and all_steps:
                    per_step = [1e3 * ex / all_steps, 1e3 * sum(halo) / all_steps]
                    ex_ms, halo_ms = f"{per_step[0]:.3f}", f"{per_step[1]:.3f}"
                    if tn:
                        share = f"{100 * sum(per_step) / tn:.0f} %"
                out.append(f"{n:>5} {r['particles']:>11} {r['dp']:>9} {tn if tn else '-':>9} {speed:>8} {eff:>10} "
                           f"{ex_ms:>8} {halo_ms:>8} {share:>6}  {status}")
            out.append("")
    out.append("exch ms: the steps' exchanges a step (migration and halo lists); halo ms: the halo refreshes and the "
               "id map's rebuilds a step (MPI waits included); both means over the ranks and over every step run; "
               "share: of the timed step")
    print("\n".join(out))
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print("usage: scaling_report.py SCALING_CSV", file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
