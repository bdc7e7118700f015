# The pipeline every example shares: gencase -> solve, with the variables users override.
# An example's Makefile sets CASE, TMAX, TOUT (and optionally THREADS, GENCASE_FLAGS) before
# `include ../pipeline.mk`, then defines `post` (after solve) and `check` (after post). An example
# that edits the definition writes the copy to GENCASE_DEF (gencase reads it; default DEF).
#   BOUNDARY=dbc|mdbc|mdbc-noslip|mdbc-freeslip   override the case's wall model
#   DP=...        particle spacing (gencase -dp DP); without it the definition's own
#                 `definition dp`, also with DEF=my_Def.xml. RUN_DP is the run's spacing
#   DEVICE=cpu|gpu   backend (default cpu)
#   TMAX=...      simulated time (s)        TOUT=...         snapshot interval (s)
#   THREADS=N     CPU threads (default: all) WORK=DIR        output folder (default out)
#   TOUT_WINDOW=T0,T1,DT   also a snapshot every DT s from T0 to T1 (solve --tout-window)
#   DEF=FILE      the case definition gencase reads (default CASE_Def.xml)
#   SOLVE_FLAGS=...  more options for solve (e.g. --probe X,Y,Z; an example may set it)
#   PY=...        python for the checks (default: /usr/bin/python3, or python3 on PATH where only
#                 that one imports numpy, as on the GPU machine)
ROOT     := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/..)
BIN      ?= $(ROOT)/build/bin
PY       ?= $(or $(firstword $(foreach p,/usr/bin/python3 python3,$(shell $(p) -c 'import numpy' 2>/dev/null && echo $(p)))),/usr/bin/python3)
BOUNDARY ?=
DEVICE   ?= cpu
THREADS  ?=
WORK     ?= out
GENCASE_FLAGS ?=
TOUT_WINDOW ?=
SOLVE_FLAGS ?=
DEF      ?= $(CASE)_Def.xml
GENCASE_DEF ?= $(DEF)
# For Makefiles that compute with the spacing (06: its probes); read from DEF only when used.
RUN_DP    = $(or $(DP),$(shell sed -n 's/.*<definition[^>]* dp="\([^"]*\)".*/\1/p' $(DEF) 2>/dev/null | head -n 1))

CASEDIR := $(WORK)/case
RUNDIR  := $(WORK)/run

.PHONY: all gencase solve post check clean
all: check

gencase:
	$(BIN)/gencase $(GENCASE_DEF) $(CASEDIR)/$(CASE) $(if $(DP),-dp $(DP)) $(GENCASE_FLAGS)

solve: gencase
	$(BIN)/solve $(CASEDIR)/$(CASE) $(RUNDIR) --device $(DEVICE) --tmax $(TMAX) --tout $(TOUT) \
	  $(if $(and $(THREADS),$(filter cpu,$(DEVICE))),--threads $(THREADS)) $(if $(BOUNDARY),--boundary $(BOUNDARY)) \
	  $(if $(TOUT_WINDOW),--tout-window $(TOUT_WINDOW)) $(SOLVE_FLAGS)

clean:
	rm -rf $(WORK)
