# Transient plane Poiseuille flow, 2D, periodic in x (Morris et al. 1997), Re = 1.
#   make                      gencase -> solve -> partvtk -> check (about 5 s on this CPU)
#   make BOUNDARY=dbc         override the wall model (dbc | mdbc | mdbc-noslip | mdbc-freeslip)
#   make DP=0.02              particle spacing (default: the case XML's definition dp, 0.04 m)
#   make DEVICE=gpu           run on the GPU (default: cpu)
#   make TMAX=5               simulated time (s); the check wants >= 4 decay times (4.05 s)
#   make check                compare with the series solution (runs everything it needs)
#   make clean
# Validation run: make DP=0.02 (51 particles across, 1460 particles; TMAX 5). Below about dp = 0.011
# the solver's viscous time-step bound 0.125 h^2/nu limits dt (see the XML's speedsound).
CASE     ?= Poiseuille
TMAX     ?= 5
TOUT     ?= 0.05
THREADS  ?= 1

include ../pipeline.mk

post: solve
	$(BIN)/partvtk $(RUNDIR) --out $(WORK)/vtk --quiet

check: post
	$(PY) $(ROOT)/scripts/checks/check_poiseuille.py $(RUNDIR) --plot $(WORK)/profiles.png
