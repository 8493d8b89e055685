# recipes/figS2.mk - Figure S2: the plastic nematic solid at ab = 2 for
# three system sizes.
#
# Panels
#   (a) N_dp(t) for N = N1, N4, N3 (both defect methods, as Fig. 4(c))
#   (b) C_v(R) against R / L, L = sqrt(N) the box side, over the window
#   (c) the N3 nematic field (grid 30, the paper's) with its defects, last frame
# Made at dt = 0.02 ($(FIG_DIR)/figS2.pdf) and at dt = 0.01
# ($(FIG_DIR)/figS2_dt0.01.pdf, N1 and N4 only: the N3 run is not repeated
# at dt = 0.01 for its cost; the panels say so).
#
# Runs: N1 and N4 at ab = 2 are runs of Fig. 4 (recipes/fig4.mk: fig4time and
#   fig4sweep, both steps), so their series and C_v are Fig. 4's TSVs; N3 is
#   the sweep figS2size here, one run, the protocol of recipes/fig4.mk.
#   SCALE=paper: N3 = 10000, t_end = 4e4 (window [2e4, 4e4]), dt = 0.02.
#   SCALE=quick: N3 = 400 (with N1 = 100, N4 = 200), grid 16 (the paper's
#   spacing at N = 1000).
# Cost at SCALE=paper: the N3 run ~ 11 x an N = 1000 run per step, ~35 min
#   at dt = 0.02 on one core (`make print-figS2-cost`); the N1 and N4 runs
#   are Fig. 4's.  Its C_v: ~4e7 pairs per frame, 201 frames.
#
# Outputs ($(FS2_D) = $(DATA_DIR)/figS2)
#   sweep_N<N3>.tsv                          the sweep's summary row (template)
#   series_N<N3>_ab2_dt0.02.tsv, corr_N<N3>_ab2_dt0.02.tsv   as Fig. 4's
#   field_N<N3>_ab2_dt0.02_t<t_end>.tsv, defects_..   panel (c)
#   sizes.tsv         one row per (N, dt): recipes/fig4_row.sh over the
#                     series and C_v of each size (Fig. 4's files for N1, N4)
#   summary.tsv       numbers the report quotes (recipes/figS2.awk)
# Regression tolerance: none (exact).

include recipes/fig4.mk

ifndef VM_FIGS2_MK
VM_FIGS2_MK := 1

FIGURES += figS2
PAPER_SECTIONS += paper/src/figS2.md
PAPER_VALUES += $(wildcard $(DATA_DIR)/figS2/summary.tsv)   # committed: make paper never simulates for it

ifeq ($(SCALE),paper)
  FS2_N3 := 10000
  FS2_NX3 := 30
else
  FS2_N3 := 400
  FS2_NX3 := 16
endif
FS2_AB := 2
FS2_D := $(DATA_DIR)/figS2

figS2size_AXES := dt=0.02 ab=$(FS2_AB)
figS2size_NAME := ab dt
figS2size_FIXED := N=$(FS2_N3) $(F4_FIXED)
figS2size_SUMMARY := from=$(F4_FROM)
figS2size_COLUMNS := $(filter-out Cv,$(F4_COLUMNS))
figS2size_TITLE := Fig. S2: N = $(FS2_N3), seed $(F4_SEED), ab = $(FS2_AB), dt as the dt column; window [$(F4_FROM), $(F4_TEND)]
figS2size_TSV := $(FS2_D)/sweep_N$(FS2_N3).tsv
$(call vm_sweep,figS2size)

# series and C_v of the N3 run, its field and defects (the rules of recipes/fig4.mk)
$(eval $(call f4_run_rules,figS2size,$(FS2_N3),$(FS2_NX3),$(FS2_AB),0.02,$(FS2_D)))
$(eval $(call f4_field_rules,figS2size,$(FS2_N3),$(FS2_NX3),$(FS2_AB),0.02,$(F4_TEND),$(FS2_D),$(F4_FRAME)))

# the (N, dt) points: N1 and N4 from Fig. 4 at both steps, N3 at 0.02
FS2_POINTS := $(foreach dt,$(F4_DTS),$(F4_N1):$(dt):$(F4_D) $(F4_N4):$(dt):$(F4_D)) $(FS2_N3):0.02:$(FS2_D)
fs2_files = $(foreach p,$(FS2_POINTS),$(word 3,$(subst :, ,$(p)))/$(1)_N$(word 1,$(subst :, ,$(p)))_ab$(FS2_AB)_dt$(word 2,$(subst :, ,$(p))).tsv)
FS2_IN := $(call f4_existing,$(call fs2_files,series) $(call fs2_files,corr) $(call fs2_files,corrdisp))

$(FS2_D)/sizes.tsv: $(call vm_data_deps,$(FS2_D)/sizes.tsv,$(FS2_IN) recipes/fig4_row.sh)
	@mkdir -p $(@D)
	@{ $(call vm_provenance,Fig. S2: ab = $(FS2_AB); N = $(F4_N1) $(F4_N4) $(FS2_N3); seed $(F4_SEED); window [$(F4_FROM); $(F4_TEND)]; one row per (N; dt),recipes/figS2.mk) \
	  && sh recipes/fig4_row.sh --header \
	  && for p in $(FS2_POINTS); do n=$${p%%:*}; r=$${p#*:}; dt=$${r%%:*}; d=$${r#*:}; \
	       s=$$d/series_N$${n}_ab$(FS2_AB)_dt$$dt.tsv; c=$$d/corr_N$${n}_ab$(FS2_AB)_dt$$dt.tsv; \
	       e=$$d/corrdisp_N$${n}_ab$(FS2_AB)_dt$$dt.tsv; [ -f $$e ] || e=; \
	       if [ -f $$s ] && [ -f $$c ]; then sh recipes/fig4_row.sh $(FS2_AB) $$dt $$n $(F4_FROM) $$s $$c $$e; fi; done; } > $@.tmp
	@mv $@.tmp $@

$(FS2_D)/summary.tsv: $(call vm_data_deps,$(FS2_D)/summary.tsv,$(FS2_D)/sizes.tsv recipes/figS2.awk)
	@{ $(call vm_provenance,Fig. S2: numbers quoted by the report (recipes/figS2.awk); ab = $(FS2_AB); N = $(F4_N1) $(F4_N4) $(FS2_N3); dt in the keys; window [$(F4_FROM); $(F4_TEND)],recipes/figS2.mk) \
	  && printf 'key\tvalue\n' && awk -f recipes/figS2.awk $(FS2_D)/sizes.tsv | LC_ALL=C sort; } > $@.tmp
	@mv $@.tmp $@

FS2_OWN := $(FS2_D)/series_N$(FS2_N3)_ab$(FS2_AB)_dt0.02.tsv $(FS2_D)/corr_N$(FS2_N3)_ab$(FS2_AB)_dt0.02.tsv \
    $(FS2_D)/corrdisp_N$(FS2_N3)_ab$(FS2_AB)_dt0.02.tsv \
    $(foreach k,field defects,$(FS2_D)/$(k)_N$(FS2_N3)_ab$(FS2_AB)_dt0.02_t$(F4_TEND).tsv)
figS2_DATA := $(figS2size_TSV) $(FS2_OWN) $(FS2_D)/sizes.tsv $(FS2_D)/summary.tsv
figS2_TOL :=

.PHONY: figS2-runs print-figS2-cost figS2-partial figS2 figS2-data
# the N1 and N4 runs at ab = 2 (Fig. 4's) first, then the N3 run
figS2-runs: $(foreach dt,$(F4_DTS),$(call f4_made,fig4time,$(FS2_AB),$(dt)) $(call f4_made,fig4sweep,$(FS2_AB),$(dt))) \
    $(figS2size_MADE)
print-figS2-cost:
	@awk 'BEGIN { m = 3 * $(F4_TEND) / 40000; printf "figS2: 1 run of its own at N = $(FS2_N3), dt = 0.02: about %.1f core-hours (11x an N = 1000 run per step); N = $(F4_N1), $(F4_N4) are Fig. 4 runs\n", m * 11 * $(FS2_N3) / 10000 / 60 }'
figS2-partial: figS2size-partial $(if $(wildcard $(call f4_run,figS2size,$(FS2_AB),0.02) $(call f4_run,figS2size,$(FS2_AB),0.02).failed),$(FS2_OWN))
	@rm -f $(FS2_D)/sizes.tsv $(FS2_D)/summary.tsv
	@$(MAKE) --no-print-directory $(FS2_D)/summary.tsv F4_PARTIAL=1
figS2-data: $(figS2_DATA)
FS2_FIGS := $(FIG_DIR)/figS2 $(FIG_DIR)/figS2_dt0.01
figS2: $(foreach f,$(FS2_FIGS),$(f).pdf $(f).png)

# as Fig. 4: at SCALE=paper drawn from what exists, "pending" elsewhere
FS2_PLOT_DATA := $(if $(filter paper,$(SCALE)),$(wildcard $(figS2_DATA) $(call fs2_files,series) $(call fs2_files,corr)),$(figS2_DATA))
FS2_PLOT_DEPS := $(FS2_PLOT_DATA) recipes/figS2.gp recipes/fig4_field.gp recipes/style.gp
fs2_plot = @echo "gnuplot recipes/figS2.gp (dt = $(3)) -> $(1).$(2)" && mkdir -p $(dir $(1)) \
    && TZ=UTC $(GNUPLOT) -e "fmt='$(2)'; out='$(1).$(2).tmp'; datadir='$(FS2_D)'; fig4dir='$(F4_D)'; dt='$(3)'" \
       -e "sizes='$(F4_N1) $(F4_N4) $(FS2_N3)'; n3='$(FS2_N3)'; ab='$(FS2_AB)'; tend='$(F4_TEND)'; from='$(F4_FROM)'" recipes/figS2.gp \
    $(if $(filter pdf,$(2)),&& $(VM_PDF_FIXDATE) $(1).$(2).tmp) && mv $(1).$(2).tmp $(1).$(2)
$(FIG_DIR)/figS2.pdf: $(FS2_PLOT_DEPS)
	$(call fs2_plot,$(basename $@),pdf,0.02)
$(FIG_DIR)/figS2.png: $(FS2_PLOT_DEPS)
	$(call fs2_plot,$(basename $@),png,0.02)
$(FIG_DIR)/figS2_dt0.01.pdf: $(FS2_PLOT_DEPS)
	$(call fs2_plot,$(basename $@),pdf,0.01)
$(FIG_DIR)/figS2_dt0.01.png: $(FS2_PLOT_DEPS)
	$(call fs2_plot,$(basename $@),png,0.01)

endif
