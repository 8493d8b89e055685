# recipes/slurm.mk - SLURM: `make GOALS RUNNER=slurm` and `make check-slurm`.
#
#   make fig3 RUNNER=slurm [SCALE=quick] [SBATCH_OPTS='--time=2:00:00 -p long']
#       submits the runs fig3 needs as a SLURM job array (one task per run,
#       each making its one target) and `make fig3` as a job after the array
#       (recipes/slurm.sh says how; VM_SLURM_WAIT=1 waits for it).  With
#       RUNNER=slurm the Makefile reads only this file, so nothing of GOALS
#       is made by this make itself.  Command-line variables are passed on
#       (values without spaces).
#   make check-slurm
#       the real test (tests/slurm.sh): a one-node cluster on this machine
#       (munged, slurmctld, slurmd on localhost, configuration of its own),
#       a quick-scale sweep through RUNNER=slurm, its TSV compared with
#       `make -j2`'s; stops the daemons it started, even on failure.
#   make print-run-dir    the RUN_DIR in effect (used by recipes/slurm.sh)

ifeq ($(RUNNER) $(origin RUNNER),slurm command line)

VM_SLURM_GOALS := $(MAKECMDGOALS)
ifeq ($(VM_SLURM_GOALS),)
  $(error RUNNER=slurm: name the goals, e.g. make fig3 RUNNER=slurm)
endif
.PHONY: $(VM_SLURM_GOALS)
$(firstword $(VM_SLURM_GOALS)):
	@VM_SLURM_WAIT=$(VM_SLURM_WAIT) sh recipes/slurm.sh $(VM_SLURM_GOALS) -- \
	    $(filter-out RUNNER=%,$(-*-command-variables-*-))
$(wordlist 2,1000,$(VM_SLURM_GOALS)): $(firstword $(VM_SLURM_GOALS)) ; @:

else

include recipes/common.mk

.PHONY: check-slurm print-run-dir
check-slurm: $(PROGS)
	@SAN=$(SAN) bash tests/slurm.sh
print-run-dir:
	@echo '$(RUN_DIR)'

endif
