// gauges: pressure, velocity and density at points, water levels on vertical lines.
#include <cstdio>

#include "postproc/gauges/gauges.h"
#include "postproc/lib/tool_main.h"

int main(int argc, char** argv) {
  sph::GaugesOptions o;
  CLI::App app{
      "gauges: SPH interpolation (the case's kernel, Shepard-normalised, fluid particles only) of gauge pressure\n"
      "(Tait EOS, Pa), velocity and density at points over all snapshots of OUTDIR, and water levels along vertical\n"
      "lines. A point whose kernel sum is below --dry-threshold is dry: an empty cell and wet_Pi = 0, never a 0.\n"
      "Writes press.csv, vel.csv, rho.csv (points) and level.csv (lines) to --out. See docs/POSTPROC.md.",
      "gauges"};
  app.add_option("OUTDIR", o.outdir, "the solver's output folder (case.xml and Part_NNNN.bin)")->required();
  app.add_option("--points", o.points_file, "file of gauge points, one 'x,y,z' (or 'x y z') per line, '#' comments");
  app.add_option("--point", o.points, "a gauge point x,y,z (m); repeat for more")->allow_extra_args(false);
  app.add_option("--line", o.lines, "n gauge points (2 to 100000) evenly on a segment: x0,y0,z0,x1,y1,z1,n (ends included)")->allow_extra_args(false);
  app.add_option("--level", o.levels,
                 "a vertical line x,y[,zmin,zmax] (m) for the water level (default z range: the case's domain); repeat for more")
      ->allow_extra_args(false);
  app.add_option("--dry-threshold", o.dry_threshold, "kernel sum sum_j V_j W below which a point is dry")->capture_default_str();
  app.add_option("--mass-limit", o.mass_limit,
                 "water-level threshold as a fraction of a particle mass (default 0.5 in 3D, 0.4 in 2D)");
  app.add_option("--level-step", o.level_step, "sampling step along level lines (m, default dp/4)");
  app.add_option("--out", o.out, "output folder (default OUTDIR/gauges)");
  app.add_flag("--plot", o.plot, "also write press.png, vel.png, rho.png, level.png (scripts/lib/plot_series.py, matplotlib)");
  sph::add_snapshot_range_options(app, o);
  return sph::run_tool("gauges", app, argc, argv, [&] {
    auto r = sph::run_gauges(o);
    std::fprintf(stderr, "gauges: %zu points, %zu level lines; wrote", r.points.size(), r.levels.size());
    for (const auto& f : r.files) std::fprintf(stderr, " %s", f.c_str());
    std::fprintf(stderr, "\n");
  });
}
