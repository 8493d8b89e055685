# recipes/figS1.mk - Figure S1: intrinsic order (m = +1), and alpha and beta
# varied separately.
#
# Panels
#   (a) q, s (left) and <v>, k_T1 (right, logarithmic) against ab for m = +1,
#       alpha = beta = -sqrt(ab): Fig. 3(b) with the intrinsic order
#   (b) maps of q, <v> and k_T1 over |alpha| x |beta| for m = -1 (stress-
#       induced order), with the mean-field I-N line alpha beta = -m = 1
#   (c) the same for m = +1 (ordered at every alpha beta > 0)
#
# Protocol (every run, as Fig. 3): P0 = -0.5, Kp = 0.1, neighbour alignment,
#   T2 at t2_area = 1e-3 (VM_MODEL, recipes/runs.mk), seed 1, from the relaxed
#   tissue of Fig. 3 (init=relaxed), dt = 0.02, the paper's step: the
#   report's "Time step" section shows where it is not converged (the
#   plastic regime), so (b, c) at ab > 1.5 reproduce the paper's step, not
#   the converged dynamics.  alpha < 0 (extensile), beta < 0 (parallel).
#   SCALE=paper: N = 1000, t_end = 4e4, frames every 100, window [2e4, 4e4],
#                <v> with tau = 100; (a) ab = 0, 0.2, ..., 3 (16 runs);
#                (b, c) alpha, beta each in -0.25 -0.5 -1 -1.5 -2 -2.5 -3
#                (7 x 7 = 49 runs per m; the paper gives no grid: this one
#                crosses alpha beta = 1 in every row and column but the
#                first).  114 runs, about 5.7 core-hours (3 min a run).
#   SCALE=quick: N = 100, t_end = 1000, frames every 20, window [500, 1000],
#                tau = 20; (a) ab = 0 0.6 1.2 2.4; (b, c) alpha, beta in
#                -0.5 -1 -2 (22 runs of about a second).
#   Summary of each run: vmanalyze summary (q, s, <v>, k_T1 with errors);
#   <v> from the displacement over tau (velocities=frames), as Fig. 3.
#   States, as Fig. 3 and Fig. 6: nematic if q >= 0.2; plastic if also
#   <v> >= 5e-4 and k_T1 >= 1e-5, soft otherwise.
#   The three sweeps keep their rows in DATA_DIR/figS1/<sweep>/ (recipes/
#   sweep.mk, "Kept rows"), so they resume on any machine.
#
# The paper's claims checked (recipes/figS1.awk, DATA_DIR/figS1/summary.tsv):
#   - m = -1: the I-N transition at alpha beta = 1, whatever alpha and beta
#     are (b_IN_*: grid points on the wrong side of q = 0.2, the q = 0.2
#     crossings along each beta row against 1/|beta|);
#   - m = +1: nematic at every alpha beta > 0 (a_q_min, c_q_min), with a
#     soft and a plastic solid as ab grows (a_soft_n, a_plastic_ab_min);
#   - alpha, more than beta, sets where plastic flow begins: the soft-to-
#     plastic crossings (between two nematic points, log <v> through log
#     5e-4) along each beta row, fitted as |alpha| = A |beta|^p (vmphase
#     powerlaw): along a boundary f(alpha, beta) = const, p = -(d ln f /
#     d ln beta) / (d ln f / d ln alpha), so p = -1 is a line of constant
#     alpha beta, p = 0 one of constant alpha, and |p| < 1 (beyond p_se)
#     says alpha matters more (b_SP_p, c_SP_p, their errors and counts).
#     A boundary set mostly by beta would cross few beta rows: the count
#     b_SP_n says how many rows the fit has.
#
# Outputs: DATA_DIR/figS1/a.tsv, b.tsv, c.tsv (the sweeps; grid columns ab or
#   alpha beta, run_ok, the summary columns), map_b.tsv, map_c.tsv (each grid
#   point with the box it fills on the map), sp_b.tsv, sp_c.tsv (the
#   crossings of <v> = 5e-4), summary.tsv; FIG_DIR/figS1.pdf, .png.  At
#   SCALE=paper before the sweeps are made the figure is a page that says so.
# Regression tolerance: none (exact), as Fig. 3.

include recipes/sweep.mk

FIGURES += figS1
PAPER_SECTIONS += paper/src/figS1.md

ifeq ($(SCALE),paper)
  FS1_N := 1000
  FS1_TEND := 40000
  FS1_FRAME := 100
  FS1_FROM := 20000
  FS1_TAU := 100
  FS1_AB := 0 0.2 0.4 0.6 0.8 1 1.2 1.4 1.6 1.8 2 2.2 2.4 2.6 2.8 3
  FS1_AL := -0.25 -0.5 -1 -1.5 -2 -2.5 -3
else
  FS1_N := 100
  FS1_TEND := 1000
  FS1_FRAME := 20
  FS1_FROM := 500
  FS1_TAU := 20
  FS1_AB := 0 0.6 1.2 2.4
  FS1_AL := -0.5 -1 -2
endif
FS1_V_MIN := $(VM_V_MIN)
FS1_Q_MIN := $(VM_Q_MIN)
FS1_KT1_MIN := $(VM_KT1_MIN)

FS1_D := $(DATA_DIR)/figS1
fs1_fixed = N=$(FS1_N) seed=1 init=relaxed P0=-0.5 m=$(1) $(VM_MODEL) dt=0.02 \
    t_end=$(FS1_TEND) frame_every=$(FS1_FRAME) series_every=10
FS1_SUMMARY := from=$(FS1_FROM) tau=$(FS1_TAU) velocities=frames
FS1_COLUMNS := q q_se s s_se v v_se N_T1 k_T1 k_T1_se cells_end twisted from to tau N

# (a) m = +1 against ab
figS1a_AXES := ab=$(call vm_join,$(FS1_AB))
figS1a_NAME := ab
figS1a_FIXED := $(call fs1_fixed,1)
# (b) m = -1 and (c) m = +1 over alpha x beta
figS1b_AXES := alpha=$(call vm_join,$(FS1_AL)) beta=$(call vm_join,$(FS1_AL))
figS1b_NAME := alpha beta
figS1b_FIXED := $(call fs1_fixed,-1)
figS1c_AXES := $(figS1b_AXES)
figS1c_NAME := $(figS1b_NAME)
figS1c_FIXED := $(call fs1_fixed,1)
figS1a_TITLE := Fig. S1(a): m = +1, alpha = beta = -sqrt(ab), P0 = -0.5, N = $(FS1_N), dt = 0.02; window [$(FS1_FROM), $(FS1_TEND)]
figS1b_TITLE := Fig. S1(b): m = -1 over alpha x beta, P0 = -0.5, N = $(FS1_N), dt = 0.02; window [$(FS1_FROM), $(FS1_TEND)]
figS1c_TITLE := Fig. S1(c): m = +1 over alpha x beta, P0 = -0.5, N = $(FS1_N), dt = 0.02; window [$(FS1_FROM), $(FS1_TEND)]
$(foreach s,a b c,$(eval figS1$(s)_SUMMARY := $(FS1_SUMMARY))$(eval figS1$(s)_COLUMNS := $(FS1_COLUMNS)) \
    $(eval figS1$(s)_DIR := $(RUN_DIR)/figS1$(s))$(eval figS1$(s)_TSV := $(FS1_D)/$(s).tsv) \
    $(eval figS1$(s)_KEEP_DIR := $(FS1_D)/runs_$(s))$(call vm_sweep,figS1$(s)))

.PHONY: figS1-runs print-figS1-cost
figS1-runs: figS1a-runs figS1b-runs figS1c-runs
print-figS1-cost:
	@echo "figS1 (SCALE=$(SCALE)): $(words $(figS1a_RUNS) $(figS1b_RUNS) $(figS1c_RUNS)) runs ($(words $(figS1a_RUNS)) + $(words $(figS1b_RUNS)) + $(words $(figS1c_RUNS))), $(figS1a_TODO) + $(figS1b_TODO) + $(figS1c_TODO) still to make; at paper scale about 3 min each on one core (make -j2 -k figS1-runs)"

# ---- analysis
FS1_MAPS := $(FS1_D)/map_b.tsv $(FS1_D)/map_c.tsv
FS1_SP := $(FS1_D)/sp_b.tsv $(FS1_D)/sp_c.tsv
$(FS1_MAPS): $(FS1_D)/map_%.tsv: $$(call vm_data_deps,$$@,$(FS1_D)/$$*.tsv recipes/figS1.awk)
	{ $(call vm_provenance,Fig. S1($*): the alpha x beta grid with the box of each point on the map (recipes/figS1.awk),recipes/figS1.mk) \
	  && awk -v part=map -f recipes/figS1.awk $(FS1_D)/$*.tsv; } > $@.tmp
	mv $@.tmp $@
$(FS1_SP): $(FS1_D)/sp_%.tsv: $$(call vm_data_deps,$$@,$(FS1_D)/$$*.tsv recipes/figS1.awk)
	{ $(call vm_provenance,Fig. S1($*): crossings of <v> = $(FS1_V_MIN) along each beta row (log-linear interpolation in |alpha|),recipes/figS1.mk) \
	  && awk -v part=sp -v q_min=$(FS1_Q_MIN) -v v_min=$(FS1_V_MIN) -v kT1_min=$(FS1_KT1_MIN) -f recipes/figS1.awk $(FS1_D)/$*.tsv; } > $@.tmp
	mv $@.tmp $@
$(FS1_D)/summary.tsv: $(call vm_data_deps,$(FS1_D)/summary.tsv,$(FS1_D)/a.tsv $(FS1_D)/b.tsv $(FS1_D)/c.tsv $(FS1_SP) recipes/figS1.awk $(VMPHASE))
	{ $(call vm_provenance,Fig. S1: numbers for the report (recipes/figS1.awk; thresholds q = $(FS1_Q_MIN) and v = $(FS1_V_MIN)),recipes/figS1.mk) \
	  && { awk -v part=summary -v q_min=$(FS1_Q_MIN) -v v_min=$(FS1_V_MIN) -v kT1_min=$(FS1_KT1_MIN) -f recipes/figS1.awk \
	         pan=a $(FS1_D)/a.tsv pan=b $(FS1_D)/b.tsv pan=c $(FS1_D)/c.tsv; \
	       for p in b c; do $(VMPHASE) powerlaw $(FS1_D)/sp_$$p.tsv x=abs_beta y=abs_alpha \
	         | awk -F'\t' -v p=$$p '/^#/ { next } !h { for (i = 1; i <= NF; i++) c[$$i] = i; h = 1; next } \
	             { printf "figS1_%s_SP_n\t%s\nfigS1_%s_SP_p\t%s\nfigS1_%s_SP_p_se\t%s\n", p, $$c["n"], p, $$c["p"], p, $$c["p_se"] }'; done; } \
	     | LC_ALL=C sort; } > $@.tmp
	mv $@.tmp $@

figS1_DATA := $(FS1_D)/a.tsv $(FS1_D)/b.tsv $(FS1_D)/c.tsv $(FS1_MAPS) $(FS1_SP) $(FS1_D)/summary.tsv
figS1_TOL :=
.PHONY: figS1 figS1-data
figS1-data: $(figS1_DATA)
figS1: $(FIG_DIR)/figS1.pdf $(FIG_DIR)/figS1.png

# at SCALE=paper the figure waits for the sweeps (their TSVs, committed);
# until then `make figures` and `make paper` draw a page that says so, and
# the report's section quotes no number
FS1_PENDING := $(if $(filter paper,$(SCALE)),$(if $(wildcard $(FS1_D)/summary.tsv),,1))
ifeq ($(FS1_PENDING),1)
$(FIG_DIR)/figS1.pdf $(FIG_DIR)/figS1.png: $(FIG_DIR)/figS1.%: recipes/fig6_pending.gp
	$(call vm_pending_page,figS1)
else
PAPER_VALUES += $(FS1_D)/summary.tsv
$(FIG_DIR)/figS1.pdf $(FIG_DIR)/figS1.png: $(FIG_DIR)/figS1.%: $(figS1_DATA) recipes/figS1.gp recipes/style.gp
	$(call vm_plot,recipes/figS1.gp,$(basename $@),$*,$(FS1_D))
endif
