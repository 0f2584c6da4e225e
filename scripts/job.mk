# The rules of one curvefold job, for GNU make. scripts/curvefold-make writes
# OUT/Makefile (this job's variables: PATTERN_ARG SCENE_ARG MESH_ARGS
# FOLD_ARGS RENDER_ARGS PNG_ARGS FRAMES TILES TILE_IDS CROP_tN FPS VIDEO
# TASK_n) and includes this file. Make runs inside OUT (`make -C OUT`), and
# every name below is relative to it: the inputs and the tools are reached
# through the links in OUT/.job/ (pattern, scene.json, bin, root), so no name
# make has to split ever holds a blank or a colon, wherever the user's files
# are. The recipes hand the tools the user's own paths, quoted (PATTERN_ARG,
# SCENE_ARG), so their messages name the user's files.
#
#   pattern ─ mesh.fold ─ steps/report.json ─ frames/frame_NNN.{exr,png} ─ sheet.png, sequence.mp4
#
# Each stage depends on its inputs, its option file (.job/*.args, rewritten
# only when the options change) and its tool's binary; a frame also depends
# on every file its scene read (textures, meshes), from the make rule the
# renderer writes beside it (--depfile, .job/deps/). Every output appears
# complete or not at all: the tools write by rename, the fold goes to
# steps.tmp/ and is renamed to steps/ when it finished, and the sheet and the
# video are written under temporary names. So a killed run leaves nothing that
# looks done, and rerunning make finishes the job.

SHELL := /bin/bash
.SUFFIXES:
.DELETE_ON_ERROR:
# Tiles and frames are never intermediate files to delete.
.SECONDARY:

J := .job
BIN := $(J)/bin
PATTERN := $(J)/pattern
SCENE := $(J)/scene.json
FRAME_PNGS := $(FRAMES:%=frames/frame_%.png)
FRAME_EXRS := $(FRAMES:%=frames/frame_%.exr)
SHEET_COLUMNS := $(if $(filter 1 2 3,$(words $(FRAMES))),$(words $(FRAMES)),4)

.PHONY: all mesh fold frames sheet video task
all: sheet $(if $(VIDEO),video)
mesh: mesh.fold
fold: steps/report.json
frames: $(FRAME_EXRS) $(FRAME_PNGS)
sheet: sheet.png
video: sequence.mp4
# One farm task: `make task TASK=i` builds frame (or tile) i of TASK_COUNT.
task: $(TASK_$(TASK))

mesh.fold: $(PATTERN) $(J)/mesh.args $(BIN)/curvefold-mesh
	@echo "mesh    "$(PATTERN_NAME)" -> $@"
	@$(BIN)/curvefold-mesh $(PATTERN_ARG) -o $@ $(MESH_ARGS)

# Run inside OUT, so the outputs name their source "mesh.fold", wherever OUT is.
steps/report.json: mesh.fold $(J)/fold.args $(BIN)/curvefold-fold
	@echo "fold    mesh.fold -> steps/"
	@rm -rf steps.tmp
	@$(BIN)/curvefold-fold mesh.fold -o steps.tmp $(FOLD_ARGS)
	@rm -rf steps && mv steps.tmp steps

RENDER_DEPS := steps/report.json $(SCENE) $(J)/render.args $(BIN)/curvefold-render

ifeq ($(TILES),1)
# A pattern rule with two targets: one run writes both (EXR first, then PNG).
frames/frame_%.exr frames/frame_%.png: $(RENDER_DEPS)
	@mkdir -p frames $(J)/deps
	@echo "render  step $* -> frames/frame_$*.exr"
	@$(BIN)/curvefold-render $(SCENE_ARG) --mesh steps/step_$*.obj -o frames/frame_$*.exr \
	  --png frames/frame_$*.png --depfile $(J)/deps/frame_$*.d $(RENDER_ARGS) $(PNG_ARGS)
else
# Tiles: frame_NNN-tK is rows CROP_tK of step NNN; the strips are assembled
# into one EXR (curvefold-assemble) and one PNG (ImageMagick, stacked).
tile_step = $(firstword $(subst -, ,$1))
tile_id = $(lastword $(subst -, ,$1))
tiles/frame_%.exr tiles/frame_%.png: $(RENDER_DEPS)
	@mkdir -p tiles $(J)/deps
	@echo "render  step $(call tile_step,$*) tile $(call tile_id,$*) ($(CROP_$(call tile_id,$*)))"
	@$(BIN)/curvefold-render $(SCENE_ARG) --mesh steps/step_$(call tile_step,$*).obj \
	  -o tiles/frame_$*.exr --png tiles/frame_$*.png --depfile $(J)/deps/tile_$*.d \
	  --crop $(CROP_$(call tile_id,$*)) $(RENDER_ARGS) $(PNG_ARGS)

frames/frame_%.exr: $(foreach t,$(TILE_IDS),tiles/frame_%-$(t).exr) $(BIN)/curvefold-assemble
	@mkdir -p frames
	@echo "tiles   $(TILES) -> $@"
	@$(BIN)/curvefold-assemble $(filter %.exr,$^) -o $@

frames/frame_%.png: $(foreach t,$(TILE_IDS),tiles/frame_%-$(t).png)
	@mkdir -p frames
	@montage -mode concatenate -tile 1x $^ -define png:exclude-chunks=date,time $@.tmp.png && mv $@.tmp.png $@
endif

# The contact sheet: the chosen steps in a grid, each labelled with the step
# and angle of its OBJ's header comment.
sheet.png: $(FRAME_PNGS) $(FRAME_EXRS)
	@echo "sheet   $(words $(FRAMES)) frames -> $@"
	@montage $(foreach f,$(FRAMES),-label "$$(sed -n '1s/^# *curvefold-fold *//p' steps/step_$(f).obj)" frames/frame_$(f).png) \
	  -tile $(SHEET_COLUMNS)x -geometry +6+6 -font DejaVu-Sans -pointsize 16 -background white \
	  -define png:exclude-chunks=date,time $@.tmp.png && mv $@.tmp.png $@

# The sequence as an H.264 video, the frames in step order at FPS per second.
sequence.mp4: $(FRAME_PNGS) $(J)/video.args
	@echo "video   $(words $(FRAMES)) frames at $(FPS)/s -> $@"
	@rm -rf $(J)/video && mkdir -p $(J)/video
	@i=0; for f in $(FRAME_PNGS); do ln -s "$$PWD/$$f" $(J)/video/$$(printf 'img_%04d.png' $$i); i=$$((i+1)); done
	@ffmpeg -nostdin -loglevel error -y -framerate $(FPS) -i $(J)/video/img_%04d.png \
	  -vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' -c:v libx264 -pix_fmt yuv420p -threads 1 \
	  -map_metadata -1 -fflags +bitexact -flags:v +bitexact $@.tmp.mp4 && mv $@.tmp.mp4 $@

# What each frame's scene read, as the renderer wrote it (absent before the
# first render, when the frame is to be made anyway).
-include $(wildcard $(J)/deps/*.d)
