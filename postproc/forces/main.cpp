// forces: force and moment of the fluid on boundary particles of chosen mk.
#include <cstdio>

#include "postproc/forces/forces.h"
#include "postproc/lib/tool_main.h"

int main(int argc, char** argv) {
  sph::ForcesOptions o;
  CLI::App app{
      "forces: force and moment of the fluid on the boundary particles of the given mk over all snapshots of OUTDIR:\n"
      "the sum over those particles of the SPH pair forces of their fluid neighbours (pressure and viscous parts\n"
      "apart, viscosity as in the case; with the new mDBC the wall's velocity in the viscous term is the solver's\n"
      "tangential ghost velocity). 2D cases give forces per metre of span. Writes forces.csv (and one CSV per\n"
      "mk when several are given) to --out. See docs/POSTPROC.md.",
      "forces"};
  app.add_option("OUTDIR", o.outdir, "the solver's output folder (case.xml and Part_NNNN.bin)")->required();
  app.add_option("--mk", o.mks, "global mk of a boundary block (case.xml mktable); repeat (or comma-separate) for a body made of several")
      ->required()
      ->allow_extra_args(false)
      ->delimiter(',');
  app.add_option("--point", o.centre, "moment centre x,y,z (m, default 0,0,0)");
  app.add_option("--uref", o.uref, "reference velocity U (m/s) for Cd = 2 F_drag/(rho0 U^2 L [S]) and Cl");
  app.add_option("--lref", o.lref, "reference length L (m), e.g. the cylinder diameter");
  app.add_option("--span", o.span, "span S (m) of a 3D body for the coefficients (2D: per metre, not needed)");
  app.add_option("--drag-axis", o.drag_axis, "axis of the drag force")->capture_default_str();
  app.add_option("--lift-axis", o.lift_axis, "axis of the lift force")->capture_default_str();
  app.add_flag("--strouhal", o.strouhal,
               "dominant frequency of the lift (plain DFT over the output times) -> strouhal.csv; St = f L/U with --uref/--lref");
  app.add_option("--strouhal-from", o.strouhal_from, "ignore the lift before this time (s) for --strouhal (the start-up transient)");
  app.add_option("--out", o.out, "output folder (default OUTDIR/forces)");
  app.add_flag("--plot", o.plot, "also write forces.png (scripts/lib/plot_series.py, matplotlib)");
  sph::add_snapshot_range_options(app, o);
  return sph::run_tool("forces", app, argc, argv, [&] {
    auto r = sph::run_forces(o);
    if (r.have_strouhal) {
      std::printf("lift dominant frequency: %.6g Hz (bin width %.3g Hz, %zu samples)", r.lift_frequency.frequency,
                  r.lift_frequency.resolution, r.lift_frequency.samples);
      if (r.have_coefficients) std::printf(", Strouhal number %.6g", r.strouhal_number);
      std::printf("\n");
    }
    std::fprintf(stderr, "forces: %zu snapshots; wrote", r.series.time.size());
    for (const auto& f : r.files) std::fprintf(stderr, " %s", f.c_str());
    std::fprintf(stderr, "\n");
  });
}
