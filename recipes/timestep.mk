# recipes/timestep.mk - is the paper's time step dt = 0.02 converged?
#
# The question (report, section "Time step"): the Fig. 3 protocol run at
# smaller steps from the same relaxed tissue.  Three sweeps, on the template
# of recipes/sweep.mk, and two figures:
#
#   fig3c   Fig. 3 again at dt = 0.01 (the converged step, see dtconv), seed 1
#           for every ab, seeds 2 and 3 as well for ab = 1.8 .. 2.6 where one
#           seed is noisy; plotted over the dt = 0.02 data of recipes/fig3.mk
#           and of sweep fig3s (seeds 2, 3 at dt = 0.02).  `make fig3c`.
#   dtconv  the convergence study proper (`make dtconv`): ab = 1.2, 1.6, 2.0,
#           2.4, 3.0 at dt = 0.02 (the fig3 runs), 0.01 (the fig3c runs) and
#           0.005 (runs of its own); the mechanism check at dt = 0.02 with the
#           T1 threshold and new-edge length raised above the unstable band
#           (0.03 and 0.045); the neighbourhood weighting (align_weight=equal)
#           at dt = 0.01 for ab = 1.6, 2.4, 3.0.  Panels: k_T1(t) and <v>(t),
#           q, s, k_T1 and <v> against ab for each dt, the T2 counts, the
#           edge-length histograms at dt = 0.02 and 0.01, and the critical
#           edge length of the Euler step (bin/vmstability) against dt.
#
# Protocol (every run): the Fig. 3 protocol of recipes/fig3.mk: N = 1000,
#   P0 = -0.5, m = -1, alpha = beta = -sqrt(ab), T2 at t2_area = 1e-3
#   (VM_MODEL), from the relaxed tissue of its seed (relaxed at dt = 0.02,
#   the same tissue for every dt), t_end = 4e4, frames every 100, series
#   every 10; steady-state window [2e4, 4e4]; <v> with tau = 100.
#   SCALE=quick: N = 100, t_end = 1000, frames every 20, window [500, 1000],
#   tau = 20, ab = 1.6 and 3.0 only, one seed.
#
# Cost at SCALE=paper, one core (make bench (a): about 40-50 us per step at
#   N = 1000 on a quiet machine): a dt = 0.02 run 2e6 steps, ~1.5 min; 0.01:
#   4e6 steps, ~3 min; 0.005: 8e6 steps, ~6 min.  fig3c: 16 + 10 runs at
#   dt = 0.01 (~80 min); fig3s: 10 runs at 0.02 (~15 min); dtconv: 5 at
#   0.005, 5 at 0.02, 3 at 0.01 (~50 min).  `make -j2 timestep-runs` makes
#   them in order of importance (the dtconv points first).

include recipes/sweep.mk

ifeq ($(SCALE),paper)
  TS_N := 1000
  TS_TEND := 40000
  TS_FRAME := 100
  TS_FROM := 20000
  TS_TAU := 100
  TS_AB := 1.2 1.6 2 2.4 3
  TS_FIG3C_AB := 0 0.2 0.4 0.6 0.8 1 1.2 1.4 1.6 1.8 2 2.2 2.4 2.6 2.8 3
  TS_SEEDS_AB := 1.8 2 2.2 2.4 2.6
  TS_SEEDS := 2 3
  TS_EQUAL_AB := 1.6 2.4 3
else
  TS_N := 100
  TS_TEND := 1000
  TS_FRAME := 20
  TS_FROM := 500
  TS_TAU := 20
  TS_AB := 1.6 3
  TS_FIG3C_AB := 0.6 1.6 2.4 3
  TS_SEEDS_AB :=
  TS_SEEDS :=
  TS_EQUAL_AB := 3
endif
TS_SERIES := 10
# the Fig. 3 protocol, dt and the seed aside
TS_FIXED := N=$(TS_N) init=relaxed P0=-0.5 m=-1 $(VM_MODEL) t_end=$(TS_TEND) \
    frame_every=$(TS_FRAME) series_every=$(TS_SERIES)
TS_SUMMARY := from=$(TS_FROM) tau=$(TS_TAU)
# the raised T1 lengths of the mechanism check (above l_c = T dt / nu ~ 0.018)
TS_T1_RAISED := t1_threshold=0.03,t1_new_len=0.045
TS_T1_PAPER := t1_threshold=0.01,t1_new_len=0.015

# ---- sweep fig3c: Fig. 3 at dt = 0.01
fig3c_GRID := $(foreach ab,$(TS_FIG3C_AB),ab=$(ab),seed=1) \
    $(foreach ab,$(TS_SEEDS_AB),$(foreach s,$(TS_SEEDS),ab=$(ab),seed=$(s)))
fig3c_NAME := ab seed
fig3c_FIXED := $(TS_FIXED) dt=0.01
fig3c_SUMMARY := $(TS_SUMMARY)
fig3c_TITLE := Fig. 3 at dt = 0.01: activity sweep at P0 = -0.5 (alpha = beta = -sqrt(ab)); N = $(TS_N); window [$(TS_FROM), $(TS_TEND)]
$(call vm_sweep,fig3c)

# ---- sweep fig3s: the extra seeds at the paper's dt = 0.02
ifneq ($(TS_SEEDS_AB),)
fig3s_GRID := $(foreach ab,$(TS_SEEDS_AB),$(foreach s,$(TS_SEEDS),ab=$(ab),seed=$(s)))
fig3s_NAME := ab seed
fig3s_FIXED := $(TS_FIXED) dt=0.02
fig3s_SUMMARY := $(TS_SUMMARY)
fig3s_TITLE := Fig. 3 seeds 2 and 3 at dt = 0.02, ab = 1.8 .. 2.6; N = $(TS_N); window [$(TS_FROM), $(TS_TEND)]
$(call vm_sweep,fig3s)
endif

# ---- sweep dtconv: dt = 0.005, the mechanism check, the weighting
dtconv_GRID := \
    $(foreach ab,$(TS_AB),ab=$(ab),dt=0.005,$(TS_T1_PAPER),align_weight=area) \
    $(foreach ab,$(TS_AB),ab=$(ab),dt=0.02,$(TS_T1_RAISED),align_weight=area) \
    $(foreach ab,$(TS_EQUAL_AB),ab=$(ab),dt=0.01,$(TS_T1_PAPER),align_weight=equal)
dtconv_NAME := ab dt t1_threshold align_weight
dtconv_FIXED := $(TS_FIXED) seed=1
dtconv_SUMMARY := $(TS_SUMMARY)
dtconv_TITLE := time-step study: dt = 0.005, raised T1 lengths at dt = 0.02, equal weights at dt = 0.01; N = $(TS_N); window [$(TS_FROM), $(TS_TEND)]
$(call vm_sweep,dtconv)

# runs in the order of importance, for `make -j2 -k timestep-runs`: the
# dtconv points at dt = 0.01 and 0.02 first (they are Fig. 3 runs), then
# the mechanism check, dt = 0.005, the rest of Fig. 3 at both steps, the
# weighting, the seeds
ts_pick = $(filter $(foreach ab,$(2),%/ab$(ab)_s1.h5),$($(1)_RUNS))
.PHONY: timestep-runs
timestep-runs: $(call ts_pick,fig3,$(TS_AB)) $(call ts_pick,fig3c,$(TS_AB)) \
    $(filter %t1_threshold0.03_align_weightarea.h5,$(dtconv_RUNS)) \
    $(filter %dt0.005_t1_threshold0.01_align_weightarea.h5,$(dtconv_RUNS)) \
    $(fig3_RUNS) $(fig3c_RUNS) $(dtconv_RUNS) $(fig3s_RUNS)
