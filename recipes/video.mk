# recipes/video.mk - movies: the paper's Videos S1-S4, and any run.
#
#   make movie RUN=FILE.h5 MOVIE=OUT.mp4 [FPS=10] [QMAX=1.2]
#   make videoS1 ... make videoS4 [SCALE=quick|paper]   (make videos: all four)
#
# Every frame shows the cells coloured by q_J on a fixed scale [0, QMAX],
# with each cell's director as a white stick of length proportional to q_J,
# as in Fig. 3(a); several runs are shown side by side, frame k of each.
# Frames are PNGs from gnuplot (recipes/movie_frame.sh, recipes/movie.gp),
# one make target each (recipes/movie_frames.make), so `make -j2 videoS1`
# renders two at a time; a progress line counts them.  ffmpeg (libx264,
# yuv420p, FPS frames per second) joins them into OUT.mp4, written as
# OUT.mp4.tmp and renamed; the frames (OUT.mp4.frames/) are then deleted.
# Videos go to $(FIG_DIR) (figures/ or figures/quick/) and are not committed.
#
# The videos and their runs (alpha = beta = -sqrt(ab), m = -1, seed 1, the
# figure recipes' model options VM_MODEL; runs in $(RUN_DIR)):
#   S1  the activity sweep at P0 = -0.5: ab = 0.6 (isotropic solid), 1.6
#       (soft nematic solid), 2.4 (plastic nematic solid), side by side; the
#       Fig. 3 runs themselves (recipes/fig3.mk).
#   S2  quasi-static shear (Appendix C) of steady states: at ab = 0.6, 1.4,
#       2.2 (the activities of Fig. 5) with SCALE=paper, 0.6, 1.6, 2.4 with
#       SCALE=quick (the Fig. 3 runs that exist there): each continues the
#       Fig. 3 run at that ab from its last frame, the Lees-Edwards strain
#       raised by S2_DG every S2_EVERY to a strain of 3, a frame per increment.
#   S3  the states of the phase diagram: the three S1 runs, a nematic
#       liquid (P0 = 2, ab = 2) and an isotropic liquid (P0 = 4, ab = 0.5),
#       the last two from the relaxed tissue of Fig. 3 to the same t_end
#       with the same frame interval.
#   S4  active nematic turbulence of the liquid (P0 = 2, ab = 2.5): a run to
#       S4_T0 with sparse frames, then a continuation to S4_T1 with a frame
#       every S4_FRAME (the segment the movie shows).
#
# Cost (measured 2026-12-14 on the shared 2-core development machine).
#   Rendering one frame: about 1.3 s of CPU for three panels of N = 100,
#   2.1 s for three panels of N = 1000 (two vmanalyze snapshots and a share
#   of one gnuplot per panel); make -j2 renders two at a time.
#   SCALE=quick (N = 100, what CI could afford; not part of make check,
#   which makes a three-frame movie instead): 51-101 frames per video;
#   1.5-4 min wall clock each with make -j2 while the machine was loaded by
#   other jobs (load average 5-100), runs included (a few seconds each).
#   SCALE=paper (N = 1000; made 2026-12-22 on the 2-core machine: all four
#   in about 30 min with make -j2, the missing Fig. 3 runs included; runs
#   at about 1.5 min per 2e6 steps on one core):
#     S1  the three Fig. 3 runs (~5 min if missing) + 401 frames (~15 min CPU)
#     S2  3 runs of 1.5e6 steps (~1.2 min each) from the Fig. 3 runs at
#         ab = 0.6, 1.4, 2.2 (~5 min if missing) + 301 frames (~11 min CPU)
#     S3  the S1 runs + 2 runs of 2e6 steps (~3 min) + 401 frames of five
#         panels (~25 min CPU)
#     S4  1e6 + 1e5 steps (~1.5 min) + 401 frames of one panel (~5 min CPU)
#   Disk: the S4 segment holds 401 dense frames (~30 MB); the S2 runs 301
#   frames each; frames (PNG) are deleted once the MP4 is made.

include recipes/runs.mk

ifndef VM_VIDEO_MK
VM_VIDEO_MK := 1

FPS ?= 10
QMAX ?= 1.2
FFMPEG ?= ffmpeg
VIDEO_SEED := 1

ifeq ($(SCALE),paper)
  VIDEO_N := 1000
  S3_TEND := 40000
  S3_FRAME := 100
  S2_DG := 0.01
  S2_EVERY := 100
  S2_TEND := 70000
  S2_AB := 0.6 1.4 2.2
  S4_T0 := 20000
  S4_T1 := 22000
  S4_FRAME := 5
else
  VIDEO_N := 100
  S3_TEND := 1000
  S3_FRAME := 20
  S2_DG := 0.05
  S2_EVERY := 20
  S2_TEND := 2200
  S2_AB := 0.6 1.6 2.4
  S4_T0 := 500
  S4_T1 := 700
  S4_FRAME := 2
endif
VIDEO_RELAXED = $(RUN_DIR)/relaxed_N$(VIDEO_N)_s$(VIDEO_SEED).h5
VIDEO_DIR = $(RUN_DIR)/video
vm_fig3_run = $(RUN_DIR)/fig3/ab$(1)_s$(VIDEO_SEED).h5
vm_comma := ,
VIDEO_DEPS := recipes/movie_frame.sh recipes/movie.gp recipes/movie_frames.make recipes/style.gp

# $(call vm_movie,OUT,PANELS): shell commands making OUT.mp4 from PANELS,
# "RUN<TAB>label" lines, each ended by '\n' (printf escapes; no single
# quotes; a comma in a label is written $(vm_comma)).
# The movie has as many frames as the shortest run.
vm_movie = +@set -e; d='$(1).frames'; mkdir -p "$$d"; \
    printf '$(2)' | sed 's/^ *//' > "$$d/panels.tsv"; n=; \
    while IFS=$$'\t' read -r run label; do \
      [ -f "$$run" ] || { echo "movie: $$run: no such run" >&2; exit 2; }; \
      k=$$(h5ls "$$run/frames/time" | sed -n 's/.*{\([0-9]*\).*/\1/p'); \
      [ -n "$$k" ] || { echo "movie: $$run: no /frames/time" >&2; exit 2; }; \
      if [ -z "$$n" ] || [ "$$k" -lt "$$n" ]; then n=$$k; fi; \
    done < "$$d/panels.tsv"; \
    [ -n "$$n" ] || { echo "movie: no panels" >&2; exit 2; }; \
    echo "movie: $(1): $$n frames of $$(grep -c . "$$d/panels.tsv") run(s)"; \
    $(MAKE) --no-print-directory -f recipes/movie_frames.make DIR="$$d" NFRAMES=$$n QMAX=$(QMAX) BIN=$(BIN); \
    $(FFMPEG) -nostdin -y -loglevel error -framerate $(FPS) -i "$$d/f%05d.png" \
      -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 -pix_fmt yuv420p -movflags +faststart \
      -f mp4 '$(1).tmp'; \
    mv '$(1).tmp' '$(1)'; rm -rf "$$d"; echo "movie: wrote $(1)"

.PHONY: movie videos videoS1 videoS2 videoS3 videoS4
movie: | $(BIN)/vmanalyze
	@test -n "$(RUN)" && test -n "$(MOVIE)" || \
	  { echo "usage: make movie RUN=FILE.h5 MOVIE=OUT.mp4 [FPS=10] [QMAX=1.2]" >&2; exit 2; }
	@mkdir -p $(dir $(MOVIE))
	$(call vm_movie,$(MOVIE),$(RUN)\t$(notdir $(RUN))\n)

videos: videoS1 videoS2 videoS3 videoS4
videoS1: $(FIG_DIR)/videoS1.mp4
videoS2: $(FIG_DIR)/videoS2.mp4
videoS3: $(FIG_DIR)/videoS3.mp4
videoS4: $(FIG_DIR)/videoS4.mp4

S1_AB := 0.6 1.6 2.4
S1_RUNS = $(foreach ab,$(S1_AB),$(call vm_fig3_run,$(ab)))
S1_PANELS = $(foreach ab,$(S1_AB),$(call vm_fig3_run,$(ab))\t{/Symbol ab} = $(ab)\n)
$(FIG_DIR)/videoS1.mp4: $$(S1_RUNS) $(VIDEO_DEPS) | $(BIN)/vmanalyze
	@mkdir -p $(@D)
	$(call vm_movie,$@,$(S1_PANELS))

S2_RUNS = $(foreach ab,$(S2_AB),$(VIDEO_DIR)/S2_shear_ab$(ab).h5)
S2_PANELS = $(foreach ab,$(S2_AB),$(VIDEO_DIR)/S2_shear_ab$(ab).h5\tshear at {/Symbol ab} = $(ab)\n)
$(VIDEO_DIR)/S2_shear_ab%.h5: | $$(call vm_fig3_run,$$*) $(VMSIM)
	@mkdir -p $(@D)
	$(VMSIM) init=$(call vm_fig3_run,$*) alpha=$(call vm_sqrt_neg,$*) beta=$(call vm_sqrt_neg,$*) \
	    P0=-0.5 m=-1 $(VM_MODEL) shear_dgamma=$(S2_DG) shear_every=$(S2_EVERY) \
	    t_end=$(S2_TEND) frame_every=$(S2_EVERY) series_every=$(S2_EVERY) out=$@ quiet=1
$(FIG_DIR)/videoS2.mp4: $$(S2_RUNS) $(VIDEO_DEPS) | $(BIN)/vmanalyze
	@mkdir -p $(@D)
	$(call vm_movie,$@,$(S2_PANELS))

# S3: name P0<P0>_ab<ab>; the P0 = -0.5 states are the Fig. 3 runs
S3_STATES := 2_ab2 4_ab0.5
S3_RUNS = $(S1_RUNS) $(foreach s,$(S3_STATES),$(VIDEO_DIR)/S3_P0$(s).h5)
S3_PANELS = $(call vm_fig3_run,0.6)\tisotropic solid\n$(call vm_fig3_run,1.6)\tsoft nematic solid\n$(call vm_fig3_run,2.4)\tplastic nematic solid\n$(VIDEO_DIR)/S3_P02_ab2.h5\tnematic liquid (P_0 = 2$(vm_comma) {/Symbol ab} = 2)\n$(VIDEO_DIR)/S3_P04_ab0.5.h5\tisotropic liquid (P_0 = 4$(vm_comma) {/Symbol ab} = 0.5)\n
$(VIDEO_DIR)/S3_P0%.h5: | $$(VIDEO_RELAXED) $(VMSIM)
	@mkdir -p $(@D)
	$(VMSIM) init=$(VIDEO_RELAXED) P0=$(word 1,$(subst _ab, ,$*)) \
	    alpha=$(call vm_sqrt_neg,$(word 2,$(subst _ab, ,$*))) beta=$(call vm_sqrt_neg,$(word 2,$(subst _ab, ,$*))) \
	    m=-1 $(VM_MODEL) t_end=$(S3_TEND) frame_every=$(S3_FRAME) out=$@ quiet=1
$(FIG_DIR)/videoS3.mp4: $$(S3_RUNS) $(VIDEO_DEPS) | $(BIN)/vmanalyze
	@mkdir -p $(@D)
	$(call vm_movie,$@,$(S3_PANELS))

S4_AB := 2.5
$(VIDEO_DIR)/S4_spinup.h5: | $$(VIDEO_RELAXED) $(VMSIM)
	@mkdir -p $(@D)
	$(VMSIM) init=$(VIDEO_RELAXED) P0=2 alpha=$(call vm_sqrt_neg,$(S4_AB)) beta=$(call vm_sqrt_neg,$(S4_AB)) \
	    m=-1 $(VM_MODEL) t_end=$(S4_T0) frame_every=$(S4_T0) out=$@ quiet=1
$(VIDEO_DIR)/S4_segment.h5: | $(VIDEO_DIR)/S4_spinup.h5 $(VMSIM)
	$(VMSIM) init=$(VIDEO_DIR)/S4_spinup.h5 P0=2 alpha=$(call vm_sqrt_neg,$(S4_AB)) \
	    beta=$(call vm_sqrt_neg,$(S4_AB)) m=-1 $(VM_MODEL) t_end=$(S4_T1) frame_every=$(S4_FRAME) \
	    out=$@ quiet=1
$(FIG_DIR)/videoS4.mp4: $(VIDEO_DIR)/S4_segment.h5 $(VIDEO_DEPS) | $(BIN)/vmanalyze
	@mkdir -p $(@D)
	$(call vm_movie,$@,$(VIDEO_DIR)/S4_segment.h5\tnematic liquid: P_0 = 2$(vm_comma) {/Symbol ab} = $(S4_AB)\n)

# the runs behind the videos are never intermediate files (make would delete
# the Fig. 3 runs at activities the Fig. 3 recipe itself does not list)
.PRECIOUS: $(VIDEO_DIR)/%.h5 $(RUN_DIR)/fig3/ab%_s$(VIDEO_SEED).h5

endif
