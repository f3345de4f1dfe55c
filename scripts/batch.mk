# batch.mk — interlock over every model in one or more folders, one output folder per model.
#
#   make -j2 -f scripts/batch.mk MODELS=../shared/data/models OUT=out/batch \
#        ARGS="--build-volume 180x180x180 --parts 8"
#   make -j2 -f scripts/batch.mk MODELS="../shared/data/models ../shared/data/bad" ARGS="--longest 200"
#
# Each model's run writes OUT/<name>/ (its parts and assembly.json) and OUT/<name>.log
# (the summary and any error); a failing model costs one line in the table, never the
# batch (make -k is implied: every model gets its own target and failures are recorded).
# The summary table is OUT/summary.txt, also printed at the end.
MODELS ?= ../shared/data/models
OUT ?= out/batch
INTERLOCK ?= build/src/interlock
ARGS ?=
EXTS := stl obj off ply glb gltf

inputs := $(sort $(foreach d,$(MODELS),$(foreach e,$(EXTS),$(wildcard $(d)/*.$(e)))))
names := $(foreach f,$(inputs),$(subst .,_,$(notdir $(f))))
stamps := $(addprefix $(OUT)/,$(addsuffix .status,$(names)))

.PHONY: all clean
all: $(OUT)/summary.txt
	@cat $<

$(OUT)/summary.txt: $(stamps)
	@{ printf '%-24s %-6s %s\n' model status result; \
	   for s in $(stamps); do n=$$(basename $$s .status); \
	     printf '%-24s %-6s %s\n' "$$n" "$$(cut -d' ' -f1 $$s)" "$$(cut -d' ' -f2- $$s)"; done; } > $@

# One rule per input: run, then record "ok <parts line>" or "fail:<exit> <error line>".
define run_model
$(OUT)/$(subst .,_,$(notdir $(1))).status: $(1) | $(OUT)
	@n=$(subst .,_,$(notdir $(1))); \
	if $(INTERLOCK) "$(1)" $(ARGS) -o "$(OUT)/$$$$n" --force -q > "$(OUT)/$$$$n.log" 2>&1; then \
	  echo "ok $$$$(grep -m1 '^parts' "$(OUT)/$$$$n.log" | cut -c14-)" > $$@; \
	else rc=$$$$?; \
	  echo "fail:$$$$rc $$$$(grep -m1 '^error' "$(OUT)/$$$$n.log")" > $$@; fi
endef
$(foreach f,$(inputs),$(eval $(call run_model,$(f))))

$(OUT):
	@mkdir -p $@

clean:
	rm -rf $(OUT)
