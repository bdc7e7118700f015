# Start-up plane Couette flow, 2D, periodic in x, the upper plate moving (mvrect), Re = 1.
#   make                      gencase -> solve -> partvtk -> check (a few seconds on this CPU)
#   make BOUNDARY=dbc         override the wall model (dbc | mdbc | mdbc-noslip | mdbc-freeslip)
#   make DP=0.002             particle spacing (default: the case XML's definition dp, 0.004 m;
#                             0.004, 0.002, 0.001 keep the plates' faces on the lattice)
#   make DEVICE=gpu           run on the GPU (default: cpu)
#   make TMAX=5               simulated time (s); the check wants >= 4 decay times (4.05 s)
#   make check                compare with the series solution (runs everything it needs)
#   make clean
CASE     ?= Couette
TMAX     ?= 5
TOUT     ?= 0.05
THREADS  ?= 1

include ../pipeline.mk

post: solve
	$(BIN)/partvtk $(RUNDIR) --out $(WORK)/vtk --quiet

check: post
	$(PY) $(ROOT)/scripts/checks/check_couette.py $(RUNDIR) --plot $(WORK)/profiles.png
