# 2D wave flume: first-order piston wavemaker and a 1:5 beach (d = 0.1 m, T = 0.6 s, H = 0.012 m).
#   make                      gencase -> solve -> partvtk, gauges -> check (2.5-6 min on this CPU, 1 thread)
#   make BOUNDARY=dbc         override the wall model (dbc | mdbc | mdbc-noslip | mdbc-freeslip)
#   make DP=0.005             particle spacing (a divisor of 0.1 m, see the case XML; default: its
#                             definition dp)
#   make DEVICE=gpu           run on the GPU (default: cpu)
#   make TMAX=3.5             simulated time (s); the far gauge's window ends at 3.5 s
#   make check                compare with first-order theory (runs everything it needs)
#   make clean
# Default dp (WaveTank_Def.xml) = 0.00625 m: 16 particles per depth, 77 per wave length, 1.9 per
# wave height.
# The reference's "10+ particles per H": make DP=0.001 DEVICE=gpu (about 170 000 particles).
CASE     ?= WaveTank
TMAX     ?= 3.5
TOUT     ?= 0.02
THREADS  ?= 1

# Level gauges at 2 d and 2 d + L/2 from the paddle; z range over the water.
LEVELS := --level 0.2,0,0.02,0.18 --level 0.442,0,0.02,0.18
TOE    := 1.2

include ../pipeline.mk

post: solve
	$(BIN)/partvtk $(RUNDIR) --out $(WORK)/vtk --quiet
	$(BIN)/gauges $(RUNDIR) $(LEVELS) --mass-limit 0.5 --out $(WORK)/gauges --plot --quiet

check: post
	$(PY) $(ROOT)/scripts/checks/check_wave_tank.py $(RUNDIR) $(WORK)/gauges --toe $(TOE) --plot $(WORK)/waves.png
