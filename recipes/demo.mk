# recipes/demo.mk - `make demo`: the quick look the README's first command gives.
#
# A 400-cell tissue, relaxed, then driven at alpha = beta = -sqrt(2.2) (the
# plastic nematic solid) to t = 400; figures/demo.png shows the last frame,
# cells coloured by q_J with the director of each cell as a short stick.
# About 10 s.  Nothing of it is committed.

include recipes/common.mk

DEMO_DIR := data/runs/demo
DEMO_RUN := $(DEMO_DIR)/demo.h5
DEMO_AB := 2.2

.PHONY: demo
demo: figures/demo.png

$(DEMO_DIR)/relaxed.h5: | $(BIN)/vmsim
	@mkdir -p $(@D)
	$(BIN)/vmsim N=400 seed=3 t_end=0 out=$@
$(DEMO_RUN): $(DEMO_DIR)/relaxed.h5 | $(BIN)/vmsim
	$(BIN)/vmsim init=$< alpha=$(shell awk 'BEGIN{printf "%.17g", -sqrt($(DEMO_AB))}') \
	    beta=$(shell awk 'BEGIN{printf "%.17g", -sqrt($(DEMO_AB))}') t_end=400 frame_every=50 out=$@
$(DEMO_DIR)/cells.tsv: $(DEMO_RUN) | $(BIN)/vmanalyze
	$(BIN)/vmanalyze snapshot $< > $@.tmp && mv $@.tmp $@
$(DEMO_DIR)/centroids.tsv: $(DEMO_RUN) | $(BIN)/vmanalyze
	$(BIN)/vmanalyze snapshot $< centroids=1 > $@.tmp && mv $@.tmp $@
figures/demo.png: $(DEMO_DIR)/cells.tsv $(DEMO_DIR)/centroids.tsv recipes/demo.gp recipes/style.gp
	$(call vm_plot,recipes/demo.gp,figures/demo,png,$(DEMO_DIR))
	@echo "demo: wrote figures/demo.png"
