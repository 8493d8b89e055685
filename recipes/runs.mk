# recipes/runs.mk - simulation runs shared by the figure recipes.
#
# Every run is its own file target, named by its parameters, so `make -j2`
# runs a sweep two at a time and an interrupted sweep resumes where it
# stopped (vmsim writes OUT.tmp and renames it when complete).
#
#   $(RUN_DIR)/relaxed_N<N>_s<seed>.h5   the relaxed initial tissue (t = 0)
#
# Runs depend on the simulator order-only: rebuilding bin/vmsim does not
# throw away hours of paper-scale runs; FORCE=1 (or deleting the file)
# re-runs them.

include recipes/common.mk

ifndef VM_RUNS_MK
VM_RUNS_MK := 1

VMSIM = $(BIN)/vmsim

# $(call vm_sqrt_neg,AB): -sqrt(AB), the alpha = beta of activity AB
vm_sqrt_neg = $(shell awk 'BEGIN { printf "%.17g", -sqrt($(1)) }')

$(RUN_DIR)/relaxed_N%.h5: $(VM_FORCE) | $(VMSIM)
	@mkdir -p $(@D)
	$(VMSIM) N=$(word 1,$(subst _s, ,$*)) seed=$(word 2,$(subst _s, ,$*)) t_end=0 out=$@ quiet=1

.PRECIOUS: $(RUN_DIR)/relaxed_N%.h5

endif
