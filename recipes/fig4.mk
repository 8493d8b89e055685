# recipes/fig4.mk - Figure 4: defects and flows in the plastic nematic solid.
#
# Panels (paper/src/fig4.md says what they test)
#   (a) ab = 2.4, N1 cells: coarse-grained nematic field (sticks), +-1/2
#       defects, coarse-grained velocity (arrows) at t = 400 and t = 1.6e4
#   (b) <v>(t) and (c) N_dp(t), ab = 0.8, 1.6, 2.4 (N1), the whole run; (c)
#       shows N_dp by both defect methods (below)
#   (d) N4 cells: nematic fields with defects at ab = 2.1 and 2.4 (last frame)
#   (e) <v>, (f) N_dp (time mean and standard deviation over the window), and
#       (g) C_v(R) against ab = 2.0 .. 3.0 (step 0.1), N4; inset l_v(ab), the
#       first zero crossing of C_v
# Each figure is made twice: $(FIG_DIR)/fig4.pdf at the paper's dt = 0.02 and
# $(FIG_DIR)/fig4_dt0.01.pdf at the converged dt = 0.01 (paper/src/timestep.md:
# these are flow claims).
#
# Protocol: the Fig. 3 protocol (recipes/fig3.mk): alpha = beta = -sqrt(ab),
#   P0 = -0.5, m = -1, T2 at t2_area = 1e-3 (VM_MODEL), seed 1, every run
#   continuing from the relaxed tissue of its N (init=relaxed), t_end = 4e4,
#   frames every 100, series every 10, steady-state window [2e4, 4e4].
#   SCALE=paper: N1 = 1000 (ab = 0.8, 1.6, 2, 2.4; ab = 2 is Fig. S2's),
#                N4 = 4000 (ab = 2.0, 2.1, ..., 3.0), both at dt = 0.02 and 0.01.
#   SCALE=quick: N1 = 100, N4 = 200, ab = 0.8 1.6 2 2.4 and 2 2.1 2.4 3,
#                t_end = 500, frames every 10, window [250, 500], snapshots
#                at t = 100 and 500; grids scaled to the paper's spacing.
# Velocities: the two-step means vmsim saves at every frame
#   (/frames/velocity_2step, docs/FORMAT.md); <v> = <|v_J|> over cells, the
#   per-frame value in (b) and its window mean in (e) (the sweep TSVs also
#   give vmanalyze summary's v over 10 origins).  C_v(R): vmanalyze corr over
#   every frame of the window, bins of 1 up to L/2; l_v its first zero.
# Defects (vmanalyze defects --help): grid 25 x 25 (the paper's, Appendix D;
#   quick: 8 and 11, the paper's spacing L/25 = 1.26 at N = 1000), kernel
#   lw = 0.8, q_th = 0.2.  Two methods, both in every series TSV:
#   paper      the paper's algorithm (candidates q_J < q_th, winding around
#              them); its N_plus and N_minus differ when a core is missed,
#              net_charge = (N_plus - N_minus)/2 says by how much;
#   plaquette  the winding of every grid plaquette: charge-neutral by
#              construction (N_plus = N_minus).
#   N_dp = min(N_plus, N_minus).  The figure's (f) and its summary use the
#   plaquette count (a topological count that cannot miss a core); (c)
#   draws both.  paper/src/fig4.md gives the reason.
#
# Runs: two sweeps on the template of recipes/sweep.mk (one make target per
#   run; `make fig4-runs` makes them in order of importance, N1 first, then
#   N4 at dt = 0.02 (the fields at 2.1 and 2.4 first), then N4 at dt = 0.01):
#   fig4time   N1, ab x dt     $(RUN_DIR)/fig4time/abX_dtY.h5
#   fig4sweep  N4, ab x dt     $(RUN_DIR)/fig4sweep/abX_dtY.h5
# Cost at SCALE=paper (one core; a dt = 0.02 N = 1000 run to 4e4 ~ 3 min,
#   N = 4000 ~ 4.5x per step): fig4time 4 runs x (3 + 6) min = 36 min;
#   fig4sweep 11 x (13.5 + 27) min = 7.4 h; 30 runs, ~8.0 core-hours
#   (`make print-fig4-cost`).  Run two at a time: `make -j2 -k fig4-runs`.
#   Analysis: corr over the window of an N4 run is ~ 6e6 pairs per frame.
#
# Outputs ($(F4_D) = $(DATA_DIR)/fig4; N, ab, dt name every file)
#   sweep_N<N1>.tsv, sweep_N<N4>.tsv       the sweeps' summary rows (template)
#   series_N<N>_ab<ab>_dt<dt>.tsv          per frame: time v and the defect counts by
#                                          both methods with net_charge (recipes/fig4_series.sh)
#   corr_N<N>_ab<ab>_dt<dt>.tsv            C_v(R), C_Q(R) over the window (vmanalyze corr)
#   corrdisp_N<N>_ab<ab>_dt<dt>.tsv        the same with the displacements over the frame
#                                          interval (velocities=frames): the slow flow,
#                                          without the step-scale noise (paper/src/fig4.md)
#   field_N<N>_ab<ab>_dt<dt>_t<T>.tsv      coarse-grained Q and v on the grid (vmanalyze field)
#   defects_N<N>_ab<ab>_dt<dt>_t<T>.tsv    the defects of that frame, both methods
#                                          (vmanalyze defects list=1; column method)
#   activity.tsv                           one row per (N4 run): window means and spreads
#                                          (recipes/fig4_row.sh)
#   summary.tsv                            the numbers the report quotes (recipes/fig4.awk)
#
# Paper scale before the runs exist: `make fig4` draws what exists and marks
# every panel without data "pending"; `make fig4-partial` makes the TSVs of
# the runs made so far (and the sweeps' partial TSVs); `make fig4-data` makes
# everything, running what is missing.
#
# Regression tolerance: none (exact), as Fig. 3.

include recipes/sweep.mk

ifndef VM_FIG4_MK
VM_FIG4_MK := 1

FIGURES += fig4
PAPER_SECTIONS += paper/src/fig4.md
# the numbers the section quotes, once made (make fig4-partial or fig4-data):
# `make paper` never simulates to make them
PAPER_VALUES += $(wildcard $(DATA_DIR)/fig4/summary.tsv)

ifeq ($(SCALE),paper)
  F4_N1 := 1000
  F4_N4 := 4000
  F4_TEND := 40000
  F4_FRAME := 100
  F4_FROM := 20000
  F4_AB1 := 0.8 1.6 2 2.4
  F4_AB4 := 2 2.1 2.2 2.3 2.4 2.5 2.6 2.7 2.8 2.9 3
  F4_NX1 := 25
  F4_NX4 := 25
  F4_SNAP_T := 400 16000
else
  F4_N1 := 100
  F4_N4 := 200
  F4_TEND := 500
  F4_FRAME := 10
  F4_FROM := 250
  F4_AB1 := 0.8 1.6 2 2.4
  F4_AB4 := 2 2.1 2.4 3
  F4_NX1 := 8
  F4_NX4 := 11
  F4_SNAP_T := 100 500
endif
F4_SERIES := 10
F4_DTS := 0.02 0.01
F4_TIME_AB := 0.8 1.6 2.4
F4_SNAP_AB := 2.4
F4_FIELD_AB := 2.1 2.4
F4_SEED := 1
F4_D := $(DATA_DIR)/fig4

# ---- the sweeps (recipes/sweep.mk); dt is the slower axis, so dt = 0.02 runs first
F4_FIXED = seed=$(F4_SEED) init=relaxed P0=-0.5 m=-1 $(VM_MODEL) t_end=$(F4_TEND) \
    frame_every=$(F4_FRAME) series_every=$(F4_SERIES)
F4_SUMMARY := from=$(F4_FROM) cv=1
F4_COLUMNS := q q_se s s_se v v_se tau n_t0 Cv N_T1 k_T1 k_T1_se cells_end N_T2 from to N
fig4time_AXES := dt=$(call vm_join,$(F4_DTS)) ab=$(call vm_join,$(F4_AB1))
fig4time_NAME := ab dt
fig4time_FIXED := N=$(F4_N1) $(F4_FIXED)
fig4time_SUMMARY := $(F4_SUMMARY)
fig4time_COLUMNS := $(F4_COLUMNS)
fig4time_TITLE := Fig. 4(a-c), S2: N = $(F4_N1), seed $(F4_SEED), dt as the dt column; window [$(F4_FROM), $(F4_TEND)]
fig4time_TSV := $(F4_D)/sweep_N$(F4_N1).tsv
$(call vm_sweep,fig4time)
fig4sweep_AXES := dt=$(call vm_join,$(F4_DTS)) ab=$(call vm_join,$(F4_AB4))
fig4sweep_NAME := ab dt
fig4sweep_FIXED := N=$(F4_N4) $(F4_FIXED)
fig4sweep_SUMMARY := $(F4_SUMMARY)
fig4sweep_COLUMNS := $(F4_COLUMNS)
fig4sweep_TITLE := Fig. 4(d-g): N = $(F4_N4), seed $(F4_SEED), dt as the dt column; window [$(F4_FROM), $(F4_TEND)]
fig4sweep_TSV := $(F4_D)/sweep_N$(F4_N4).tsv
$(call vm_sweep,fig4sweep)

# the run of sweep S at ab, dt; what stands for it (RUN.failed when it failed)
f4_run = $(RUN_DIR)/$(1)/ab$(2)_dt$(3).h5
f4_made = $(call vm_sw_made,$(call f4_run,$(1),$(2),$(3)))

# runs in order of importance, for `make -j2 -k fig4-runs` (and figS2-runs)
.PHONY: fig4-runs
fig4-runs: $(fig4time_MADE) \
    $(foreach ab,$(F4_FIELD_AB),$(call f4_made,fig4sweep,$(ab),0.02)) \
    $(filter %_dt0.02.h5 %_dt0.02.h5.failed,$(fig4sweep_MADE)) $(fig4sweep_MADE)

.PHONY: print-fig4-cost
print-fig4-cost:
	@echo "fig4: $(words $(fig4time_RUNS)) runs at N = $(F4_N1) and $(words $(fig4sweep_RUNS)) at N = $(F4_N4), dt = $(F4_DTS)"
	@awk 'BEGIN { n1 = $(words $(F4_AB1)); n4 = $(words $(F4_AB4)); m = 3 * $(F4_TEND) / 40000; \
	  h = (n1 * m * (1 + 2) * $(F4_N1) / 1000 + n4 * m * (1 + 2) * 4.5 * $(F4_N4) / 4000) / 60; \
	  printf "fig4: about %.1f core-hours (3 min per N = 1000 run to 4e4 at dt = 0.02, twice at 0.01, N = 4000 4.5x)\n", h }'

# ---- per-run analyses: series and correlations of every run, fields of some
# $(call f4_corr_rule,SWEEP,N,AB,DT,DIR,NAME,OPTIONS,WHAT): DIR/NAME_N.._ab.._dt...tsv,
# vmanalyze corr OPTIONS over the window (called inside f4_run_rules, so its
# $$ are expanded by that call and again by eval)
define f4_corr_rule
$(5)/$(6)_N$(2)_ab$(3)_dt$(4).tsv: $$(call vm_data_deps,$(5)/$(6)_N$(2)_ab$(3)_dt$(4).tsv,$(call f4_made,$(1),$(3),$(4)) $$(VMANALYZE))
	@mkdir -p $$(@D)
	@{ $$(call vm_provenance,$(8): N = $(2); ab = $(3); dt = $(4); seed $(F4_SEED); window [$(F4_FROM); $(F4_TEND)],recipes/fig4.mk); \
	   echo '# run: $(call f4_run,$(1),$(3),$(4))'; \
	   if [ -f $(call f4_run,$(1),$(3),$(4)).failed ]; then echo "# run failed"; echo 'R	C_v	C_Q	pairs'; \
	   else $$(VMANALYZE) corr $(call f4_run,$(1),$(3),$(4)) from=$(F4_FROM) $(7)threads=$(F4_CORR_THREADS); fi; } > $$@.tmp
	@mv $$@.tmp $$@
endef
# $(call f4_run_rules,SWEEP,N,NX,AB,DT,DIR)
define f4_run_rules
$(6)/series_N$(2)_ab$(4)_dt$(5).tsv: $$(call vm_data_deps,$(6)/series_N$(2)_ab$(4)_dt$(5).tsv,$(call f4_made,$(1),$(4),$(5)) recipes/fig4_series.sh $$(VMANALYZE))
	@mkdir -p $$(@D)
	@{ $$(call vm_provenance,time series: N = $(2); ab = $(4); dt = $(5); seed $(F4_SEED); defects on a $(3) x $(3) grid,recipes/fig4.mk); \
	   echo '# run: $(call f4_run,$(1),$(4),$(5)) (vmsim arguments in its .args)'; \
	   if [ -f $(call f4_run,$(1),$(4),$(5)).failed ]; then echo "# run failed: $$$$(head -1 $(call f4_run,$(1),$(4),$(5)).failed)"; \
	     echo 'time	v	N_plus	N_minus	N_dp	net_charge	N_plus_pl	N_minus_pl	N_dp_pl	net_charge_pl'; \
	   else sh recipes/fig4_series.sh $$(VMANALYZE) $(call f4_run,$(1),$(4),$(5)) $(3); fi; } > $$@.tmp
	@mv $$@.tmp $$@
$(call f4_corr_rule,$(1),$(2),$(4),$(5),$(6),corr,,C_v(R) and C_Q(R))
$(call f4_corr_rule,$(1),$(2),$(4),$(5),$(6),corrdisp,velocities=frames ,C_v(R) of the displacements over the frame interval $(F4_FRAME) (velocities=frames))
endef
F4_CORR_THREADS ?= 1
$(foreach dt,$(F4_DTS),$(foreach ab,$(F4_AB1),$(eval $(call f4_run_rules,fig4time,$(F4_N1),$(F4_NX1),$(ab),$(dt),$(F4_D)))))
$(foreach dt,$(F4_DTS),$(foreach ab,$(F4_AB4),$(eval $(call f4_run_rules,fig4sweep,$(F4_N4),$(F4_NX4),$(ab),$(dt),$(F4_D)))))

# the frame at time T of a run with frames every F (an index for vmanalyze frame=)
f4_frame = $(shell awk 'BEGIN { printf "%d", $(1) / $(2) + 0.5 }')
# $(call f4_field_rules,SWEEP,N,NX,AB,DT,T,DIR,FRAME_EVERY)
define f4_field_rules
$(7)/field_N$(2)_ab$(4)_dt$(5)_t$(6).tsv: $$(call vm_data_deps,$(7)/field_N$(2)_ab$(4)_dt$(5)_t$(6).tsv,$(call f4_made,$(1),$(4),$(5)) $$(VMANALYZE))
	@mkdir -p $$(@D)
	@{ $$(call vm_provenance,coarse-grained Q and v: N = $(2); ab = $(4); dt = $(5); seed $(F4_SEED); t = $(6); $(3) x $(3) grid,recipes/fig4.mk); \
	   if [ -f $(call f4_run,$(1),$(4),$(5)).failed ]; then echo "# run failed"; echo 'x	y	Qxx	Qxy	q	theta	vx	vy'; \
	   else $$(VMANALYZE) field $(call f4_run,$(1),$(4),$(5)) frame=$(call f4_frame,$(6),$(8)) nx=$(3) ny=$(3); fi; } > $$@.tmp
	@mv $$@.tmp $$@
$(7)/defects_N$(2)_ab$(4)_dt$(5)_t$(6).tsv: $$(call vm_data_deps,$(7)/defects_N$(2)_ab$(4)_dt$(5)_t$(6).tsv,$(call f4_made,$(1),$(4),$(5)) $$(VMANALYZE))
	@mkdir -p $$(@D)
	@{ $$(call vm_provenance,defects: N = $(2); ab = $(4); dt = $(5); seed $(F4_SEED); t = $(6); $(3) x $(3) grid; both methods,recipes/fig4.mk); \
	   echo 'method	time	x	y	charge'; \
	   if [ ! -f $(call f4_run,$(1),$(4),$(5)).failed ]; then for m in paper plaquette; do \
	     $$(VMANALYZE) defects $(call f4_run,$(1),$(4),$(5)) frame=$(call f4_frame,$(6),$(8)) nx=$(3) ny=$(3) list=1 method=$$$$m \
	       | awk -v m=$$$$m '/^#/ || !h { h = h || !/^#/; next } { print m "\t" $$$$0 }'; done; fi; } > $$@.tmp
	@mv $$@.tmp $$@
endef
$(foreach dt,$(F4_DTS),$(foreach ab,$(F4_SNAP_AB),$(foreach t,$(F4_SNAP_T),$(eval $(call f4_field_rules,fig4time,$(F4_N1),$(F4_NX1),$(ab),$(dt),$(t),$(F4_D),$(F4_FRAME))))))
$(foreach dt,$(F4_DTS),$(foreach ab,$(F4_FIELD_AB),$(eval $(call f4_field_rules,fig4sweep,$(F4_N4),$(F4_NX4),$(ab),$(dt),$(F4_TEND),$(F4_D),$(F4_FRAME)))))

F4_SERIES_TSV := $(foreach dt,$(F4_DTS),$(foreach ab,$(F4_AB1),$(F4_D)/series_N$(F4_N1)_ab$(ab)_dt$(dt).tsv) \
    $(foreach ab,$(F4_AB4),$(F4_D)/series_N$(F4_N4)_ab$(ab)_dt$(dt).tsv))
F4_CORR_TSV := $(foreach dt,$(F4_DTS),$(foreach ab,$(F4_AB1),$(F4_D)/corr_N$(F4_N1)_ab$(ab)_dt$(dt).tsv) \
    $(foreach ab,$(F4_AB4),$(F4_D)/corr_N$(F4_N4)_ab$(ab)_dt$(dt).tsv))
F4_CORRD_TSV := $(subst /corr_,/corrdisp_,$(F4_CORR_TSV))
F4_FIELD_TSV := $(foreach dt,$(F4_DTS),\
    $(foreach t,$(F4_SNAP_T),$(foreach k,field defects,$(F4_D)/$(k)_N$(F4_N1)_ab$(F4_SNAP_AB)_dt$(dt)_t$(t).tsv)) \
    $(foreach ab,$(F4_FIELD_AB),$(foreach k,field defects,$(F4_D)/$(k)_N$(F4_N4)_ab$(ab)_dt$(dt)_t$(F4_TEND).tsv)))

# activity.tsv: one row per N4 run (recipes/fig4_row.sh), in sweep order;
# under F4_PARTIAL=1 (make fig4-partial) from the series that exist
F4_ACT_ROWS := $(foreach dt,$(F4_DTS),$(foreach ab,$(F4_AB4),$(ab):$(dt)))
f4_existing = $(if $(filter 1,$(F4_PARTIAL)),$(wildcard $(1)),$(1))
F4_ACT_IN := $(call f4_existing,$(filter $(F4_D)/series_N$(F4_N4)_% $(F4_D)/corr_N$(F4_N4)_% $(F4_D)/corrdisp_N$(F4_N4)_%,$(F4_SERIES_TSV) $(F4_CORR_TSV) $(F4_CORRD_TSV)))
F4_SUM_IN := $(call f4_existing,$(filter $(F4_D)/series_N$(F4_N1)_%,$(F4_SERIES_TSV)))
$(F4_D)/activity.tsv: $(call vm_data_deps,$(F4_D)/activity.tsv,$(F4_ACT_IN) recipes/fig4_row.sh)
	@mkdir -p $(@D)
	@{ $(call vm_provenance,Fig. 4(e-g): N = $(F4_N4); seed $(F4_SEED); window [$(F4_FROM); $(F4_TEND)]; one row per (ab; dt),recipes/fig4.mk) \
	  && sh recipes/fig4_row.sh --header \
	  && for p in $(F4_ACT_ROWS); do ab=$${p%%:*}; dt=$${p#*:}; \
	       s=$(F4_D)/series_N$(F4_N4)_ab$${ab}_dt$${dt}.tsv; c=$(F4_D)/corr_N$(F4_N4)_ab$${ab}_dt$${dt}.tsv; \
	       d=$(F4_D)/corrdisp_N$(F4_N4)_ab$${ab}_dt$${dt}.tsv; \
	       if [ -f $$s ] && [ -f $$c ] && [ -f $$d ]; then sh recipes/fig4_row.sh $$ab $$dt $(F4_N4) $(F4_FROM) $$s $$c $$d; fi; done; } > $@.tmp
	@mv $@.tmp $@

$(F4_D)/summary.tsv: $(call vm_data_deps,$(F4_D)/summary.tsv,$(F4_D)/activity.tsv $(F4_SUM_IN) recipes/fig4.awk)
	@{ $(call vm_provenance,Fig. 4: numbers quoted by the report (recipes/fig4.awk); N = $(F4_N1) and $(F4_N4); dt = $(F4_DTS) (in the keys); seed $(F4_SEED); window [$(F4_FROM); $(F4_TEND)],recipes/fig4.mk) \
	  && printf 'key\tvalue\n' \
	  && awk -v from=$(F4_FROM) -v v_min=$(VM_V_MIN) -f recipes/fig4.awk $(F4_D)/activity.tsv $(F4_SUM_IN) | LC_ALL=C sort; } > $@.tmp
	@mv $@.tmp $@

fig4_DATA := $(fig4time_TSV) $(fig4sweep_TSV) $(F4_SERIES_TSV) $(F4_CORR_TSV) $(F4_CORRD_TSV) $(F4_FIELD_TSV) \
    $(F4_D)/activity.tsv $(F4_D)/summary.tsv
fig4_TOL :=

# fig4-partial: the TSVs of the runs made so far (paper scale, in pieces)
f4_if_made = $(if $(wildcard $(call f4_run,$(1),$(2),$(3)) $(call f4_run,$(1),$(2),$(3)).failed),$(4))
F4_PARTIAL := $(foreach dt,$(F4_DTS),\
    $(foreach ab,$(F4_AB1),$(call f4_if_made,fig4time,$(ab),$(dt),$(F4_D)/series_N$(F4_N1)_ab$(ab)_dt$(dt).tsv $(F4_D)/corr_N$(F4_N1)_ab$(ab)_dt$(dt).tsv $(F4_D)/corrdisp_N$(F4_N1)_ab$(ab)_dt$(dt).tsv \
        $(if $(filter $(ab),$(F4_SNAP_AB)),$(foreach t,$(F4_SNAP_T),$(foreach k,field defects,$(F4_D)/$(k)_N$(F4_N1)_ab$(ab)_dt$(dt)_t$(t).tsv))))) \
    $(foreach ab,$(F4_AB4),$(call f4_if_made,fig4sweep,$(ab),$(dt),$(F4_D)/series_N$(F4_N4)_ab$(ab)_dt$(dt).tsv $(F4_D)/corr_N$(F4_N4)_ab$(ab)_dt$(dt).tsv $(F4_D)/corrdisp_N$(F4_N4)_ab$(ab)_dt$(dt).tsv \
        $(if $(filter $(ab),$(F4_FIELD_AB)),$(foreach k,field defects,$(F4_D)/$(k)_N$(F4_N4)_ab$(ab)_dt$(dt)_t$(F4_TEND).tsv)))))
.PHONY: fig4-partial
fig4-partial: fig4time-partial fig4sweep-partial $(F4_PARTIAL)
	@rm -f $(F4_D)/activity.tsv $(F4_D)/summary.tsv
	@$(MAKE) --no-print-directory $(F4_D)/summary.tsv F4_PARTIAL=1

.PHONY: fig4 fig4-data
fig4-data: $(fig4_DATA)
F4_FIGS := $(FIG_DIR)/fig4 $(FIG_DIR)/fig4_dt0.01
fig4: $(foreach f,$(F4_FIGS),$(f).pdf $(f).png)

# At SCALE=paper the figure is drawn from what exists (the script marks the
# rest "pending"): its prerequisites are the data files present, so that
# `make fig4` never starts the paper-scale runs.  At SCALE=quick, everything.
F4_PLOT_DATA := $(if $(filter paper,$(SCALE)),$(wildcard $(fig4_DATA)),$(fig4_DATA))
F4_PLOT_DEPS := $(F4_PLOT_DATA) recipes/fig4.gp recipes/fig4_field.gp recipes/style.gp
# $(call f4_plot,OUT-WITHOUT-EXTENSION,FORMAT,DT): recipes/fig4.gp as vm_plot runs a script
f4_plot = @echo "gnuplot recipes/fig4.gp (dt = $(3)) -> $(1).$(2)" && mkdir -p $(dir $(1)) \
    && TZ=UTC $(GNUPLOT) -e "fmt='$(2)'; out='$(1).$(2).tmp'; datadir='$(F4_D)'; dt='$(3)'" \
       -e "n1='$(F4_N1)'; n4='$(F4_N4)'; tsnap='$(F4_SNAP_T)'; tend='$(F4_TEND)'; from='$(F4_FROM)'" \
       -e "ab1='$(F4_TIME_AB)'; ab4='$(F4_AB4)'; abf='$(F4_FIELD_AB)'; absnap='$(F4_SNAP_AB)'" recipes/fig4.gp \
    $(if $(filter pdf,$(2)),&& $(VM_PDF_FIXDATE) $(1).$(2).tmp) && mv $(1).$(2).tmp $(1).$(2)
$(FIG_DIR)/fig4.pdf: $(F4_PLOT_DEPS)
	$(call f4_plot,$(basename $@),pdf,0.02)
$(FIG_DIR)/fig4.png: $(F4_PLOT_DEPS)
	$(call f4_plot,$(basename $@),png,0.02)
$(FIG_DIR)/fig4_dt0.01.pdf: $(F4_PLOT_DEPS)
	$(call f4_plot,$(basename $@),pdf,0.01)
$(FIG_DIR)/fig4_dt0.01.png: $(F4_PLOT_DEPS)
	$(call f4_plot,$(basename $@),png,0.01)

endif
