# recipes/fig6.mk - the P0 x alpha beta phase diagram: Fig. 6, Fig. 1(a-c),
# Table I and Fig. S5, all from one sweep.
#
# Protocol (every run): alpha = beta = -sqrt(ab), m = -1, Kp = 0.1,
#   neighbour alignment (area-weighted, README), T2 at t2_area = 1e-3
#   (VM_MODEL, recipes/runs.mk), seed 1.  Each run starts from the random
#   Voronoi tissue of seed 1 relaxed with Q = 0 at the run's own P0
#   (init=relaxed_P0: $(RUN_DIR)/relaxedP0<P0>_N<N>_s1.h5, recipes/runs.mk),
#   not from the P0 = -0.5 tissue of relaxed_N<N>_s1.h5 that Fig. 3 uses: a
#   tissue relaxed at -0.5 and run at P0 = 4 would start far from its own
#   mechanical equilibrium, and the diagram would mix the quench with the
#   steady state.  The relaxed tissue at P0 = -0.5 is the one of Fig. 3 (the
#   same command).  The same relaxed tissue serves every ab and both dt.
#   SCALE=paper: N = 1000, t_end = 4e4, frames every 100, series every 10,
#                steady-state window [2e4, 4e4], <v> with tau = 100 (as Fig. 3).
#   SCALE=quick: N = 100, t_end = 1000, frames every 20, window [500, 1000],
#                tau = 20; a 5 x 4 grid and short cuts (below).
#   Velocities (both <v> and C_v, maps and curves): frame displacements
#   (velocities=frames), |R_J(t0 + tau) - R_J(t0)| / tau with tau = 100 for
#   <v> as the paper's Appendix D defines it and Fig. 3 measures it, and the
#   displacement between frames for C_v: at dt = 0.02 the velocities the runs
#   save carry a step-to-step flicker that hides the flow (Fig. 4's C_v(1):
#   0.03-0.22 from them against 0.8-0.9 from displacements).
#   Summary of each run: vmanalyze summary RUN from= tau= cv=1: q, s, <v>,
#   <C_v> over R in [2, 4] (0 when <v> < 5e-4, the paper's rule), <T> over
#   edges, <|dev sigma_el|>, <P>, k_T1, T2 count, with block standard errors.
#
# Time step (report, "Time step"): the paper's dt = 0.02 is not converged
#   where T1s and flow matter, so the diagram is made twice: the full grid
#   at dt = 0.02 (the reproduction) and a coarser grid at dt = 0.01 (the
#   converged diagram); the cut (g) and the lines (f), S5(c) at both.  The
#   passive tissue (ab = 0) is at rest and does not depend on dt: the
#   dt = 0.01 grid starts at ab = 0.5.
#
# The grid (the paper gives none; FIGURES.md's suggestion): below.  P0 is
#   denser at 1.5 - 2.0 (the triple point near 1.7 and the liquid at P0 = 2)
#   and around P0^G = 3.81.
#
# States and boundaries (bin/vmphase, src/analysis/phase.h: the rules, each
#   a threshold on one measured quantity, and the lines between grid points
#   by linear interpolation):
#   gas T < 0.01; isotropic q < 0.2 (solid if <v> < 5e-4, else "isotropic,
#   flowing", not one of the paper's states); nematic liquid <|dev sigma_el|> <
#   0.5 dev_ref (dev_ref: the value at P0 = -0.5, the deepest solid, at the
#   same ab and dt, from the grid of that dt);
#   plastic nematic solid <v> >= 5e-4; soft nematic solid otherwise.
#   Lines: IN (q = 0.2 along ab), SP (soft to plastic, log <v> = log 5e-4),
#   L = P0^L(ab) (nematic solid to liquid, dev / dev_ref = 0.5 along P0),
#   G = P0^G (T = 0.01 along P0); triple points: IN meets L, IN meets G.
#
# Representative points (Table I, Fig. 1(c)), chosen before any paper-scale
#   run from the paper's description of each state, in both grids; the table
#   says which state our rules give there (F6_REP below).
#
# Outputs (DATA_DIR/fig6 unless said; L = "" for dt = 0.02, "_dt0.01"):
#   sweep.tsv           the sweep (recipes/sweep.mk), every run, its summary
#   gridL.tsv           one row per grid point: P0 alpha_beta dt run_ok q q_se s
#                       s_se v v_se Cv T T_se dev_sigma dev_sigma_se P P_se k_T1
#                       k_T1_se t2_count N_T1 twisted (recipes/fig6_select.awk)
#   statesL.tsv         gridL and each point's state and map cell (vmphase states)
#   linesL.tsv          the boundaries IN SP L G (vmphase lines)
#   tripleL.tsv         the triple points (vmphase triple)
#   cutL.tsv, cut_statesL.tsv, cut_linesL.tsv   panel (g): ab = 1.875 against P0
#   lineP02L.tsv        panel (f): P0 = 2 against ab (with states)
#   cvP02L.tsv          panel (f): C_v(R) at P0 = 2, one block per ab
#   lvP02L.tsv          l_v (first zero of C_v), <v>, <C_v> and state at P0 = 2
#   lvfitL.tsv          l_v = A (ab - 1)^p over the liquid points (vmphase powerlaw)
#   DATA_DIR/figS5/cvab2L.tsv   Fig. S5(c): C_v(R) at ab = 2, one block per P0
#   DATA_DIR/fig1/snap_STATE.tsv, field_STATE.tsv   Fig. 1(c): cells (q_J) and the
#                       coarse-grained velocity (frame displacements; grid 25 x 25 paper, 10 x 10
#                       quick) of the last frame at the representative points, dt = 0.02
#   values.tsv          numbers for the report (recipes/fig6_values.awk)
#   DATA_DIR/table1/table1.tsv   Table I (recipes/table1.awk), both dt
#   FIG_DIR/fig6, fig1, table1, figS5 (.pdf, .png)
#
# Cost (SCALE=paper, one core; a dt = 0.02 run to t = 4e4 about 3 min, dt =
#   0.01 twice that): `make print-fig6-cost` prints the run count and the
#   core-hours.  `make -j2 fig6-runs` makes the runs in the order of
#   F6_POINTS (coarse grid first, then dt = 0.01, the cuts and lines, then
#   the refinement); fig6-runs-1 .. fig6-runs-4 make one stage each, so a
#   session can stop after any stage.  What a run leaves is committed, not
#   the run: its row (DATA_DIR/fig6/runs/STEM.row, recipes/sweep.mk "Kept
#   rows"), for the runs of (f), S5(c) and Table I its velocity
#   correlations (runs/STEM.corr.tsv, STEM.corrsum.tsv), and for the
#   representative points at dt = 0.02 the Fig. 1(c) snapshots; a run is
#   made again only if one of those is missing.  `make fig6-partial` makes
#   these for the runs made so far on this machine and writes sweep.tsv
#   (rows of the runs not made anywhere yet: run_ok = -1, no data on the
#   maps); commit data/fig6/runs, data/fig1 and sweep.tsv after it.
#   SCALE=quick: 52 runs of about a second.
#
# Regression tolerance: none (exact), as Fig. 3: deterministic runs on the
#   machine that made the reference.

include recipes/sweep.mk

FIGURES += fig6 fig1 table1 figS5
PAPER_SECTIONS += paper/src/fig6.md

# ---- parameters and the grid
f6_seq = $(shell awk 'BEGIN { for (x = $(1); x <= $(2) + 1e-9; x += $(3)) printf "%g ", x }')
ifeq ($(SCALE),paper)
  F6_N := 1000
  F6_TEND := 40000
  F6_FRAME := 100
  F6_FROM := 20000
  F6_TAU := 100
  F6_GRIDN := 25
  # the dt = 0.02 grid (13 x 19)
  F6_AB := $(call f6_seq,0,3,0.25)
  F6_P0 := -0.5 0 0.5 1 1.25 1.5 1.625 1.75 1.875 2 2.25 2.5 3 3.5 3.7 3.81 3.9 4 4.5
  # its coarse part, made first (7 x 11)
  F6_AB_COARSE := 0 0.5 1 1.5 2 2.5 3
  F6_P0_COARSE := -0.5 0.5 1.5 1.75 2 2.5 3 3.5 3.81 4 4.5
  # the dt = 0.01 grid (8 x 11)
  F6C_AB := 0.5 1 1.25 1.5 1.75 2 2.5 3
  F6C_P0 := $(F6_P0_COARSE)
  # (g) the cut at ab = 1.875: P0 in steps of 0.125 (dt = 0.02), 0.25 (dt = 0.01)
  F6_CUT_P0 := $(call f6_seq,-0.5,4.5,0.125)
  F6C_CUT_P0 := $(call f6_seq,-0.5,4.5,0.25)
  # (f) P0 = 2: ab in steps of 0.125 (dt = 0.02), and at dt = 0.01
  F6_F_AB := $(call f6_seq,1.125,3,0.125)
  F6C_F_AB := 1.125 1.25 1.375 1.5 1.75 1.875 2 2.25 2.5 2.75 3
  # S5(c): ab = 2, several P0 (all on the grids)
  F6_S5_P0 := -0.5 1 1.5 2 2.5 3 3.5 4 4.5
  F6C_S5_P0 := -0.5 1.5 2 2.5 3 3.5 4 4.5
else
  F6_N := 100
  F6_TEND := 1000
  F6_FRAME := 20
  F6_FROM := 500
  F6_TAU := 20
  F6_GRIDN := 10
  F6_AB := 0 0.5 1.25 2 2.5
  F6_P0 := -0.5 1.5 3 4.5
  F6_AB_COARSE := $(F6_AB)
  F6_P0_COARSE := $(F6_P0)
  F6C_AB := 0.5 1.25 2 2.5
  F6C_P0 := $(F6_P0)
  # (no P0 = 3.8 - 4.2 at this scale: relaxing those tissues takes 5 - 15 s)
  F6_CUT_P0 := -0.5 1 2 3 4.5
  F6C_CUT_P0 := $(F6_CUT_P0)
  F6_F_AB := 1.5 1.875 2 3
  F6C_F_AB := $(F6_F_AB)
  F6_S5_P0 := -0.5 1.5 3 4.5
  F6C_S5_P0 := $(F6_S5_P0)
endif
F6_SERIES := 10
F6_CUT_AB := 1.875
F6_F_P0 := 2
F6_S5_AB := 2
# representative points, STATE:P0:ab (on both grids at both scales)
F6_REP := iso_solid:1.5:0.5 soft_solid:-0.5:1.25 plastic_solid:-0.5:2.5 liquid:3:2 gas:4.5:2
# the state rules' thresholds (src/analysis/thresholds.h, vmphase's defaults), stated here
F6_RULES := q_min=$(VM_Q_MIN) v_min=$(VM_V_MIN) T_min=$(VM_T_MIN) dev_frac=$(VM_DEV_FRAC)

# ---- the sweep: every point once, in the order the runs should be made
f6_pts = $(foreach ab,$(2),$(foreach p,$(1),P0=$(p),ab=$(ab),dt=$(3)))
F6_STAGE1 := $(call f6_pts,$(F6_P0_COARSE),$(F6_AB_COARSE),0.02)
F6_STAGE2 := $(call f6_pts,$(F6C_P0),$(F6C_AB),0.01)
F6_STAGE3 := $(call f6_pts,$(F6_CUT_P0),$(F6_CUT_AB),0.02) $(call f6_pts,$(F6C_CUT_P0),$(F6_CUT_AB),0.01) \
    $(call f6_pts,$(F6_F_P0),$(F6_F_AB),0.02) $(call f6_pts,$(F6_F_P0),$(F6C_F_AB),0.01) \
    $(call f6_pts,$(F6_S5_P0),$(F6_S5_AB),0.02) $(call f6_pts,$(F6C_S5_P0),$(F6_S5_AB),0.01)
F6_STAGE4 := $(call f6_pts,$(F6_P0),$(F6_AB),0.02)
# first occurrence of each point, order kept
F6_POINTS := $(shell printf '%s\n' $(F6_STAGE1) $(F6_STAGE2) $(F6_STAGE3) $(F6_STAGE4) | awk '!seen[$$0]++')

F6_D := $(DATA_DIR)/fig6
FS5_D := $(DATA_DIR)/figS5
fig6_GRID := $(F6_POINTS)
fig6_NAME := P0 ab dt
fig6_FIXED := N=$(F6_N) seed=1 init=relaxed_P0 m=-1 $(VM_MODEL) t_end=$(F6_TEND) \
    frame_every=$(F6_FRAME) series_every=$(F6_SERIES)
fig6_SUMMARY := from=$(F6_FROM) tau=$(F6_TAU) cv=1 velocities=frames
fig6_COLUMNS := q q_se s s_se v v_se Cv tension tension_se dev_sigma_el dev_sigma_el_se \
    shape_index shape_index_se N_T1 k_T1 k_T1_se N_T2 cells_end twisted from to tau N
fig6_TITLE := Fig. 6 phase-diagram sweep over P0 and ab (alpha = beta = -sqrt(ab)); N = $(F6_N); each run from the tissue relaxed at its P0; window [$(F6_FROM), $(F6_TEND)]
fig6_DIR := $(RUN_DIR)/fig6
# the rows are committed as they come (sweep.mk, "Kept rows"): the sweep
# resumes from them on any machine, the run files need not survive a session
fig6_KEEP_DIR := $(F6_D)/runs
fig6_TSV := $(F6_D)/sweep.tsv
$(call vm_sweep,fig6)
# the per-run files of a stale kept row are stale too (they are read by
# rules whose prerequisites are fixed as make reads them, below)
VM_STALE_DATA += $(foreach s,$(fig6_STALE),$(fig6_KEEP_DIR)/$(s).corr.tsv $(fig6_KEEP_DIR)/$(s).corrsum.tsv)

# the run at P0, ab, dt
f6_run = $(RUN_DIR)/fig6/P0$(1)_ab$(2)_dt$(3).h5
# the velocity correlations of the run at P0, ab, dt, KIND corr (vmanalyze
# corr RUN from=F6_FROM) or corrsum (the same with summary=1), kept beside
# the sweep's rows and committed like them: Fig. 6(f), S5(c) and Table I
# need them after the run files are gone (rules below, with Fig. 1(c))
f6_corr = $(fig6_KEEP_DIR)/P0$(1)_ab$(2)_dt$(3).$(4).tsv
# the stem of a point P0=X,ab=Y,dt=Z
f6_pt_kv = $(patsubst $(2)=%,%,$(filter $(2)=%,$(subst $(vm_comma), ,$(1))))
f6_pt_stem = P0$(call f6_pt_kv,$(1),P0)_ab$(call f6_pt_kv,$(1),ab)_dt$(call f6_pt_kv,$(1),dt)
# cost: 3 min per dt = 0.02 run, 6 per dt = 0.01 run (N = 1000, t = 4e4, one core)
F6_N002 := $(words $(filter %dt=0.02,$(F6_POINTS)))
F6_N001 := $(words $(filter %dt=0.01,$(F6_POINTS)))
print-fig6-cost:
	@awk -v a=$(F6_N002) -v b=$(F6_N001) -v n=$(words $(F6_POINTS)) 'BEGIN { \
	  printf "fig6 (SCALE=$(SCALE)): %d runs: %d at dt = 0.02, %d at dt = 0.01; at paper scale about %.1f core-hours (3 and 6 min a run), %.1f h on 2 cores\n", \
	    n, a, b, (3 * a + 6 * b) / 60, (3 * a + 6 * b) / 120 }'
	@for k in 1 2 3 4; do case $$k in \
	  1) p='$(F6_STAGE1)';; 2) p='$(filter-out $(F6_STAGE1),$(F6_STAGE2))';; \
	  3) p='$(filter-out $(F6_STAGE1) $(F6_STAGE2),$(F6_STAGE3))';; \
	  4) p='$(filter-out $(F6_STAGE1) $(F6_STAGE2) $(F6_STAGE3),$(F6_STAGE4))';; esac; \
	  printf '%s\n' $$p | sort -u | awk -v k=$$k '/dt=0.02/ { a++ } /dt=0.01/ { b++ } \
	    END { printf "  stage %d (make -j2 fig6-runs-%d): %d new runs (%d at dt = 0.02, %d at 0.01), %.1f core-hours\n", k, k, a + b, a, b, (3 * a + 6 * b) / 60 }'; done
	@echo "  relaxed tissues: $(words $(sort $(foreach p,$(F6_POINTS),$(word 1,$(subst $(vm_comma), ,$(p)))))) (one per P0)"

# ---- the data behind the figures
F6_SWEEP := $(F6_D)/sweep.tsv
VMPHASE = $(BIN)/vmphase
# $(call f6_dt_files,STEM): STEM.tsv and STEM_dt0.01.tsv
f6_L = $(if $(filter 0.01,$(1)),_dt0.01)
F6_DTS := 0.02 0.01
f6_grid_P0 = $(if $(filter 0.01,$(1)),$(F6C_P0),$(F6_P0))
f6_grid_AB = $(if $(filter 0.01,$(1)),$(F6C_AB),$(F6_AB))
f6_cut_P0 = $(if $(filter 0.01,$(1)),$(F6C_CUT_P0),$(F6_CUT_P0))
f6_f_AB = $(if $(filter 0.01,$(1)),$(F6C_F_AB),$(F6_F_AB))
f6_s5_P0 = $(if $(filter 0.01,$(1)),$(F6C_S5_P0),$(F6_S5_P0))

# the grid and what vmphase finds on it at dt = $(1), in directory $(2); $(3)
# gives the prerequisites (vm_data_deps for the committed data, f6p_deps
# for the preview of a partial sweep), $(4) options of fig6_select.awk
define f6_map_rules
$(2)/grid$(call f6_L,$(1)).tsv: $$(call $(3),$(2)/grid$(call f6_L,$(1)).tsv,$(F6_SWEEP) recipes/fig6_select.awk)
	@mkdir -p $$(@D)
	{ $$(call vm_provenance,Fig. 6 grid at dt = $(1): one row per (P0; ab); N = $(F6_N); window [$(F6_FROM); $(F6_TEND)],recipes/fig6.mk) \
	  && echo '# source: $(F6_SWEEP); t2_count: T2 extrusions in the window; Cv: <C_v> over R in [2; 4], 0 when v < $(VM_V_MIN)' \
	  && echo "# sweep data cksum: $$$$(grep -v '^#' $(F6_SWEEP) | cksum | cut -d' ' -f1)" \
	  && awk -v dt=$(1) -v P0list='$(call f6_grid_P0,$(1))' -v ablist='$(call f6_grid_AB,$(1))' $(4) -f recipes/fig6_select.awk $(F6_SWEEP); } > $$@.tmp
	mv $$@.tmp $$@
$(2)/states$(call f6_L,$(1)).tsv: $$(call $(3),$(2)/states$(call f6_L,$(1)).tsv,$(2)/grid$(call f6_L,$(1)).tsv $$(VMPHASE))
	@mkdir -p $$(@D)
	{ $$(call vm_provenance,Fig. 6 states at dt = $(1) (bin/vmphase states),recipes/fig6.mk) \
	  && $$(VMPHASE) states $(2)/grid$(call f6_L,$(1)).tsv ref=$(2)/grid$(call f6_L,$(1)).tsv $(F6_RULES); } > $$@.tmp
	mv $$@.tmp $$@
$(2)/lines$(call f6_L,$(1)).tsv: $$(call $(3),$(2)/lines$(call f6_L,$(1)).tsv,$(2)/grid$(call f6_L,$(1)).tsv $$(VMPHASE))
	@mkdir -p $$(@D)
	{ $$(call vm_provenance,Fig. 6 boundaries at dt = $(1) (bin/vmphase lines: IN SP L G),recipes/fig6.mk) \
	  && $$(VMPHASE) lines $(2)/grid$(call f6_L,$(1)).tsv ref=$(2)/grid$(call f6_L,$(1)).tsv $(F6_RULES); } > $$@.tmp
	mv $$@.tmp $$@
$(2)/triple$(call f6_L,$(1)).tsv: $$(call $(3),$(2)/triple$(call f6_L,$(1)).tsv,$(2)/grid$(call f6_L,$(1)).tsv $$(VMPHASE))
	@mkdir -p $$(@D)
	{ $$(call vm_provenance,Fig. 6 triple points at dt = $(1) (bin/vmphase triple),recipes/fig6.mk) \
	  && $$(VMPHASE) triple $(2)/grid$(call f6_L,$(1)).tsv ref=$(2)/grid$(call f6_L,$(1)).tsv $(F6_RULES); } > $$@.tmp
	mv $$@.tmp $$@
endef
define f6_dt_rules
# the cut and the P0 = 2 line at dt = $(1), in directory $(2); $(3) and $(4)
# as for f6_map_rules
$(2)/cut$(call f6_L,$(1)).tsv: $$(call $(3),$(2)/cut$(call f6_L,$(1)).tsv,$(F6_SWEEP) recipes/fig6_select.awk)
	@mkdir -p $$(@D)
	{ $$(call vm_provenance,Fig. 6(g) at dt = $(1): the cut at ab = $(F6_CUT_AB) against P0; N = $(F6_N),recipes/fig6.mk) \
	  && awk -v dt=$(1) -v P0list='$(call f6_cut_P0,$(1))' -v ablist='$(F6_CUT_AB)' $(4) -f recipes/fig6_select.awk $(F6_SWEEP); } > $$@.tmp
	mv $$@.tmp $$@
$(2)/lineP02$(call f6_L,$(1)).tsv: $$(call $(3),$(2)/lineP02$(call f6_L,$(1)).tsv,$(F6_SWEEP) $(2)/grid$(call f6_L,$(1)).tsv recipes/fig6_select.awk $$(VMPHASE))
	@mkdir -p $$(@D)
	{ $$(call vm_provenance,Fig. 6(f) at dt = $(1): P0 = $(F6_F_P0) against ab; states by vmphase $(F6_RULES); N = $(F6_N),recipes/fig6.mk) \
	  && awk -v dt=$(1) -v P0list='$(F6_F_P0)' -v ablist='$(call f6_f_AB,$(1))' $(4) -f recipes/fig6_select.awk $(F6_SWEEP) \
	     | $$(VMPHASE) states - ref=$(2)/grid$(call f6_L,$(1)).tsv $(F6_RULES); } > $$@.tmp
	mv $$@.tmp $$@
# the cut's states and lines (dev_ref from the grid of the same dt)
$(2)/cut_states$(call f6_L,$(1)).tsv: $$(call $(3),$(2)/cut_states$(call f6_L,$(1)).tsv,$(2)/cut$(call f6_L,$(1)).tsv $(2)/grid$(call f6_L,$(1)).tsv $$(VMPHASE))
	@mkdir -p $$(@D)
	{ $$(call vm_provenance,Fig. 6(g) states at dt = $(1) (bin/vmphase states),recipes/fig6.mk) \
	  && $$(VMPHASE) states $(2)/cut$(call f6_L,$(1)).tsv ref=$(2)/grid$(call f6_L,$(1)).tsv $(F6_RULES); } > $$@.tmp
	mv $$@.tmp $$@
$(2)/cut_lines$(call f6_L,$(1)).tsv: $$(call $(3),$(2)/cut_lines$(call f6_L,$(1)).tsv,$(2)/cut$(call f6_L,$(1)).tsv $(2)/grid$(call f6_L,$(1)).tsv $$(VMPHASE))
	@mkdir -p $$(@D)
	{ $$(call vm_provenance,Fig. 6(g) P0^L and P0^G on the cut at dt = $(1) (bin/vmphase lines),recipes/fig6.mk) \
	  && $$(VMPHASE) lines $(2)/cut$(call f6_L,$(1)).tsv ref=$(2)/grid$(call f6_L,$(1)).tsv $(F6_RULES); } > $$@.tmp
	mv $$@.tmp $$@
# C_v(R) and l_v at P0 = 2 (panel f)
$(2)/cvP02$(call f6_L,$(1)).tsv: $$(call $(3),$(2)/cvP02$(call f6_L,$(1)).tsv,$(foreach ab,$(call f6_f_AB,$(1)),$(call f6_corr,$(F6_F_P0),$(ab),$(1),corr)) recipes/fig6_cv.sh)
	@mkdir -p $$(@D)
	{ $$(call vm_provenance,Fig. 6(f) at dt = $(1): C_v(R) at P0 = $(F6_F_P0) (vmanalyze corr from=$(F6_FROM)); N = $(F6_N),recipes/fig6.mk) \
	  && sh recipes/fig6_cv.sh curves ab $(foreach ab,$(call f6_f_AB,$(1)),$(ab)=$(call f6_corr,$(F6_F_P0),$(ab),$(1),corr)); } > $$@.tmp
	mv $$@.tmp $$@
$(2)/lvP02$(call f6_L,$(1)).tsv: $$(call $(3),$(2)/lvP02$(call f6_L,$(1)).tsv,$(foreach ab,$(call f6_f_AB,$(1)),$(call f6_corr,$(F6_F_P0),$(ab),$(1),corrsum)) $(2)/lineP02$(call f6_L,$(1)).tsv recipes/fig6_cv.sh)
	@mkdir -p $$(@D)
	{ $$(call vm_provenance,Fig. 6(f) inset at dt = $(1): l_v = first zero of C_v at P0 = $(F6_F_P0); state from lineP02$(call f6_L,$(1)).tsv; N = $(F6_N),recipes/fig6.mk) \
	  && sh recipes/fig6_cv.sh lengths ab $(foreach ab,$(call f6_f_AB,$(1)),$(ab)=$(call f6_corr,$(F6_F_P0),$(ab),$(1),corrsum)) \
	     | awk -F'\t' -v OFS='\t' 'FNR == NR { if (/^#/) next; if (!h) { for (i = 1; i <= NF; i++) c[$$$$i] = i; h = 1; next } \
	         st[$$$$c["alpha_beta"] + 0] = $$$$c["state_name"]; next } \
	         /^#/ { print; next } !g { print $$$$1, "ab_minus_1", $$$$2, $$$$3, $$$$4, $$$$5, $$$$6, "state_name"; g = 1; next } \
	         { print $$$$1, $$$$1 - 1, $$$$2, $$$$3, $$$$4, $$$$5, $$$$6, ($$$$1 + 0 in st) ? st[$$$$1 + 0] : "none" }' \
	         $(2)/lineP02$(call f6_L,$(1)).tsv -; } > $$@.tmp
	mv $$@.tmp $$@
$(2)/lvfit$(call f6_L,$(1)).tsv: $$(call $(3),$(2)/lvfit$(call f6_L,$(1)).tsv,$(2)/lvP02$(call f6_L,$(1)).tsv $$(VMPHASE))
	@mkdir -p $$(@D)
	{ $$(call vm_provenance,Fig. 6(f) inset at dt = $(1): l_v = A (ab - 1)^p fitted over the liquid points at P0 = $(F6_F_P0),recipes/fig6.mk) \
	  && awk -F'\t' '/^#/ { next } !h { for (i = 1; i <= NF; i++) if ($$$$i == "state_name") c = i; h = 1; print; next } $$$$c == "liquid"' \
	       $(2)/lvP02$(call f6_L,$(1)).tsv | $$(VMPHASE) powerlaw - x=ab_minus_1 y=l_v; } > $$@.tmp
	mv $$@.tmp $$@
endef
# C_v(R) at ab = 2 (S5 c) at dt = $(1)
define f6_s5_rules
$(FS5_D)/cvab2$(call f6_L,$(1)).tsv: $$(call vm_data_deps,$(FS5_D)/cvab2$(call f6_L,$(1)).tsv,$(foreach p,$(call f6_s5_P0,$(1)),$(call f6_corr,$(p),$(F6_S5_AB),$(1),corr)) recipes/fig6_cv.sh)
	@mkdir -p $$(@D)
	{ $$(call vm_provenance,Fig. S5(c) at dt = $(1): C_v(R) at ab = $(F6_S5_AB) for several P0 (vmanalyze corr from=$(F6_FROM)); N = $(F6_N),recipes/fig6.mk) \
	  && sh recipes/fig6_cv.sh curves P0 $(foreach p,$(call f6_s5_P0,$(1)),$(p)=$(call f6_corr,$(p),$(F6_S5_AB),$(1),corr)); } > $$@.tmp
	mv $$@.tmp $$@
endef
$(foreach dt,$(F6_DTS),$(eval $(call f6_map_rules,$(dt),$(F6_D),vm_data_deps)))
$(foreach dt,$(F6_DTS),$(eval $(call f6_dt_rules,$(dt),$(F6_D),vm_data_deps)))
$(foreach dt,$(F6_DTS),$(eval $(call f6_s5_rules,$(dt))))

# A second reading of the dt = 0.02 diagram, labelled as such and never in
# place of the rule fixed before the runs: the liquid rule's reference, the
# deep solid's <|dev sigma_el|>, taken from the dt = 0.01 grid (converged,
# section "Time step") instead of the dt = 0.02 one, whose deep solid is a
# spuriously over-stressed soft solid at that step.  dev_ref is interpolated
# in alpha beta between the dt = 0.01 rows, and unknown (state none) below
# their smallest alpha beta.  Files *_ref0.01.tsv; keys fig6_ref0.01_dt0.02_*.
F6_REF2 := $(F6_D)/grid_dt0.01.tsv
define f6_ref2_rule
$(F6_D)/$(1)_ref0.01.tsv: $$(call vm_data_deps,$(F6_D)/$(1)_ref0.01.tsv,$(F6_D)/$(2).tsv $(F6_REF2) $$(VMPHASE))
	@mkdir -p $$(@D)
	{ $$(call vm_provenance,Fig. 6 second reading at dt = 0.02: vmphase $(3) of $(2).tsv with dev_ref from the dt = 0.01 grid,recipes/fig6.mk) \
	  && $$(VMPHASE) $(3) $(F6_D)/$(2).tsv ref=$(F6_REF2) $(F6_RULES); } > $$@.tmp
	mv $$@.tmp $$@
endef
F6_REF2_FILES := states:grid:states lines:grid:lines triple:grid:triple cut_states:cut:states cut_lines:cut:lines
$(foreach f,$(F6_REF2_FILES),$(eval $(call f6_ref2_rule,$(word 1,$(subst :, ,$(f))),$(word 2,$(subst :, ,$(f))),$(word 3,$(subst :, ,$(f))))))
F6_REF2_DATA := $(foreach f,$(F6_REF2_FILES),$(F6_D)/$(word 1,$(subst :, ,$(f)))_ref0.01.tsv)

# ---- the preview of a partial sweep (make fig6-preview): the maps (a-e) at
# both steps from the runs made so far (the points not made are blank, the
# lines are vmphase's on the points made), in DATA_DIR/fig6/preview/, and
# FIG_DIR/fig6_preview; panels (f) and (g) too once the sweep's stage 3 (the
# cut and the lines, with their velocity correlations) has all its rows
# here (F6P_ROW3), their states judged against the preview grid's deep
# solid.
F6P_D := $(F6_D)/preview
# Committed like the rest, but remade when the sweep's rows change: each
# preview grid records the checksum of the sweep's data lines, and a
# preview file's prerequisites count when it is missing, under FORCE=1, or
# when that checksum differs from the sweep's (so a fresh clone's make paper
# rewrites nothing)
f6p_cksum = $(firstword $(shell grep -v '^\#' $(1) 2>/dev/null | cksum))
F6P_STALE := $(if $(wildcard $(F6_SWEEP)),$(filter-out $(call f6p_cksum,$(F6_SWEEP)),$(or $(firstword $(shell \
    sed -n 's/^\# sweep data cksum: //p' $(F6P_D)/grid.tsv 2>/dev/null)),none)))
# The sweep's TSV itself is never a prerequisite of the preview (it is read,
# and its content compared): a partial sweep whose rows are stale would
# otherwise make a preview, or make paper, simulate the missing runs.
f6p_deps = $(filter-out $(F6_SWEEP),$(if $(or $(F6P_STALE),$(filter 1,$(FORCE))),vm-force $(2),$(if $(wildcard $(1)),,$(2))))
$(foreach dt,$(F6_DTS),$(eval $(call f6_map_rules,$(dt),$(F6P_D),f6p_deps,-v made_only=1)))
F6P_DATA := $(foreach k,grid states lines triple,$(foreach dt,$(F6_DTS),$(F6P_D)/$(k)$(call f6_L,$(dt)).tsv))
.PHONY: fig6-preview
fig6-preview: $(FIG_DIR)/fig6_preview.pdf $(FIG_DIR)/fig6_preview.png
$(FIG_DIR)/fig6_preview.pdf $(FIG_DIR)/fig6_preview.png: $(FIG_DIR)/fig6_preview.%: $(F6P_DATA) recipes/fig6.gp recipes/style.gp
	$(call vm_plot,recipes/fig6.gp,$(basename $@),$*,$(F6P_D),preview=1; row3=$(if $(F6P_ROW3),1,0))
# the states of one set of points compared between the steps
# (fig6_dtcompare.awk): 1 directory, 2 tag, 3 file stem (states, cut_states, lineP02)
f6_dtcmp = awk -v tag=$(2) -f recipes/fig6_dtcompare.awk $(1)/$(3).tsv $(1)/$(3)_dt0.01.tsv
# the sweep's runs, made and failed: keys fig6<tag>_runs_total/_ok/_failed (1: the sweep's TSV, 2: tag)
f6_runs_count = awk -F'\t' -v OFS='\t' '/^\#/ { next } !h { for (i = 1; i <= NF; i++) if ($$i == "run_ok") c = i; h = 1; next } \
    { n++ } $$c == 1 { ok++ } $$c == 0 { bad++ } \
    END { print "fig6$(2)_runs_total", n + 0; print "fig6$(2)_runs_ok", ok + 0; print "fig6$(2)_runs_failed", bad + 0 }' $(1)
# the report's numbers of the preview: keys fig6preview_dt0.02_... (fig6_values.awk)
$(F6P_D)/values.tsv: $(call f6p_deps,$(F6P_D)/values.tsv,$(F6P_DATA) recipes/fig6_values.awk recipes/fig6_dtcompare.awk)
	{ $(call vm_provenance,Fig. 6 preview: numbers of the partial sweep for the report (recipes/fig6_values.awk; states lines triple$(if $(F6P_ROW3), and the cut and l_v fit of stage 3, only)),recipes/fig6.mk) \
	  && { $(call f6_runs_count,$(F6_SWEEP),preview); \
	  for dt in $(F6_DTS); do L=$$([ $$dt = 0.01 ] && echo _dt0.01); \
	    awk -v dt=$$dt -v P0G=3.81 -v tag=preview -f recipes/fig6_values.awk \
	      part=states $(F6P_D)/states$$L.tsv part=lines $(F6P_D)/lines$$L.tsv part=triple $(F6P_D)/triple$$L.tsv \
	      $(if $(F6P_ROW3),part=cut $(F6P_D)/cut_states$$L.tsv part=cutlines $(F6P_D)/cut_lines$$L.tsv part=fit $(F6P_D)/lvfit$$L.tsv, \
	      | grep -v '_\(cut\|lv\)_'); \
	  done; $(call f6_dtcmp,$(F6P_D),preview,states); \
	  $(if $(F6P_ROW3),$(call f6_dtcmp,$(F6P_D),preview_cut,cut_states); $(call f6_dtcmp,$(F6P_D),preview_lineP02,lineP02);) \
	  } | LC_ALL=C sort; } > $@.tmp
	mv $@.tmp $@

f6_files = $(foreach dt,$(F6_DTS),$(F6_D)/$(1)$(call f6_L,$(dt)).tsv)
F6_REP_STATES := $(foreach r,$(F6_REP),$(word 1,$(subst :, ,$(r))))
f6_rep_P0 = $(word 2,$(subst :, ,$(filter $(1):%,$(F6_REP))))
f6_rep_ab = $(word 3,$(subst :, ,$(filter $(1):%,$(F6_REP))))
f6_rep_run = $(call f6_run,$(call f6_rep_P0,$(1)),$(call f6_rep_ab,$(1)),$(2))

# The recipes of the per-run files, shared by their rules and by the run's
# own recipe (fig6_AFTER_RUN): $(call f6_snap_sh,STATE,OUT),
# $(call f6_field_sh,STATE,OUT), $(call f6_corr_sh,RUN,OUT,corr|corrsum);
# shell text for a shell under set -e
f6_snap_sh = $(call vm_if_failed,$(call f6_rep_run,$(1),0.02),$(2),echo "vmanalyze snapshot $(call f6_rep_run,$(1),0.02) frame=-1 > $(2)"; \
    { $(call vm_provenance,Fig. 1(c): cells of the last frame at the $(1) point (P0 = $(call f6_rep_P0,$(1)); ab = $(call f6_rep_ab,$(1)); dt = 0.02),recipes/fig6.mk,$(2)); \
      $(VMANALYZE) snapshot $(call f6_rep_run,$(1),0.02) frame=-1; } > $(2).$$$$.tmp; mv $(2).$$$$.tmp $(2))
f6_field_sh = $(call vm_if_failed,$(call f6_rep_run,$(1),0.02),$(2),echo "vmanalyze field $(call f6_rep_run,$(1),0.02) frame=-1 velocities=frames nx=$(F6_GRIDN) ny=$(F6_GRIDN) > $(2)"; \
    { $(call vm_provenance,Fig. 1(c): coarse-grained velocity of the last frame at the $(1) point (dt = 0.02),recipes/fig6.mk,$(2)); \
      $(VMANALYZE) field $(call f6_rep_run,$(1),0.02) frame=-1 velocities=frames nx=$(F6_GRIDN) ny=$(F6_GRIDN); } > $(2).$$$$.tmp; \
    mv $(2).$$$$.tmp $(2))
f6_corr_sh = $(call vm_if_failed,$(1),$(2),echo "vmanalyze corr $(1) from=$(F6_FROM) velocities=frames$(if $(filter corrsum,$(3)), summary=1) > $(2)"; \
      $(VMANALYZE) corr $(1) from=$(F6_FROM) velocities=frames$(if $(filter corrsum,$(3)), summary=1) > $(2).$$$$.tmp; \
    mv $(2).$$$$.tmp $(2))
# $(call f6_file_sh,FILE,RUN): the recipe of one of f6_run_files
f6_file_sh = $(if $(filter %.corr.tsv,$(1)),$(call f6_corr_sh,$(2),$(1),corr),$(if $(filter %.corrsum.tsv,$(1)),$(call \
    f6_corr_sh,$(2),$(1),corrsum),$(if $(filter $(F1_D)/snap_%,$(1)),$(call f6_snap_sh,$(patsubst \
    $(F1_D)/snap_%.tsv,%,$(1)),$(1)),$(call f6_field_sh,$(patsubst $(F1_D)/field_%.tsv,%,$(1)),$(1)))))

# Fig. 1(c): the last frame at each representative point (dt = 0.02).  The
# rules do nothing when the run's own recipe has made the file (newer than
# its prerequisites: vm_up_to_date)
F1_D := $(DATA_DIR)/fig1
F6_SNAPS := $(foreach s,$(F6_REP_STATES),$(F1_D)/snap_$(s).tsv)
F6_FIELDS := $(foreach s,$(F6_REP_STATES),$(F1_D)/field_$(s).tsv)
# a file of a stale kept row (fig6_STALE: made for other arguments) is remade with it
f6_stale_force = $(if $(filter $(1),$(fig6_STALE)),vm-force)
$(F6_SNAPS): $(F1_D)/snap_%.tsv: $$(call vm_data_deps,$$@,$$(call vm_sw_made,$$(call f6_rep_run,$$*,0.02)) $(VMANALYZE)) \
    $$(call f6_stale_force,$$(basename $$(notdir $$(call f6_rep_run,$$*,0.02))))
	@mkdir -p $(@D)
	@if $(vm_up_to_date); then :; else set -e; $(call f6_snap_sh,$*,$@); fi
$(F6_FIELDS): $(F1_D)/field_%.tsv: $$(call vm_data_deps,$$@,$$(call vm_sw_made,$$(call f6_rep_run,$$*,0.02)) $(VMANALYZE)) \
    $$(call f6_stale_force,$$(basename $$(notdir $$(call f6_rep_run,$$*,0.02))))
	@mkdir -p $(@D)
	@if $(vm_up_to_date); then :; else set -e; $(call f6_field_sh,$*,$@); fi

# the per-run velocity correlations (f6_corr): the runs of panel (f), S5(c)
# and the representative points, both steps
F6_CORR_STEMS := $(sort $(foreach dt,$(F6_DTS),$(foreach ab,$(call f6_f_AB,$(dt)),P0$(F6_F_P0)_ab$(ab)_dt$(dt)) \
    $(foreach p,$(call f6_s5_P0,$(dt)),P0$(p)_ab$(F6_S5_AB)_dt$(dt)) \
    $(foreach s,$(F6_REP_STATES),P0$(call f6_rep_P0,$(s))_ab$(call f6_rep_ab,$(s))_dt$(dt))))
F6_CORR := $(foreach k,corr corrsum,$(F6_CORR_STEMS:%=$(fig6_KEEP_DIR)/%.$(k).tsv))
$(F6_CORR): $(fig6_KEEP_DIR)/%.tsv: $$(call vm_data_deps,$$@,$$(call vm_sw_made,$(RUN_DIR)/fig6/$$(basename $$*).h5) $(VMANALYZE)) \
    $$(call f6_stale_force,$$(basename $$*))
	@mkdir -p $(@D)
	@if $(vm_up_to_date); then :; else set -e; $(call f6_corr_sh,$(RUN_DIR)/fig6/$(basename $*).h5,$@,$(patsubst .%,%,$(suffix $*))); fi

# The stages of fig6-runs: each makes its runs' kept rows, and the per-run
# files of those runs that the figures need (velocity correlations, Fig.
# 1(c)), so that a stage's products can be committed and its runs dropped.
f6_stage_stems = $(foreach p,$(1),$(call f6_pt_stem,$(p)))
# the per-run files of the run STEM other than its row (may be none)
f6_run_files = $(filter $(F6_CORR),$(fig6_KEEP_DIR)/$(1).corr.tsv $(fig6_KEEP_DIR)/$(1).corrsum.tsv) \
    $(foreach s,$(F6_REP_STATES),$(if $(filter P0$(call f6_rep_P0,$(s))_ab$(call f6_rep_ab,$(s))_dt0.02,$(1)),$(F1_D)/snap_$(s).tsv $(F1_D)/field_$(s).tsv))
f6_stage = $(foreach st,$(call f6_stage_stems,$(1)),$(fig6_KEEP_DIR)/$(st).row $(call f6_run_files,$(st)))
# ... written by the run's own recipe as soon as the run ends, as its row is
# (sweep.mk, "Kept rows are written by the run's own recipe"); their rules
# then find them up to date (except under FORCE=1 or for a stale row, when
# they write them a second time, the same numbers)
fig6_AFTER_RUN = $(if $(strip $(call f6_run_files,$(2))),@set -e; mkdir -p $(fig6_KEEP_DIR) $(F1_D); \
    $(foreach f,$(call f6_run_files,$(2)),$(call f6_file_sh,$(f),$(1));))
.PHONY: fig6-runs-1 fig6-runs-2 fig6-runs-3 fig6-runs-4 print-fig6-cost
fig6-runs-1: $(call f6_stage,$(F6_STAGE1))
# stage 2 runs the active rows first, where the step matters (the grid
# order of the TSV stays that of F6_STAGE2)
F6C_AB_RUN_ORDER := $(filter $(F6C_AB),2 1.5 2.5 1.25 1.75 3 1 0.5) $(filter-out 2 1.5 2.5 1.25 1.75 3 1 0.5,$(F6C_AB))
fig6-runs-2: $(call f6_stage,$(call f6_pts,$(F6C_P0),$(F6C_AB_RUN_ORDER),0.01))
fig6-runs-3: $(call f6_stage,$(F6_STAGE3))
# stage 4 runs first the rows of new ab near the isotropic-nematic line and
# the paper's triple point (1.7, 1.0), then the rest (the same runs)
F6_AB_RUN_ORDER4 := $(filter $(F6_AB),1.25 0.75 1.75 2.25 0.25 2.75) $(filter-out 1.25 0.75 1.75 2.25 0.25 2.75,$(F6_AB))
fig6-runs-4: $(call f6_stage,$(call f6_pts,$(F6_P0),$(F6_AB_RUN_ORDER4),0.02))
# all of them (fig6-runs of recipes/sweep.mk makes the rows)
fig6-runs: $(F6_CORR) $(F6_SNAPS) $(F6_FIELDS)
# fig6-partial (recipes/sweep.mk) also makes the per-run files of the runs
# made so far on this machine
fig6-partial: $(foreach st,$(F6_CORR_STEMS),$(if $(wildcard $(RUN_DIR)/fig6/$(st).h5 $(RUN_DIR)/fig6/$(st).h5.failed),$(filter \
    $(fig6_KEEP_DIR)/$(st).%,$(F6_CORR)))) $(foreach s,$(F6_REP_STATES),$(if $(wildcard $(call f6_rep_run,$(s),0.02)),$(F1_D)/snap_$(s).tsv $(F1_D)/field_$(s).tsv))

# the preview's panels (f) and (g) (see "the preview of a partial sweep"),
# here because they need the per-run files of the stages, defined above
F6P_ROW3 := $(if $(strip $(foreach st,$(call f6_stage_stems,$(F6_STAGE3)),$(if $(wildcard \
    $(fig6_KEEP_DIR)/$(st).row),,x)$(foreach f,$(call f6_run_files,$(st)),$(if $(wildcard $(f)),,x)))),,1)
ifeq ($(F6P_ROW3),1)
  $(foreach dt,$(F6_DTS),$(eval $(call f6_dt_rules,$(dt),$(F6P_D),f6p_deps,-v made_only=1)))
  F6P_ROW3_DATA := $(foreach k,cut_states cut_lines lineP02 cvP02 lvP02 lvfit,$(foreach dt,$(F6_DTS),$(F6P_D)/$(k)$(call f6_L,$(dt)).tsv))
  $(FIG_DIR)/fig6_preview.pdf $(FIG_DIR)/fig6_preview.png: $(F6P_ROW3_DATA)
  $(F6P_D)/values.tsv: $(call f6p_deps,$(F6P_D)/values.tsv,$(F6P_ROW3_DATA)) \
      $(if $(wildcard $(F6P_D)/values.tsv),$(if $(shell grep -s '_cut_' $(F6P_D)/values.tsv),,vm-force $(F6P_ROW3_DATA)))
endif

# Table I: the representative points at both steps
T1_D := $(DATA_DIR)/table1
T1_TSV := $(T1_D)/table1.tsv
T1_LV := $(T1_D)/lv.tsv
f6_rep_corr = $(call f6_corr,$(call f6_rep_P0,$(1)),$(call f6_rep_ab,$(1)),$(2),$(3))
$(T1_LV): $(call vm_data_deps,$(T1_LV),$(foreach dt,$(F6_DTS),$(foreach s,$(F6_REP_STATES),$(call f6_rep_corr,$(s),$(dt),corrsum))) recipes/fig6_cv.sh)
	@mkdir -p $(@D)
	{ $(call vm_provenance,Table I: l_v at the representative points (vmanalyze corr summary=1),recipes/fig6.mk) \
	  $(foreach dt,$(F6_DTS),&& sh recipes/fig6_cv.sh lengths point \
	      $(foreach s,$(F6_REP_STATES),$(s)=$(call f6_rep_corr,$(s),$(dt),corrsum)) \
	      | awk -F'\t' -v OFS='\t' -v dt=$(dt) -v first=$(if $(filter 0.02,$(dt)),1) \
	          '/^#/ { print; next } !h { h = 1; if (first) print "dt", $$0; next } { print dt, $$0 }'); } > $@.tmp
	mv $@.tmp $@
$(T1_TSV): $(call vm_data_deps,$(T1_TSV),$(call f6_files,states) $(T1_LV) recipes/table1.awk)
	@mkdir -p $(@D)
	{ $(call vm_provenance,Table I: per state the measured <T>; <|dev sigma_el|>; l_v at its representative point; both dt,recipes/fig6.mk) \
	  && echo '# representative points (state:P0:ab): $(F6_REP); rules: $(F6_RULES)' \
	  && awk -v rep='$(F6_REP)' -v T_min=$(VM_T_MIN) -v dev_frac=$(VM_DEV_FRAC) -v v_min=$(VM_V_MIN) -f recipes/table1.awk \
	       dt=0.02 $(F6_D)/states.tsv dt=0.01 $(F6_D)/states_dt0.01.tsv lv=1 $(T1_LV); } > $@.tmp
	mv $@.tmp $@

# Table I's numbers for the report: key table1_<state>_dt<dt>_<column>
T1_VALUES := $(T1_D)/values.tsv
$(T1_VALUES): $(call vm_data_deps,$(T1_VALUES),$(T1_TSV))
	@mkdir -p $(@D)
	{ $(call vm_provenance,Table I: its numbers for the report (keys table1_STATE_dtDT_COLUMN),recipes/fig6.mk) \
	  && awk -F'\t' -v OFS='\t' '/^#/ { next } !h { for (i = 1; i <= NF; i++) c[i] = $$i; n = NF; h = 1; next } \
	       { for (i = 3; i <= n; i++) print "table1_" $$1 "_dt" $$2 "_" c[i], $$i }' $(T1_TSV) | LC_ALL=C sort; } > $@.tmp
	mv $@.tmp $@

# (with the runs' count, the states' changes between the steps
# (fig6_dtcompare.awk) and the second reading with the dt = 0.01 reference)
$(F6_D)/values.tsv: $(call vm_data_deps,$(F6_D)/values.tsv,$(F6_SWEEP) $(call f6_files,states) $(call f6_files,lines) $(call f6_files,triple) \
    $(call f6_files,cut_states) $(call f6_files,cut_lines) $(call f6_files,lvfit) $(call f6_files,lineP02) $(F6_REF2_DATA) \
    recipes/fig6_values.awk recipes/fig6_dtcompare.awk)
	@mkdir -p $(@D)
	{ $(call vm_provenance,Fig. 6: numbers for the report (recipes/fig6_values.awk; fig6_dtcompare.awk),recipes/fig6.mk) \
	  && { $(call f6_runs_count,$(F6_SWEEP),); \
	  for dt in $(F6_DTS); do L=$$([ $$dt = 0.01 ] && echo _dt0.01); \
	    awk -v dt=$$dt -v P0G=3.81 -f recipes/fig6_values.awk \
	      part=states $(F6_D)/states$$L.tsv part=lines $(F6_D)/lines$$L.tsv part=triple $(F6_D)/triple$$L.tsv \
	      part=cut $(F6_D)/cut_states$$L.tsv part=cutlines $(F6_D)/cut_lines$$L.tsv part=fit $(F6_D)/lvfit$$L.tsv; \
	  done; awk -v dt=0.02 -v P0G=3.81 -v tag=_ref0.01 -f recipes/fig6_values.awk \
	      part=states $(F6_D)/states_ref0.01.tsv part=lines $(F6_D)/lines_ref0.01.tsv part=triple $(F6_D)/triple_ref0.01.tsv \
	      part=cut $(F6_D)/cut_states_ref0.01.tsv part=cutlines $(F6_D)/cut_lines_ref0.01.tsv | grep -v '_lv_'; \
	  $(call f6_dtcmp,$(F6_D),,states); $(call f6_dtcmp,$(F6_D),_cut,cut_states); $(call f6_dtcmp,$(F6_D),_lineP02,lineP02); \
	  } | LC_ALL=C sort; } > $@.tmp
	mv $@.tmp $@

F6_GRIDS := $(call f6_files,grid) $(call f6_files,states) $(call f6_files,lines) $(call f6_files,triple)
F6_CUTS := $(call f6_files,cut) $(call f6_files,cut_states) $(call f6_files,cut_lines)
F6_FPAN := $(call f6_files,lineP02) $(call f6_files,cvP02) $(call f6_files,lvP02) $(call f6_files,lvfit)
fig6_DATA := $(F6_SWEEP) $(F6_GRIDS) $(F6_CUTS) $(F6_FPAN) $(F6_REF2_DATA) $(F6_D)/values.tsv
fig1_DATA := $(call f6_files,states) $(call f6_files,lines) $(call f6_files,triple) $(F6_SNAPS) $(F6_FIELDS)
table1_DATA := $(T1_LV) $(T1_TSV) $(T1_VALUES)
figS5_DATA := $(call f6_files,states) $(call f6_files,lines) $(foreach dt,$(F6_DTS),$(FS5_D)/cvab2$(call f6_L,$(dt)).tsv)
fig6_TOL :=
fig1_TOL :=
table1_TOL :=
figS5_TOL :=

# 1 at SCALE=paper until the sweep's TSV exists and is complete: a TSV of
# `make fig6-partial` (its '# partial:' line, recipes/sweep.mk) is not, and
# the figures' other TSVs would need the runs still missing (see the plots below)
F6_PENDING := $(if $(filter paper,$(SCALE)),$(if $(wildcard $(F6_SWEEP)),$(shell grep -q '^# partial:' $(F6_SWEEP) && echo 1),1))
# the report quotes the final numbers once the sweep is complete, and the
# preview's (keys fig6preview_*, and its figure) while it is partial
ifeq ($(SCALE),paper)
  ifneq ($(F6_PENDING),1)
    PAPER_VALUES += $(F6_D)/values.tsv $(T1_VALUES)
  else
    PAPER_VALUES += $(F6P_D)/values.tsv
    paper/report.md: $(FIG_DIR)/fig6_preview.png
  endif
endif
.PHONY: fig6 fig1 table1 figS5 fig6-data fig1-data table1-data figS5-data
fig6-data: $(fig6_DATA)
fig1-data: $(fig1_DATA)
table1-data: $(table1_DATA)
figS5-data: $(figS5_DATA)
fig6: $(FIG_DIR)/fig6.pdf $(FIG_DIR)/fig6.png
fig1: $(FIG_DIR)/fig1.pdf $(FIG_DIR)/fig1.png
table1: $(FIG_DIR)/table1.pdf $(FIG_DIR)/table1.png $(if $(F6_PENDING),,$(T1_TSV))
figS5: $(FIG_DIR)/figS5.pdf $(FIG_DIR)/figS5.png

# ---- the plots.  At SCALE=paper before the sweep's data is complete (its TSV
# is made by `make fig6-runs` then `make fig6-data`, or `make fig6-partial`
# for the runs made so far), each figure is a page that says so and draws
# nothing else (recipes/fig6_pending.gp), so that `make figures` and
# `make paper` still work; the make prints the same note.
f6_pending_note = @echo "$(1): the paper-scale data is not made yet ($(F6_SWEEP) is missing or partial): make -j2 fig6-runs (make print-fig6-cost), then rm $(F6_SWEEP) and make $(1)-data; drawing a page that says so" >&2
define f6_plot_rules
ifeq ($(F6_PENDING),1)
$(FIG_DIR)/$(1).pdf: recipes/fig6_pending.gp
	$$(call f6_pending_note,$(1))
	@mkdir -p $$(@D) && TZ=UTC $(GNUPLOT) -e "fmt='pdf'; out='$$@.tmp'; what='$(1)'; sweep='$(F6_SWEEP)'" recipes/fig6_pending.gp \
	  && $$(VM_PDF_FIXDATE) $$@.tmp && mv $$@.tmp $$@
$(FIG_DIR)/$(1).png: recipes/fig6_pending.gp
	$$(call f6_pending_note,$(1))
	@mkdir -p $$(@D) && TZ=UTC $(GNUPLOT) -e "fmt='png'; out='$$@.tmp'; what='$(1)'; sweep='$(F6_SWEEP)'" recipes/fig6_pending.gp && mv $$@.tmp $$@
else
$(FIG_DIR)/$(1).pdf: $($(1)_DATA) recipes/$(1).gp recipes/style.gp
	$$(call vm_plot,recipes/$(1).gp,$$(basename $$@),pdf,$(F6_D))
$(FIG_DIR)/$(1).png: $($(1)_DATA) recipes/$(1).gp recipes/style.gp
	$$(call vm_plot,recipes/$(1).gp,$$(basename $$@),png,$(F6_D))
endif
endef
$(foreach f,fig6 fig1 table1 figS5,$(eval $(call f6_plot_rules,$(f))))
