# recipes/fig2.mk - Figure 2: the mean-field isotropic-nematic transition.
#
# Panels
#   (a) schematic: active force on the vertices of one cell with extensile
#       nematic stress (computed here as f_i = -sigma_J . dA_J/dr_i for a
#       regular hexagon, sigma_J = alpha Q_J, alpha < 0, neighbours without Q)
#   (b) schematic: the uniform stretch of the hexagonal tissue, drawn at the
#       mean-field solution for m = -1, ab = 2 (lambda_x from the data)
#   (c) q and s versus ab = alpha beta for m = -1
#   (d) the same for m = +1
#   (a) and (b) are simple gnuplot drawings, not reproductions of the
#   paper's artwork.
#
# Parameters: alpha = beta = -sqrt(ab), Kp = 0.1, P0 = -0.5, Ka = A0 = 1,
#   m = -1 and m = +1; regular flat-top hexagon with its area held at A0
#   (src/meanfield/meanfield.h says what is solved and why).
#   Grid: ab = 0, 0.01, ..., 3 (SCALE=paper); ab = 0, 0.1, ..., 3 (SCALE=quick).
#
# The paper's claims checked (Sec. III A, Appendix A)
#   - 2 q^2 = ab + m on the nematic branch;
#   - a pitchfork at ab = -m: q = 0 for ab < 1 when m = -1; q > 0 at every
#     ab >= 0 when m = +1;
#   - cells elongate with the order (s > 0 exactly where q > 0, rising with ab).
#   data/fig2/summary.tsv holds the numbers the report quotes.
#
# Time: instantaneous at both scales (< 0.1 s for the data, ~1 s for the plots).
#
# Outputs
#   $(DATA_DIR)/fig2/meanfield_m-1.tsv, meanfield_m+1.tsv   columns ab alpha beta q s lambda_x
#   $(DATA_DIR)/fig2/summary.tsv                             key value (see recipes/fig2.awk)
#   $(FIG_DIR)/fig2.pdf, fig2.png
#
# Regression tolerance: none (exact).  The solver uses only +, -, *, / and
# sqrt, all correctly rounded in IEEE arithmetic (and -ffp-contract=off), and
# GSL's Brent iteration is deterministic, so the printed digits do not depend
# on the machine or the optimisation level (the SAN=1 build, at -O1, matches
# the -O2 reference exactly).

include recipes/common.mk

FIGURES += fig2
PAPER_SECTIONS += paper/src/fig2.md
PAPER_VALUES += $(DATA_DIR)/fig2/summary.tsv

FIG2_D := $(DATA_DIR)/fig2
ifeq ($(SCALE),paper)
  FIG2_GRID := ab_min=0 ab_max=3 ab_step=0.01
else
  FIG2_GRID := ab_min=0 ab_max=3 ab_step=0.1
endif
FIG2_MF := $(FIG2_D)/meanfield_m-1.tsv $(FIG2_D)/meanfield_m+1.tsv
fig2_DATA := $(FIG2_MF) $(FIG2_D)/summary.tsv
fig2_TOL :=

.PHONY: fig2 fig2-data
fig2-data: $(fig2_DATA)
fig2: $(FIG_DIR)/fig2.pdf $(FIG_DIR)/fig2.png $(fig2_DATA)

# $(call FIG2_MEANFIELD,M,PANEL): the recipe of meanfield_mM.tsv
define FIG2_MEANFIELD
	@mkdir -p $(@D)
	{ $(call vm_provenance,Fig. 2$(2): mean field at m = $(1),recipes/fig2.mk) \
	  && $(BIN)/vmmeanfield m=$(1) $(FIG2_GRID) Kp=0.1 P0=-0.5 Ka=1 A0=1; } > $@.tmp
	mv $@.tmp $@
endef
$(FIG2_D)/meanfield_m-1.tsv: $(call vm_data_deps,$(FIG2_D)/meanfield_m-1.tsv,$(BIN)/vmmeanfield)
	$(call FIG2_MEANFIELD,-1,c)
$(FIG2_D)/meanfield_m+1.tsv: $(call vm_data_deps,$(FIG2_D)/meanfield_m+1.tsv,$(BIN)/vmmeanfield)
	$(call FIG2_MEANFIELD,1,d)

$(FIG2_D)/summary.tsv: $(call vm_data_deps,$(FIG2_D)/summary.tsv,$(FIG2_MF) recipes/fig2.awk)
	{ $(call vm_provenance,Fig. 2: numbers quoted by the report (recipes/fig2.awk),recipes/fig2.mk) \
	  && awk -f recipes/fig2.awk $(FIG2_MF); } > $@.tmp
	mv $@.tmp $@

$(FIG_DIR)/fig2.pdf: $(FIG2_MF) recipes/fig2.gp recipes/style.gp
	$(call vm_plot,recipes/fig2.gp,$(basename $@),pdf,$(FIG2_D))
$(FIG_DIR)/fig2.png: $(FIG2_MF) recipes/fig2.gp recipes/style.gp
	$(call vm_plot,recipes/fig2.gp,$(basename $@),png,$(FIG2_D))
