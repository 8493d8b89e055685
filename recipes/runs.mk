# recipes/runs.mk - simulation runs shared by the figure recipes.
#
# Every run is its own file target, named by its parameters, so `make -j2`
# runs a sweep two at a time and an interrupted sweep resumes where it
# stopped (vmsim writes OUT.tmp and renames it when complete).
#
#   $(RUN_DIR)/relaxed_N<N>_s<seed>.h5   the relaxed initial tissue (t = 0),
#                                        relaxed at vmsim's default P0 = -0.5
#   $(RUN_DIR)/relaxedP0<P0>_N<N>_s<seed>.h5   the same random tissue relaxed
#                                        at target shape index P0 (Q = 0)
#
# Runs depend on the simulator order-only: rebuilding bin/vmsim does not
# throw away hours of paper-scale runs; FORCE=1 (or deleting the file)
# re-runs them.

include recipes/common.mk

ifndef VM_RUNS_MK
VM_RUNS_MK := 1

VMSIM = $(BIN)/vmsim

# Model options every simulated figure shares, beyond the paper's numbers:
# T2 extrusion of three-sided cells whose area falls below 1e-3 (README,
# "cell collapse"); without it cells collapse and runs fail in the plastic
# regime (alpha beta >~ 2.2 at N = 1000).
VM_MODEL := t2_area=0.001

# $(call vm_run_recording_failure,OUT,COMMAND): run a vmsim COMMAND whose
# out= is OUT; when it fails numerically (exit 3) keep its message in
# OUT.failed and go on, so that a sweep finishes and the figure can show the
# failed point as such (a partial trajectory vmsim may leave at OUT is moved
# to OUT-without-.h5.failed.h5, so that OUT never looks finished).  Any other
# failure stops make with vmsim's status: an interrupted run (killed, or its
# time limit) is simply made again, and vmsim resumes it where it can.
# Under RUNNER=list (recipes/slurm.sh) the run is only listed in $(VM_RUN_LIST).
vm_run_recording_failure = $(if $(filter list,$(RUNNER)),echo '$(1)' >> '$(VM_RUN_LIST)'; exit 99;) \
    rm -f $(1).failed; $(2) 2>$(1).log; rc=$$?; \
    if [ $$rc -eq 3 ]; then mv $(1).log $(1).failed; echo "run failed: $$(cat $(1).failed)" >&2; \
      if [ -f $(1) ]; then mv $(1) $(basename $(1)).failed$(suffix $(1)); fi; \
    elif [ $$rc -ne 0 ]; then cat $(1).log >&2; rm -f $(1).log; exit $$rc; else rm -f $(1).log; fi
# $(call vm_run_or_record_failure,COMMAND): the same with OUT = $@
vm_run_or_record_failure = $(call vm_run_recording_failure,$@,$(1))

# $(call vm_sqrt_neg,AB): -sqrt(AB), the alpha = beta of activity AB
vm_sqrt_neg = $(shell awk 'BEGIN { printf "%.17g", -sqrt($(1)) }')

$(RUN_DIR)/relaxed_N%.h5: $(VM_FORCE) | $(VMSIM)
	@mkdir -p $(@D)
	$(VMSIM) N=$(word 1,$(subst _s, ,$*)) seed=$(word 2,$(subst _s, ,$*)) t_end=0 out=$@ quiet=1

# the same Voronoi tissue (seed), relaxed at another P0: a run at that P0
# starts from its own mechanical equilibrium, not from the P0 = -0.5 one.
# Near and above P0 ~ 3.8 the tissue is (nearly) floppy and the force
# decays slowly (P0 = 4, N = 100: max force 6e-6 at t = 2e4, 1e-6 before
# t = 1e5): relax_tmax is 1e5 here; a tissue that relaxes before 2e4 (every
# P0 < 3.8 tried) is the same as with the default.
VM_RELAX_TMAX_P0 := 100000
# Tissues that do not reach the default relax_ftol (1e-6) by t = 1e5 are
# relaxed to VM_RELAX_FTOL_LOOSE instead, a list kept by hand (P0, N, seed),
# each found by a failed relaxation, so that every other tissue keeps the
# command it was made with.  P0 = 3.875, N = 1000, seed 1 (Fig. 6's cut):
# the Euler relaxation is at max force 3.3e-4 at t = 1e5, still falling
# slowly (the tissue is just above the rigidity transition, nearly floppy),
# and FIRE had not reached 1e-6 after 15 minutes; Euler passes 1e-3 within
# 3 s of computing (a few hundred time units).  P0 = 3.9, N = 1000, seed 1
# (Fig. 6's grid): max force 1.6e-4 at t = 1e5.  (P0 = 3.7, 3.75, 3.81, 4
# and above reach 1e-6.)  1e-3 is far below the forces of the active runs
# that start from these tissues (alpha = -0.5 at ab = 0.25, -1.37 at
# ab = 1.875), whose steady-state window begins at t = 2e4; the passive
# run (ab = 0) keeps relaxing in its own run.
VM_RELAX_FTOL_LOOSE := 1e-3
VM_RELAX_LOOSE := P03.875_N1000_s1 P03.9_N1000_s1
$(RUN_DIR)/relaxedP0%.h5: $(VM_FORCE) | $(VMSIM)
	@mkdir -p $(@D)
	$(VMSIM) P0=$(word 1,$(subst _N, ,$*)) N=$(word 1,$(subst _s, ,$(word 2,$(subst _N, ,$*)))) \
	    seed=$(word 2,$(subst _s, ,$(word 2,$(subst _N, ,$*)))) relax_tmax=$(VM_RELAX_TMAX_P0) \
	    $(if $(filter P0$*,$(VM_RELAX_LOOSE)),relax_ftol=$(VM_RELAX_FTOL_LOOSE) )t_end=0 out=$@ quiet=1

.PRECIOUS: $(RUN_DIR)/relaxed_N%.h5 $(RUN_DIR)/relaxedP0%.h5

endif
