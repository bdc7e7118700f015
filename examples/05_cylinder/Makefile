# Flow past a circular cylinder (2D): the Schaefer & Turek (1996) benchmark 2D-1 geometry (Re = 20),
# periodic in x, driven by a body force, started from the benchmark's inflow parabola.
#   make                      gencase -> solve -> forces -> check
#   make BOUNDARY=dbc         override the wall model (dbc | mdbc | mdbc-noslip | mdbc-freeslip)
#   make DP=0.01              particle spacing: use dp = 0.41/(2n+1) (default: the case XML's definition
#                             dp, 0.41/33; 0.41/41 = 0.01, 0.41/81, 0.41/121, 0.41/161): rows dp/2 from
#                             both plates, whole rows per period
#   make DEVICE=gpu           run on the GPU (default: cpu)
#   make TMAX=5               simulated time (s); the check averages over its second half
#   make SHIFTING=3           particle shifting (0 none, 1 ignore boundaries, 2 ignore fixed, 3 full),
#                             SHIFTTFS=1.5 its free-surface threshold (default 0: no free surface here),
#                             SHIFTCORR=0 without the density correction (the case's ShiftCorrection = 1)
#   make TIC=0                tensile instability control off (TensileControl, Sun et al. 2017; the case has 1)
#   make vtk                  also write VTK files of the snapshots (ParaView)
#   make check                compare Cd with the benchmark (runs everything it needs)
#   make clean
CASE     ?= Cylinder
TMAX     ?= 5
TOUT     ?= 0.05
THREADS  ?= 1

# global mk of the cylinder: mkbound 1 + 10 (fluidcount 9 + 1)
CYL_MK  := 11

# SHIFTING/SHIFTTFS/SHIFTCORR, TIC: gencase reads a copy of the definition (DEF) with those parameters set.
SHIFTING ?=
SHIFTTFS ?= 0
SHIFTCORR ?= 1
TIC ?=
DEF_EDITS :=
ifneq ($(SHIFTING),)
DEF_EDITS += -e 's|key="Shifting" value="[0-9]*"|key="Shifting" value="$(SHIFTING)"|' \
             -e 's|key="ShiftTFS" value="[0-9.]*"|key="ShiftTFS" value="$(SHIFTTFS)"|' \
             -e 's|key="ShiftCorrection" value="[0-9]*"|key="ShiftCorrection" value="$(SHIFTCORR)"|'
endif
ifneq ($(TIC),)
DEF_EDITS += -e 's|key="TensileControl" value="[0-9]*"|key="TensileControl" value="$(TIC)"|'
endif
ifneq ($(strip $(DEF_EDITS)),)
GENCASE_DEF = $(WORK)/$(CASE)_Def.xml
endif

include ../pipeline.mk

ifneq ($(strip $(DEF_EDITS)),)
.PHONY: edited_def
gencase: edited_def
edited_def:
	mkdir -p $(WORK)
	sed $(DEF_EDITS) $(DEF) > $(GENCASE_DEF)
endif

vtk: solve
	$(BIN)/partvtk $(RUNDIR) --out $(WORK)/vtk --quiet

post: solve
	$(BIN)/forces $(RUNDIR) --mk $(CYL_MK) --point 0.2,0,0.2 --out $(WORK)/forces --quiet

check: post
	$(PY) $(ROOT)/scripts/checks/check_cylinder.py $(RUNDIR) $(WORK)/forces --plot $(WORK)/cd.png
