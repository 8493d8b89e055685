# recipes/movie_frames.make - the frames of one movie, one make target per
# frame, so that `make -jN` renders N at a time.  Run by recipes/video.mk
# (not included by the Makefile: it is named .make, not .mk):
#
#   $(MAKE) -f recipes/movie_frames.make DIR=D NFRAMES=F QMAX=Q BIN=bin
#
# D/panels.tsv lists the panels (RUN.h5 <TAB> label); frame k of the movie
# is D/fKKKKK.png, frame k of every run (recipes/movie_frame.sh).
SHELL := /bin/bash
FRAMES := $(shell seq -f '$(DIR)/f%05g.png' 0 $$(( $(NFRAMES) - 1 )))
.PHONY: all
all: $(FRAMES)
$(DIR)/f%.png: $(DIR)/panels.tsv recipes/movie_frame.sh recipes/movie.gp recipes/style.gp
	@recipes/movie_frame.sh $(BIN) $(DIR)/panels.tsv $$((10#$*)) $(NFRAMES) $(QMAX) $@
