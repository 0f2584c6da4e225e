# The rules of one curvefold job, for GNU make. scripts/curvefold-make writes
# OUT/Makefile (this job's variables: OUT BIN PATTERN SCENE MESH_ARGS
# FOLD_ARGS RENDER_ARGS PNG_ARGS FRAMES TILES TILE_IDS CROP_tN FPS VIDEO
# TASK_n) and includes this file.
#
#   pattern ─ mesh.fold ─ steps/report.json ─ frames/frame_NNN.{exr,png} ─ sheet.png, sequence.mp4
#
# Each stage depends on its inputs, its option file (.job/*.args, rewritten
# only when the options change) and its tool's binary. Every output appears
# complete or not at all: the tools write by rename, the fold goes to
# steps.tmp/ and is renamed to steps/ when it finished, and the sheet and the
# video are written under temporary names. So a killed run leaves nothing that
# looks done, and rerunning make finishes the job.

SHELL := /bin/bash
.SUFFIXES:
.DELETE_ON_ERROR:
# Tiles and frames are never intermediate files to delete.
.SECONDARY:

J := $(OUT)/.job
FRAME_PNGS := $(FRAMES:%=$(OUT)/frames/frame_%.png)
FRAME_EXRS := $(FRAMES:%=$(OUT)/frames/frame_%.exr)
SHEET_COLUMNS := $(if $(filter 1 2 3,$(words $(FRAMES))),$(words $(FRAMES)),4)

.PHONY: all mesh fold frames sheet video task
all: sheet $(if $(VIDEO),video)
mesh: $(OUT)/mesh.fold
fold: $(OUT)/steps/report.json
frames: $(FRAME_EXRS) $(FRAME_PNGS)
sheet: $(OUT)/sheet.png
video: $(OUT)/sequence.mp4
# One farm task: `make task TASK=i` builds frame (or tile) i of TASK_COUNT.
task: $(TASK_$(TASK))

$(OUT)/mesh.fold: $(PATTERN) $(J)/mesh.args $(BIN)/curvefold-mesh
	@echo "mesh    $(notdir $(PATTERN)) -> $@"
	@$(BIN)/curvefold-mesh $(PATTERN) -o $@ $(MESH_ARGS)

$(OUT)/steps/report.json: $(OUT)/mesh.fold $(J)/fold.args $(BIN)/curvefold-fold
	@echo "fold    mesh.fold -> $(OUT)/steps/"
	@rm -rf $(OUT)/steps.tmp
	@# From inside OUT, so the outputs name their source "mesh.fold", wherever OUT is.
	@cd $(OUT) && $(BIN)/curvefold-fold mesh.fold -o steps.tmp $(FOLD_ARGS)
	@rm -rf $(OUT)/steps && mv $(OUT)/steps.tmp $(OUT)/steps

RENDER_DEPS := $(OUT)/steps/report.json $(SCENE) $(J)/render.args $(BIN)/curvefold-render

ifeq ($(TILES),1)
# A pattern rule with two targets: one run writes both (EXR first, then PNG).
$(OUT)/frames/frame_%.exr $(OUT)/frames/frame_%.png: $(RENDER_DEPS)
	@mkdir -p $(OUT)/frames
	@echo "render  step $* -> $(OUT)/frames/frame_$*.exr"
	@$(BIN)/curvefold-render $(SCENE) --mesh $(OUT)/steps/step_$*.obj -o $(OUT)/frames/frame_$*.exr \
	  --png $(OUT)/frames/frame_$*.png $(RENDER_ARGS) $(PNG_ARGS)
else
# Tiles: frame_NNN-tK is rows CROP_tK of step NNN; the strips are assembled
# into one EXR (curvefold-assemble) and one PNG (ImageMagick, stacked).
tile_step = $(firstword $(subst -, ,$1))
tile_id = $(lastword $(subst -, ,$1))
$(OUT)/tiles/frame_%.exr $(OUT)/tiles/frame_%.png: $(RENDER_DEPS)
	@mkdir -p $(OUT)/tiles
	@echo "render  step $(call tile_step,$*) tile $(call tile_id,$*) ($(CROP_$(call tile_id,$*)))"
	@$(BIN)/curvefold-render $(SCENE) --mesh $(OUT)/steps/step_$(call tile_step,$*).obj \
	  -o $(OUT)/tiles/frame_$*.exr --png $(OUT)/tiles/frame_$*.png \
	  --crop $(CROP_$(call tile_id,$*)) $(RENDER_ARGS) $(PNG_ARGS)

$(OUT)/frames/frame_%.exr: $(foreach t,$(TILE_IDS),$(OUT)/tiles/frame_%-$(t).exr) $(BIN)/curvefold-assemble
	@mkdir -p $(OUT)/frames
	@echo "tiles   $(TILES) -> $@"
	@$(BIN)/curvefold-assemble $(filter %.exr,$^) -o $@

$(OUT)/frames/frame_%.png: $(foreach t,$(TILE_IDS),$(OUT)/tiles/frame_%-$(t).png)
	@mkdir -p $(OUT)/frames
	@montage -mode concatenate -tile 1x $^ -define png:exclude-chunks=date,time $@.tmp.png && mv $@.tmp.png $@
endif

# The contact sheet: the chosen steps in a grid, each labelled with the step
# and angle of its OBJ's header comment.
$(OUT)/sheet.png: $(FRAME_PNGS) $(FRAME_EXRS)
	@echo "sheet   $(words $(FRAMES)) frames -> $@"
	@montage $(foreach f,$(FRAMES),-label "$$(sed -n '1s/^# *curvefold-fold *//p' $(OUT)/steps/step_$(f).obj)" $(OUT)/frames/frame_$(f).png) \
	  -tile $(SHEET_COLUMNS)x -geometry +6+6 -font DejaVu-Sans -pointsize 16 -background white \
	  -define png:exclude-chunks=date,time $@.tmp.png && mv $@.tmp.png $@

# The sequence as an H.264 video, the frames in step order at FPS per second.
$(OUT)/sequence.mp4: $(FRAME_PNGS) $(J)/video.args
	@echo "video   $(words $(FRAMES)) frames at $(FPS)/s -> $@"
	@rm -rf $(J)/video && mkdir -p $(J)/video
	@i=0; for f in $(FRAME_PNGS); do ln -s "$$f" $(J)/video/$$(printf 'img_%04d.png' $$i); i=$$((i+1)); done
	@ffmpeg -nostdin -loglevel error -y -framerate $(FPS) -i $(J)/video/img_%04d.png \
	  -vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' -c:v libx264 -pix_fmt yuv420p -threads 1 \
	  -map_metadata -1 -fflags +bitexact -flags:v +bitexact $@.tmp.mp4 && mv $@.tmp.mp4 $@
