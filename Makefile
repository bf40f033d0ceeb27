# ringwear build.  `make help` lists the targets.
#
# Two builds of one model: the firmware side (model/ + firmware/ + the
# firmware-side hal/ files) is freestanding C99 and is compiled for the host
# and for a Cortex-M4F; host_sim/ is the hosted reference solver.

BUILD    ?= build
CC       ?= cc
ARM_PREFIX ?= arm-none-eabi-
ARM_CC   := $(ARM_PREFIX)gcc
ARM_NM   := $(ARM_PREFIX)nm
ARM_SIZE := $(ARM_PREFIX)size
QEMU_ARM ?= qemu-system-arm
PYTHON   ?= python3

# ---------------------------------------------------------------- sources
MODEL_SRC   := $(sort $(wildcard model/*.c))
FW_SRC      := $(sort $(wildcard firmware/*.c))
FW_ARM_SRC  := firmware/arm/startup.c firmware/arm/main.c
# host-only HAL backends (Linux headers, stdio); every other hal/*.c is firmware-side (freestanding)
HAL_HOST_SRC := $(wildcard hal/socketcan.c hal/nvm_file.c)
HAL_FW_SRC  := $(filter-out $(HAL_HOST_SRC),$(sort $(wildcard hal/*.c)))
HAL_TARGET_ONLY := hal/rw_semihost.c
# firmware-side HAL backends the unit tests link (loopback bus, ...)
HAL_UNIT_SRC := $(filter-out $(HAL_TARGET_ONLY),$(HAL_FW_SRC))
HOSTSIM_LIB_SRC := $(filter-out host_sim/ringsim.c,$(sort $(wildcard host_sim/*.c)))
UNIT_SRC    := tests/rw_test.c tests/model/rw_model_tests.c \
               $(sort $(wildcard tests/model/test_*.c)) $(sort $(wildcard tests/firmware/test_*.c))
HOST_TEST_SRC := $(sort $(wildcard tests/host/test_*.c))

# ---------------------------------------------------------------- flags
WARN_FW := -std=c99 -pedantic -Wall -Wextra -Werror -Wconversion -Wdouble-promotion -Wshadow \
           -Wundef -Wcast-align -Wvla -Wstrict-prototypes -Wmissing-prototypes -Wpointer-arith \
           -Wwrite-strings -Wformat=2
FREESTANDING := -ffreestanding -fno-math-errno -fno-common
INC := -Imodel -Ifirmware -Ihal -Itests -Itests/model -I$(BUILD)/gen
WARN_HOST := -std=c99 -Wall -Wextra -Werror -Wshadow -D_POSIX_C_SOURCE=200809L
# OpenMP across rings in the reference solver (hosted side only)
OMP ?= -fopenmp
SAN := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
HOST_OPT ?= -O2 -g

ARM_CPU := -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard -mthumb
ARM_CFLAGS := $(ARM_CPU) $(WARN_FW) $(FREESTANDING) -O2 -g -ffunction-sections -fdata-sections \
              -fstack-usage -fcallgraph-info=su
ARM_LD := linker/stm32f405_ringwear.ld
ARM_LDFLAGS := $(ARM_CPU) -nostdlib -T $(ARM_LD) -Wl,--gc-sections -Wl,--print-memory-usage \
               -Wl,--fatal-warnings -Wl,--no-warn-rwx-segments
# the test image holds the reference tables: it gets the whole chip, not the ECU budgets
ARM_TEST_LDFLAGS := -Wl,--defsym=RW_FLASH_BUDGET=1024K -Wl,--defsym=RW_RAM_BUDGET=128K \
                    -Wl,--defsym=RW_STACK_SIZE=16K

# ---------------------------------------------------------------- outputs
RINGSIM      := $(BUILD)/ringsim
GEN_REFS     := $(BUILD)/host/gen_refs
REFS_H       := $(BUILD)/gen/rw_refs.h
GEN_CAL      := $(BUILD)/host/gen_cal
STUDY_INI    := host_sim/engines/study_5ring.ini
CAL_H        := $(BUILD)/gen/rw_cal_study.h
TRACE_H      := $(BUILD)/gen/rw_trace_study.h
UNIT_HOST    := $(BUILD)/tests/unit_host
HOST_TESTS   := $(patsubst tests/host/%.c,$(BUILD)/tests/%,$(HOST_TEST_SRC))
ARM_ELF      := $(BUILD)/arm/ringwear.elf
ARM_TEST_ELF := $(BUILD)/arm/unit_target.elf
ARM_OBJ      := $(patsubst %.c,$(BUILD)/arm/obj/%.o,$(MODEL_SRC) $(FW_SRC) $(FW_ARM_SRC))
HOST_FW_OBJ  := $(patsubst %.c,$(BUILD)/host/obj/%.o,$(MODEL_SRC) $(FW_SRC) $(filter-out $(HAL_TARGET_ONLY),$(HAL_FW_SRC)))
HOSTSIM_OBJ  := $(patsubst %.c,$(BUILD)/host/obj/%.o,$(HOSTSIM_LIB_SRC))
HOST_HAL_OBJ := $(patsubst %.c,$(BUILD)/host/obj/%.o,$(HAL_HOST_SRC))
ECU          := $(BUILD)/ringwear-ecu

.PHONY: all help test arm target-test target-test-build lint demo bench plots clean host-tests deps hil fuzz est-run
.DEFAULT_GOAL := all

all: $(if $(wildcard host_sim/ringsim.c),$(RINGSIM)) $(UNIT_HOST) $(HOST_TESTS) $(BUILD)/host/fit_gt \
     $(BUILD)/host/bench_model $(ECU) $(EST_RUN_HOST)

help:
	@echo "ringwear make targets"
	@echo "  make              build everything for the host into $(BUILD)/"
	@echo "  make test         install missing packages, run every test; ends with 'N passed, M failed'"
	@echo "  make arm          firmware for the Cortex-M4F -> $(ARM_ELF) (budgets asserted)"
	@echo "  make target-test  model+firmware unit tests on an emulated Cortex-M4F (QEMU)"
	@echo "  make lint         cppcheck, clang-tidy, freestanding/heap/stdio/recursion/VLA checks"
	@echo "  make demo         the study engine end to end, results in out/demo/"
	@echo "  make bench        instruction counts (callgrind) and code size"
	@echo "  make plots        PNG plots into out/plots/"
	@echo "  make hil          CAN hardware-in-the-loop tests on vcan (QEMU guest when the host has no vcan)"
	@echo "  make fuzz         libFuzzer run of the CAN frame decoders (FUZZ_SECONDS, default 20)"

deps:
	@bash tests/tools/ensure_deps.sh

# ---------------------------------------------------------------- host
$(BUILD)/host/obj/%.o: %.c
	@mkdir -p $(@D)
	$(CC) $(if $(filter host_sim/%,$<),$(WARN_HOST) $(OMP),$(WARN_FW) $(FREESTANDING)) $(HOST_OPT) $(INC) -Ihost_sim -MMD -MP -c $< -o $@

$(GEN_REFS): tests/model/gen_refs.c
	@mkdir -p $(@D)
	$(CC) $(WARN_HOST) -O2 $< -o $@ -lm

$(REFS_H): $(GEN_REFS)
	@mkdir -p $(@D)
	$(GEN_REFS) > $@.tmp && mv $@.tmp $@

# the estimator's calibration (film maps from the reference film solver) and the recorded
# trace of the target run, generated from the engine configuration: never hand-copied
# (not rs_play.o: it embeds the generated calibration itself)
GEN_CAL_OBJ  := $(filter-out $(BUILD)/host/obj/host_sim/rs_play.o,$(HOSTSIM_OBJ))
$(GEN_CAL): host_sim/tools/gen_cal.c $(GEN_CAL_OBJ) $(HOST_FW_OBJ) $(HOST_HAL_OBJ)
	@mkdir -p $(@D)
	$(CC) $(WARN_HOST) $(OMP) $(HOST_OPT) $(INC) -Ihost_sim $^ -o $@ -lm

$(CAL_H) $(TRACE_H) &: $(GEN_CAL) $(STUDY_INI)
	@mkdir -p $(@D)
	$(GEN_CAL) $(STUDY_INI) $(CAL_H) rw_cal_study $(TRACE_H)

# offline analysis of the face deformation's effect on the asperity load (not part of the build)
$(BUILD)/host/defl_probe: host_sim/tools/defl_probe.c $(HOSTSIM_OBJ) $(HOST_FW_OBJ) $(HOST_HAL_OBJ)
	@mkdir -p $(@D)
	$(CC) $(WARN_HOST) $(OMP) $(HOST_OPT) $(INC) -Ihost_sim $^ -o $@ -lm

$(BUILD)/host/fit_gt: host_sim/tools/fit_gt.c
	@mkdir -p $(@D)
	$(CC) -std=c99 -Wall -Wextra -O2 $< -o $@ -lm

$(BUILD)/host/bench_model: tests/bench/bench_model.c $(MODEL_SRC) $(FW_SRC)
	@mkdir -p $(@D)
	$(CC) -std=c99 -Wall -Wextra -Werror -fno-math-errno -O2 -g $(INC) tests/bench/bench_model.c $(MODEL_SRC) $(FW_SRC) -o $@

$(BUILD)/host/bench_nvm: tests/bench/bench_nvm.c $(FW_SRC) $(MODEL_SRC) hal/nvm_ram.c
	@mkdir -p $(@D)
	$(CC) -std=c99 -Wall -Wextra -Werror -fno-math-errno -O2 -g $(INC) $^ -o $@

# host-only HAL backends (Linux headers): hosted flags, not the freestanding ones
$(HOST_HAL_OBJ): $(BUILD)/host/obj/%.o: %.c
	@mkdir -p $(@D)
	$(CC) $(WARN_HOST) $(HOST_OPT) $(INC) -MMD -MP -c $< -o $@

# the ECU program: the firmware loop (same objects, firmware flags) over SocketCAN
$(ECU): host_sim/ecu/ringwear_ecu.c $(HOST_FW_OBJ) $(HOST_HAL_OBJ) $(BUILD)/host/obj/host_sim/rs_service.o $(CAL_H)
	@mkdir -p $(@D)
	$(CC) $(WARN_HOST) $(HOST_OPT) $(INC) -Ihost_sim $(filter-out %.h,$^) -o $@ -lm

# the in-process ECU of `ringsim play --can loopback` carries the generated calibration
$(BUILD)/host/obj/host_sim/rs_play.o: $(CAL_H)

# HIL peer tool (bus player, fault injector, DIAG reader) for tests/hil
HIL_TOOL := $(BUILD)/hil/rw_hil
HIL_TOOL_OBJ := $(patsubst %.c,$(BUILD)/host/obj/%.o,host_sim/rs_play.c host_sim/rs_config.c host_sim/rs_trace.c host_sim/rs_util.c host_sim/rs_service.c)
$(HIL_TOOL): tests/hil/rw_hil.c $(HIL_TOOL_OBJ) $(HOST_FW_OBJ) $(HOST_HAL_OBJ)
	@mkdir -p $(@D)
	$(CC) $(WARN_HOST) $(OMP) $(HOST_OPT) $(INC) -Ihost_sim $^ -o $@ -lm

$(RINGSIM): host_sim/ringsim.c $(HOSTSIM_OBJ) $(HOST_FW_OBJ) $(HOST_HAL_OBJ)
	@mkdir -p $(@D)
	$(CC) $(WARN_HOST) $(OMP) $(HOST_OPT) $(INC) -Ihost_sim $^ -o $@ -lm

# unit tests of model/ and firmware/, host build under ASan+UBSan (same sources as the target run)
$(UNIT_HOST): $(UNIT_SRC) tests/model/main_host.c $(MODEL_SRC) $(FW_SRC) $(HAL_UNIT_SRC) $(REFS_H) $(CAL_H) $(wildcard model/*.h firmware/*.h hal/*.h tests/*.h tests/model/*.h)
	@mkdir -p $(@D)
	$(CC) $(WARN_FW) -Wno-missing-prototypes -fno-math-errno -O1 -g $(SAN) $(INC) \
	    $(UNIT_SRC) tests/model/main_host.c $(MODEL_SRC) $(FW_SRC) $(HAL_UNIT_SRC) -o $@

# hosted test programs (tests/host/test_*.c), each under ASan+UBSan; the ones that run
# whole engine cycles (listed here) under UBSan at -O2 only: ASan makes them 3x slower,
# and the same solver code runs under ASan on small meshes in test_film/test_elastic
HOST_TESTS_WHOLE_CYCLE := test_cycle test_estimator
TEST_CFLAGS = $(if $(filter $(notdir $@),$(HOST_TESTS_WHOLE_CYCLE)),-O2 -g -fsanitize=undefined -fno-sanitize-recover=all,-O1 -g $(SAN))
$(BUILD)/tests/%: tests/host/%.c tests/rw_test.c $(HOSTSIM_LIB_SRC) $(MODEL_SRC) $(FW_SRC) $(HAL_HOST_SRC) $(HAL_UNIT_SRC) $(CAL_H) $(wildcard host_sim/*.h model/*.h firmware/*.h)
	@mkdir -p $(@D)
	$(CC) $(WARN_HOST) $(OMP) $(TEST_CFLAGS) $(INC) -Ihost_sim $< tests/rw_test.c $(HOSTSIM_LIB_SRC) $(MODEL_SRC) $(FW_SRC) $(HAL_HOST_SRC) $(HAL_UNIT_SRC) -o $@ -lm

host-tests: $(UNIT_HOST) $(HOST_TESTS)

# ---------------------------------------------------------------- Cortex-M4F
$(BUILD)/arm/obj/%.o: %.c
	@mkdir -p $(@D)
	$(ARM_CC) $(ARM_CFLAGS) $(INC) -MMD -MP -c $< -o $@

# main.c holds the generated calibration
$(BUILD)/arm/obj/firmware/arm/main.o: $(CAL_H)

arm: $(ARM_ELF)
$(ARM_ELF): $(ARM_OBJ) $(ARM_LD)
	@mkdir -p $(@D)
	$(ARM_CC) $(ARM_LDFLAGS) $(ARM_OBJ) -lgcc -Wl,-Map=$(BUILD)/arm/ringwear.map -o $@
	$(ARM_SIZE) -A $@ > $(BUILD)/arm/ringwear.size
	$(PYTHON) tests/tools/stack_report.py --root rw_reset_handler --limit-symbol RW_STACK_SIZE \
	    --map $(BUILD)/arm/ringwear.map $(patsubst %.o,%.ci,$(ARM_OBJ)) | tee $(BUILD)/arm/ringwear.stack

ARM_TEST_SRC := $(UNIT_SRC) tests/target/main_target.c hal/rw_semihost.c firmware/arm/startup.c $(MODEL_SRC) $(FW_SRC) \
                $(HAL_UNIT_SRC)
target-test-build: $(ARM_TEST_ELF)
$(ARM_TEST_ELF): $(ARM_TEST_SRC) $(ARM_LD) $(REFS_H) $(CAL_H) $(wildcard model/*.h firmware/*.h hal/*.h tests/*.h tests/model/*.h)
	@mkdir -p $(@D)
	$(ARM_CC) $(ARM_CPU) $(WARN_FW) -Wno-missing-prototypes $(FREESTANDING) -O2 -g -ffunction-sections -fdata-sections \
	    $(INC) $(ARM_TEST_SRC) $(ARM_LDFLAGS) $(ARM_TEST_LDFLAGS) -lgcc -o $@

# the estimator over the recorded study trace: target image (SysTick counts) and its host twin
EST_RUN_ELF  := $(BUILD)/arm/est_run.elf
EST_RUN_HOST := $(BUILD)/tests/est_run_host
EST_RUN_SRC  := tests/target/est_run.c $(MODEL_SRC) $(FW_SRC)
$(EST_RUN_ELF): $(EST_RUN_SRC) hal/rw_semihost.c firmware/arm/startup.c $(ARM_LD) $(CAL_H) $(TRACE_H) $(wildcard model/*.h firmware/*.h hal/*.h)
	@mkdir -p $(@D)
	$(ARM_CC) $(ARM_CPU) $(WARN_FW) -Wno-missing-prototypes $(FREESTANDING) -O2 -g -ffunction-sections -fdata-sections \
	    $(INC) $(EST_RUN_SRC) hal/rw_semihost.c firmware/arm/startup.c $(ARM_LDFLAGS) $(ARM_TEST_LDFLAGS) -lgcc -o $@
$(EST_RUN_HOST): $(EST_RUN_SRC) $(CAL_H) $(TRACE_H) $(wildcard model/*.h firmware/*.h)
	@mkdir -p $(@D)
	$(CC) $(WARN_FW) -Wno-missing-prototypes -fno-math-errno -O2 -g -DEST_RUN_HOST $(INC) $(EST_RUN_SRC) -o $@
est-run: $(EST_RUN_ELF) $(EST_RUN_HOST)

target-test: $(ARM_TEST_ELF)
	timeout 120 $(QEMU_ARM) -M netduinoplus2 -nographic -monitor none -serial null \
	    -semihosting-config enable=on,target=native -kernel $(ARM_TEST_ELF)

# ---------------------------------------------------------------- checks
LINT_FW_SRC := $(MODEL_SRC) $(FW_SRC) $(FW_ARM_SRC) $(HAL_FW_SRC)
lint: $(REFS_H)
	bash tests/tools/lint.sh $(BUILD) $(LINT_FW_SRC) -- $(HOSTSIM_LIB_SRC) $(wildcard host_sim/ringsim.c) \
	    $(HAL_HOST_SRC) host_sim/ecu/ringwear_ecu.c

test:
	@BUILD=$(BUILD) bash tests/run_all.sh

hil: $(ECU) $(HIL_TOOL) $(RINGSIM)
	@BUILD=$(BUILD) bash tests/hil/hil.sh

fuzz:
	@BUILD=$(BUILD) bash tests/fuzz/fuzz.sh

# ---------------------------------------------------------------- results
demo: deps all
	@bash tests/tools/demo.sh $(BUILD)

bench: $(BUILD)/host/bench_model $(BUILD)/host/bench_nvm $(ARM_ELF) $(EST_RUN_ELF)
	@bash tests/tools/bench.sh $(BUILD)

plots: deps all
	@bash tests/tools/plots.sh $(BUILD)

clean:
	rm -rf $(BUILD)

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
