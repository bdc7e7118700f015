# Still water in a 2D tank with a 45-degree bump (the mDBC talk's still-water case, docs/DESIGN.md section 9.1).
#   make                      gencase -> solve -> partvtk, gauges -> check
#   make BOUNDARY=dbc         override the wall model (dbc | mdbc | mdbc-noslip | mdbc-freeslip)
#   make DP=0.01              particle spacing (default: the case XML's definition dp, 0.02 m)
#   make DEVICE=gpu           run on the GPU (default: cpu)
#   make TMAX=2               simulated time (s)
#   make check                compare with hydrostatics (runs everything it needs)
#   make clean
CASE     ?= StillWater
TMAX     ?= 2.0
TOUT     ?= 0.05

include ../pipeline.mk

# Gauges in the open water between the left wall and the bump, 0.1..0.9 of the 0.6 m depth,
# and a level line there.
GAUGE_LINE := 0.4,0,0.06,0.4,0,0.54,9
LEVEL_LINE := 0.4,0

post: solve
	$(BIN)/partvtk $(RUNDIR) --out $(WORK)/vtk --quiet
	$(BIN)/gauges $(RUNDIR) --line $(GAUGE_LINE) --level $(LEVEL_LINE) --mass-limit 0.5 --out $(WORK)/gauges --plot --quiet

check: post
	$(PY) $(ROOT)/scripts/checks/check_still_water.py $(RUNDIR) $(WORK)/gauges
