# recipes/figS6.mk - Figure S6: sketches of the nematic texture of a tissue
# with (a) periodic and (b) free boundaries (the paper's schematic; no
# simulation).
#
# The sketch is computed, not drawn by hand (recipes/figS6.awk): material
# lines of a unit box under a shear displacement u_x(y), and the director of
# each region taken as the stretch axis of its simple shear.  (a) With
# periodic boundaries the mean strain vanishes, so u_x is a triangle wave:
# two bands of strain +gamma and -gamma with mirror directors, and the two
# defect pairs at their interfaces that the paper's text describes. (b) With
# free boundaries one uniform shear and one director.  gamma = 0.35 (a
# drawing choice, the same at both scales).
#
# Outputs: $(DATA_DIR)/figS6/texture_periodic.tsv, texture_free.tsv (kind x1
# y1 x2 y2: segments of the box, the material lines, the director, and the
# +1/2 / -1/2 points); $(FIG_DIR)/figS6.pdf, .png.  Instantaneous.
# Regression tolerance: none (exact; awk's printf of +, -, *, atan2, cos, sin).

include recipes/common.mk

FIGURES += figS6
PAPER_SECTIONS += paper/src/figS6.md

FS6_D := $(DATA_DIR)/figS6
FS6_GAMMA := 0.35
figS6_DATA := $(FS6_D)/texture_periodic.tsv $(FS6_D)/texture_free.tsv
figS6_TOL :=

.PHONY: figS6 figS6-data
figS6-data: $(figS6_DATA)
figS6: $(FIG_DIR)/figS6.pdf $(FIG_DIR)/figS6.png $(figS6_DATA)

$(figS6_DATA): $(FS6_D)/texture_%.tsv: $$(call vm_data_deps,$$@,recipes/figS6.awk)
	@mkdir -p $(@D)
	{ $(call vm_provenance,Fig. S6($(if $(filter periodic,$*),a,b)): sketch of the texture with $* boundaries; gamma = $(FS6_GAMMA),recipes/figS6.mk) \
	  && awk -v part=$* -v gamma=$(FS6_GAMMA) -f recipes/figS6.awk; } > $@.tmp
	mv $@.tmp $@

$(FIG_DIR)/figS6.pdf: $(figS6_DATA) recipes/figS6.gp recipes/style.gp
	$(call vm_plot,recipes/figS6.gp,$(basename $@),pdf,$(FS6_D))
$(FIG_DIR)/figS6.png: $(figS6_DATA) recipes/figS6.gp recipes/style.gp
	$(call vm_plot,recipes/figS6.gp,$(basename $@),png,$(FS6_D))
