# recipes/fig3.mk - Figure 3: the activity sweep at P0 = -0.5.
#
# Panels
#   (a) snapshots coloured by q_J at ab = 0.6 (isotropic solid), 1.6 (soft
#       nematic solid) and 2.4 (plastic nematic solid), last frame
#   (b) q and s (left axis), <v> and k_T1 (right axis) against ab
#
# Parameters: alpha = beta = -sqrt(ab), P0 = -0.5, m = -1, Kp = 0.1,
#   neighbour alignment (area-weighted, see README), dt = 0.02, seed 1,
#   all runs from one relaxed tissue.
#   SCALE=paper: N = 1000, t_end = 4e4, ab = 0, 0.2, ..., 3.0 (16 runs),
#                frames every 100, series every 10; steady-state window
#                t in [2e4, 4e4].
#   SCALE=quick: N = 100, t_end = 1000, ab = 0, 0.6, ..., 3.0 (6 runs),
#                frames every 20; window t in [500, 1000].
#   <v>: tau = 100 (paper) / 20 (quick), 10 origins t0 in the window.
#   Error bars: standard errors from block averages over the window.
#
# The paper's claims checked (Sec. III A)
#   - q ~ 0 for ab < 1; q and s rise past ab = 1;
#   - 1 < ab < 2: <v> and k_T1 ~ 0 in the steady state (soft nematic solid);
#   - ab >~ 2: <v> and k_T1 clearly positive (plastic nematic solid).
#
# Time: SCALE=paper about 150 s per run on one core (2e6 steps at ~75 us),
#   40 min for the sweep on one core, 20 min with make -j2; SCALE=quick ~1 min.

include recipes/runs.mk

# FIGURES += fig3 (registered once its data and plot targets exist)

ifeq ($(SCALE),paper)
  FIG3_N := 1000
  FIG3_TEND := 40000
  FIG3_FRAME := 100
  FIG3_SERIES := 10
  FIG3_AB := 0 0.2 0.4 0.6 0.8 1 1.2 1.4 1.6 1.8 2 2.2 2.4 2.6 2.8 3
else
  FIG3_N := 100
  FIG3_TEND := 1000
  FIG3_FRAME := 20
  FIG3_SERIES := 10
  FIG3_AB := 0 0.6 1.2 1.8 2.4 3
endif
FIG3_SEED := 1
FIG3_RUNS := $(foreach ab,$(FIG3_AB),$(RUN_DIR)/fig3/ab$(ab)_s$(FIG3_SEED).h5)

.PHONY: fig3-runs
fig3-runs: $(FIG3_RUNS)

$(RUN_DIR)/fig3/ab%_s$(FIG3_SEED).h5: $(VM_FORCE) | $(RUN_DIR)/relaxed_N$(FIG3_N)_s$(FIG3_SEED).h5 $(VMSIM)
	@mkdir -p $(@D)
	$(VMSIM) init=$(RUN_DIR)/relaxed_N$(FIG3_N)_s$(FIG3_SEED).h5 \
	    alpha=$(call vm_sqrt_neg,$*) beta=$(call vm_sqrt_neg,$*) P0=-0.5 m=-1 \
	    t_end=$(FIG3_TEND) frame_every=$(FIG3_FRAME) series_every=$(FIG3_SERIES) out=$@ quiet=1
