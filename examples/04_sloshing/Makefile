# Sloshing tank, water, lateral impact (SPHERIC Test 10), 2D: 4 deg roll, T = 1.63 s, 93 mm fill.
#   make                      gencase -> solve -> check (4 impacts, 8 s simulated: 2-4 min on this CPU)
#   make BOUNDARY=dbc         override the wall model (dbc | mdbc | mdbc-noslip | mdbc-freeslip)
#   make DP=0.0093            particle spacing: use 0.093 m / n (n particles over the fill)
#   make DEVICE=gpu           run on the GPU (default: cpu)
#   make TMAX=5 IMPACTS=2     a shorter run that checks the first two impacts only
#   make vtk                  also write VTK files of the snapshots (partvtk; many files at small TOUT)
#   make check                compare with the experiment (runs everything it needs)
#   make clean
# Default dp (Sloshing_Def.xml) = 0.011625 m = 0.093 m / 8 (8 particles over the fill). Snapshots every 2.5 ms: the
# check smooths the sensor over 4 d / c0 = 21 ms and needs 4+ samples per window.
# The sensor rolls with the tank, so the check probes it itself (scripts/checks/check_sloshing.py) instead
# of `gauges`, whose points are fixed in space.
CASE     ?= Sloshing
TMAX     ?= 8
TOUT     ?= 0.0025
THREADS  ?= 1
IMPACTS  ?= 4

include ../pipeline.mk

.PHONY: vtk
post: solve

vtk:
	$(BIN)/partvtk $(RUNDIR) --out $(WORK)/vtk --quiet

check: post
	$(PY) $(ROOT)/scripts/checks/check_sloshing.py $(RUNDIR) --impacts $(IMPACTS) --plot $(WORK)/sensor1.png
