# HydroGenerator build, demo and test entry points.
#   make fmu          -> target/fmu/*.fmu: the generator and its plant partners, Linux binaries
#                        (glibc >= 2.17, stripped; debug info in target/fmu/bin/linux64/*.debug)
#   make fmu-win64    -> the same FMUs with binaries/win64 added (cross-built in a Debian root)
#   make release-all  -> every FMU with every platform, and their sizes
#   make demo         -> out/demo.csv, out/demo.png (default machine simulated with fmpy) and the
#                        CLI's pictures out/*.svg, *.png (make demo-plots alone: no FMU, no Python)
#   make bench        -> target/bench/report.md and .json (speed, side by side; not a test)
#   make readme-img   -> docs/img/*.svg, the README's pictures
#   make test         -> Rust tests (property-based FMI sequences and the 60 s soak included), C ABI
#                        signature test, valgrind memcheck of every FMU (test-memcheck), Python
#                        tests (fmpy, libcosim), old-distribution test (test-portability), Windows
#                        test under Wine (test-win64)
#   make soak         -> 1 h of simulated time of every preset with random inputs and rollbacks
#   make fuzz         -> every cargo-fuzz target for FUZZ_SECONDS (nightly toolchain, cargo-fuzz)
# Only the Rust toolchain and Python 3 are needed; Python packages go to .venv (pinned), the zig
# linker, cargo-zigbuild and the Debian roots to $(HG_CACHE) (outside the clone, pinned versions).
PYTHON ?= python3
VENV   := .venv
VPY    := $(VENV)/bin/python
CARGO  ?= cargo
FMU_DIR := target/fmu/HydroGenerator
FMU    := target/fmu/HydroGenerator.fmu
CLI    := target/release/hydrogenerator

.PHONY: all fmu demo demo-plots readme-img test test-lint test-rust browser test-c test-python venv demo-venv model-description bench study \
  study-monte-carlo clean fmu-win64 fmu-debug release-all test-portability test-win64 linux-lib win64-lib \
  zig-toolchain portability-harness test-memcheck soak fuzz

all: fmu

# One .venv serves the demo and the tests. `make demo` installs only the small pinned set the
# demo needs (python/requirements-demo.txt: fmpy, numpy, matplotlib) and the package
# `hydrogenerator` (editable, from pyproject.toml); `make venv` (and so `make test`) adds the rest
# of the pinned set on top of it (python/requirements.txt: pytest, libcosimpy, dask, pandas, ...;
# python/requirements-bearing.txt: ROSS and its dependencies for the bearing comparison).
PIP := $(VPY) -m pip install --quiet --disable-pip-version-check

$(VPY):
	$(PYTHON) -m venv $(VENV)

$(VENV)/.demo-installed: python/requirements-demo.txt pyproject.toml | $(VPY)
	$(PIP) -r python/requirements-demo.txt
	$(PIP) --no-deps -e .
	touch $@

$(VENV)/.installed: $(VENV)/.demo-installed python/requirements.txt python/requirements-bearing.txt
	$(PIP) -r python/requirements.txt -r python/requirements-bearing.txt
	touch $@

venv: $(VENV)/.installed

demo-venv: $(VENV)/.demo-installed

release:
	$(CARGO) build --release --locked

# ---------------------------------------------------------------------------- portable binaries
# Linux: the library is linked by zig (cargo-zigbuild) against the glibc 2.17 symbol set, the
# manylinux2014 floor, with zig's unwinder linked statically (panic = "unwind" still works:
# test-portability checks a panic is caught). The .so is stripped; its debug information stays
# beside it in <lib>.debug, found by debuggers and profilers through the .gnu_debuglink.
# Windows: tools/win64.sh cross-builds in a Debian trixie root (make fmu-win64).
HG_CACHE ?= $(HOME)/.cache/hydrogenerator
export HG_CACHE
ZIG_VERSION      := 0.15.2
ZIGBUILD_VERSION := 0.25.0
ZIG_HOME         := $(HG_CACHE)/ziglang-$(ZIG_VERSION)
ZIGBUILD_HOME    := $(HG_CACHE)/cargo-zigbuild-$(ZIGBUILD_VERSION)
ZIG_PATH         := $(ZIG_HOME)/ziglang:$(ZIGBUILD_HOME)/bin:$(PATH)
GLIBC_FLOOR      := 2.17
LINUX_TARGET     := x86_64-unknown-linux-gnu
LBUILD           := target/$(LINUX_TARGET)/release
LCLI             := $(LBUILD)/hydrogenerator
BIN_DIR          := target/fmu/bin
SO_FMU           := $(BIN_DIR)/linux64/libhydrogenerator.so
DLL_FMU          := $(BIN_DIR)/win64/hydrogenerator.dll
HARNESS          := target/portability/fmi2_lifecycle
FMI_HEADERS       = $(shell $(VPY) -c 'import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), "c-code"))')

$(ZIG_HOME)/.installed:
	$(PYTHON) -m pip install --quiet --disable-pip-version-check --target $(ZIG_HOME) ziglang==$(ZIG_VERSION)
	touch $@

$(ZIGBUILD_HOME)/bin/cargo-zigbuild:
	$(CARGO) install --quiet --locked --root $(ZIGBUILD_HOME) cargo-zigbuild --version $(ZIGBUILD_VERSION)

zig-toolchain: $(ZIG_HOME)/.installed $(ZIGBUILD_HOME)/bin/cargo-zigbuild

# The library, the CLI (which writes the model descriptions) and the panic probe of the tests
# (examples/panic_probe.rs), one build for the glibc floor. Always the same three: building the
# example alone would unify the dev-dependencies' features differently and rebuild the library.
linux-lib: zig-toolchain venv
	PATH="$(ZIG_PATH)" $(CARGO) zigbuild --release --locked --target $(LINUX_TARGET).$(GLIBC_FLOOR) \
	  --lib --bin hydrogenerator --example panic_probe
	mkdir -p $(BIN_DIR)/linux64
	objcopy --only-keep-debug $(LBUILD)/libhydrogenerator.so $(SO_FMU).debug
	objcopy --strip-all --add-gnu-debuglink=$(SO_FMU).debug $(LBUILD)/libhydrogenerator.so $(SO_FMU)
	$(VPY) tools/check_binary.py so $(SO_FMU) --headers $(FMI_HEADERS) --max-glibc $(GLIBC_FLOOR)

# The Windows DLL (and CLI, harness, panic probe) from the trixie root; see tools/win64.sh.
win64-lib: venv
	tools/win64.sh build

# Every FMI 2.0 FMU gets binaries/linux64, and binaries/win64 when WIN64 is set (make
# fmu-win64, release-all, and make test where a Debian root can be made). Each archive holds a
# copy of the same shared library under its own model identifier; the GUID selects the model.
# FMI 2.0 platform directories: linux64, win64; the FMI 3.0 archives (*-fmi3.fmu) take the same
# library under x86_64-linux and x86_64-windows: `fmu/package.py DIR OUT $(FMI3_BINARIES)`.
PARTNERS := HydroTurbine HydroGovernor PowerGrid HydroExciter
FMI2_BINARIES = --binary linux64=$(SO_FMU) $(if $(WIN64),--binary win64=$(DLL_FMU))
FMI3_BINARIES = --binary x86_64-linux=$(SO_FMU) $(if $(WIN64),--binary x86_64-windows=$(DLL_FMU))

# The FMI 3.0 co-simulation FMUs (second loop) take the same library (it exports fmi2* and
# fmi3*) under binaries/x86_64-linux (and x86_64-windows), with the model description written
# from the same variable tables by the same CLI: target/fmu/<id>-fmi3.fmu.
fmu: linux-lib
	$(if $(WIN64),$(MAKE) --no-print-directory win64-lib)
	@set -e; for m in HydroGenerator $(PARTNERS); do \
	  d=target/fmu/$$m; rm -rf $$d; mkdir -p $$d/documentation; \
	  $(LCLI) model-description --model $$m -o $$d/modelDescription.xml; \
	  $(LCLI) documentation --model $$m -o $$d/documentation/index.html; \
	  if [ $$m = HydroGenerator ]; then mkdir -p $$d/resources/machines; cp src/machine/presets/*.toml $$d/resources/machines/; \
	    $(LCLI) bearing-maps --output $$d/resources/bearing-maps > /dev/null; fi; \
	  $(VPY) fmu/package.py $$d target/fmu/$$m.fmu $(FMI2_BINARIES); \
	  echo "wrote target/fmu/$$m.fmu ($$(stat -c %s target/fmu/$$m.fmu) bytes; $$(ls $$d/binaries | paste -sd+); binaries/linux64/$$m.so needs glibc $$(objdump -T $$d/binaries/linux64/$$m.so | grep -o 'GLIBC_[0-9.]*' | sort -uV | tail -1 | cut -d_ -f2))"; \
	done
	@set -e; for m in HydroGenerator $(PARTNERS); do \
	  d=target/fmu/$$m-fmi3; rm -rf $$d; mkdir -p $$d/documentation; \
	  $(LCLI) model-description --fmi-version 3 --model $$m -o $$d/modelDescription.xml; \
	  $(LCLI) documentation --model $$m -o $$d/documentation/index.html; \
	  if [ $$m = HydroGenerator ]; then mkdir -p $$d/resources/machines; cp src/machine/presets/*.toml $$d/resources/machines/; \
	    cp -r target/fmu/HydroGenerator/resources/bearing-maps $$d/resources/; fi; \
	  $(VPY) fmu/package.py $$d target/fmu/$$m-fmi3.fmu $(FMI3_BINARIES); \
	  echo "wrote target/fmu/$$m-fmi3.fmu ($$(stat -c %s target/fmu/$$m-fmi3.fmu) bytes; $$(ls $$d/binaries | paste -sd+))"; \
	done

fmu-win64:
	$(MAKE) --no-print-directory fmu WIN64=1

release-all:
	$(MAKE) --no-print-directory fmu WIN64=1
	@$(VPY) tools/fmu_sizes.py target/fmu/*.fmu

# Unstripped library for profiling (perf, valgrind) without the .debug file.
fmu-debug: linux-lib
	cp $(LBUILD)/libhydrogenerator.so $(BIN_DIR)/linux64/libhydrogenerator-debug.so
	@echo "wrote $(BIN_DIR)/linux64/libhydrogenerator-debug.so (with debug information)"

# Refresh the committed model description (a test checks it matches the binary).
model-description: release
	$(CLI) model-description -o modelDescription/modelDescription.xml
	set -e; for m in $(PARTNERS); do $(CLI) model-description --model $$m -o modelDescription/$$m.xml; done
	set -e; for m in HydroGenerator $(PARTNERS); do $(CLI) model-description --fmi-version 3 --model $$m -o modelDescription/$$m-fmi3.xml; done

demo: fmu demo-venv demo-plots
	$(VPY) python/demo.py --fmu $(FMU) --out out

# The CLI's pictures (pure Rust, no Python): out/<name>.svg and .png with the printed tables in
# out/<name>.txt. campbell: the default machine's Campbell diagram; airgap: Krangfors G2's air
# gap over the steady unbalance orbit; modes: the default machine's rim modes; orbit: the hub
# orbit of the default machine with the demo's residual unbalance (G 6.3, python/demo.py);
# orbit_rig: Paper A's rig in the time domain, journals in their clearance; frf, bearing,
# harmonic: the other pictures.
PLOTS_DIR ?= out
DEMO_UNBALANCE := --set unbalance.mass=50.2 --set unbalance.radius=4.40
demo-plots: release
	mkdir -p $(PLOTS_DIR)
	@set -e; for ext in svg png; do \
	  $(CLI) campbell --points 21 --plot $(PLOTS_DIR)/campbell.$$ext > $(PLOTS_DIR)/campbell.txt; \
	  $(CLI) campbell --speed-rpm 0:250:51 --orders 1,2,52 --runaway-rpm 230 --plot $(PLOTS_DIR)/campbell_speed.$$ext > $(PLOTS_DIR)/campbell_speed.txt; \
	  $(CLI) orbit --machine paper_a_rig --plot $(PLOTS_DIR)/orbit_rig_hb.$$ext > $(PLOTS_DIR)/orbit_rig_hb.txt; \
	  $(CLI) orbit --machine krangfors_g2 --plot $(PLOTS_DIR)/orbit_g2.$$ext --airgap-plot $(PLOTS_DIR)/airgap.$$ext > $(PLOTS_DIR)/orbit_g2.txt; \
	  $(CLI) modes --plot $(PLOTS_DIR)/modes.$$ext --animate $(PLOTS_DIR)/modes_animated.svg > $(PLOTS_DIR)/modes.txt; \
	  $(CLI) orbit $(DEMO_UNBALANCE) --plot $(PLOTS_DIR)/orbit.$$ext > $(PLOTS_DIR)/orbit.txt; \
	  $(CLI) frf --plot $(PLOTS_DIR)/frf.$$ext > $(PLOTS_DIR)/frf.txt; \
	  $(CLI) bearing --machine paper_a_rig --eps 0.3 --plot $(PLOTS_DIR)/bearing.$$ext > $(PLOTS_DIR)/bearing.txt; \
	  $(CLI) harmonic --machine krangfors_g2_shapes --plot $(PLOTS_DIR)/harmonic.$$ext > $(PLOTS_DIR)/harmonic.txt; \
	  $(CLI) simulate --machine paper_a_rig --stop 0.5 --step 2e-4 --orbit-from 0.3 --orbit-plot $(PLOTS_DIR)/orbit_rig.$$ext -o $(PLOTS_DIR)/orbit_rig.csv; \
	done
	@echo "wrote $$(ls $(PLOTS_DIR)/*.svg $(PLOTS_DIR)/*.png | grep -v 'demo.png' | paste -sd' ')"

# The README's pictures (docs/img/), regenerated from the CLI: run after a change of the
# default machine or of the pictures, and commit the result.
readme-img: release
	mkdir -p docs/img
	$(CLI) campbell --points 21 --plot docs/img/campbell.svg > /dev/null
	$(CLI) orbit --machine krangfors_g2 --plot docs/img/orbit.svg --airgap-plot docs/img/airgap.svg > /dev/null
	$(CLI) modes --plot-modes 8 --plot docs/img/modes.svg > /dev/null
	$(CLI) simulate --machine paper_a_rig --stop 0.5 --step 2e-4 --orbit-from 0.3 --orbit-plot docs/img/orbit_rig.svg -o /dev/null
	$(CLI) frf --plot docs/img/frf.svg > /dev/null
	$(CLI) bearing --machine paper_a_rig --eps 0.3 --plot docs/img/bearing.svg > /dev/null
	$(CLI) harmonic --machine krangfors_g2_shapes --plot docs/img/harmonic.svg > /dev/null
	$(CLI) ump --machine krangfors_g2 --eps 0.3 --plot docs/img/ump.svg > /dev/null

# The FMUs carry the Windows DLL during the tests where a Debian root can be made (built once,
# then used by test-c, test-python and test-win64).
WIN64_AUTO = $(shell tools/root.sh check >/dev/null 2>&1 && echo 1)
test: WIN64 = $(WIN64_AUTO)
test: test-lint test-rust test-c test-memcheck test-python test-portability test-win64

# Headless Chromium for the documentation-page test (tests/documentation_page.rs): Debian's
# chromium-headless-shell, installed with apt-get where it is missing and we are root; the test
# fails without a browser under `make test` (HG_REQUIRE_BROWSER=1) and is skipped elsewhere.
browser:
	@command -v chromium-headless-shell >/dev/null 2>&1 || command -v chromium >/dev/null 2>&1 || \
	  { if [ "$$(id -u)" = 0 ]; then (DEBIAN_FRONTEND=noninteractive apt-get install -y -q chromium-headless-shell || \
	      (apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q chromium-headless-shell)) >/dev/null; \
	    else echo "browser: install chromium-headless-shell (Debian) for the documentation test"; fi; }

test-rust: browser
	HG_REQUIRE_BROWSER=1 $(CARGO) test --release --locked

# The whole crate (library, CLI, tests, examples) is clippy-clean and formatted; a new warning
# fails the suite. Crate-wide allowances and their reasons: Cargo.toml [lints.clippy].
test-lint:
	$(CARGO) fmt --check
	$(CARGO) clippy --release --locked --all-targets -- -D warnings

# The C test compiles against the official FMI 2.0 headers that fmpy ships.
test-c: fmu venv
	mkdir -p target/c-test
	gcc -std=c11 -Wall -Wextra -Werror -I target/include \
	  -I "$$($(VPY) -c 'import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), "c-code"))')" \
	  tests/c/fmi2_signatures.c -o target/c-test/fmi2_signatures -ldl
	target/c-test/fmi2_signatures $(FMU_DIR)/binaries/linux64/HydroGenerator.so \
	  "$$(sed -n 's/.*guid="\([^"]*\)".*/\1/p' $(FMU_DIR)/modelDescription.xml)" \
	  "file://$(CURDIR)/$(FMU_DIR)/resources" \
	  "$$(sed -n 's/.*name="speed" valueReference="\([0-9]*\)".*/\1/p' $(FMU_DIR)/modelDescription.xml)"
	gcc -std=c11 -Wall -Wextra -Werror -I target/include \
	  -I "$$($(VPY) -c 'import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), "c-code"))')" \
	  tests/c/fmi3_signatures.c -o target/c-test/fmi3_signatures -ldl
	target/c-test/fmi3_signatures target/fmu/HydroGenerator-fmi3/binaries/x86_64-linux/HydroGenerator.so \
	  "$$(sed -n 's/.*instantiationToken="\([^"]*\)".*/\1/p' target/fmu/HydroGenerator-fmi3/modelDescription.xml)" \
	  "$(CURDIR)/target/fmu/HydroGenerator-fmi3/resources/"
	# memory kept per load/instantiate/free/unload cycle (FMI 2.0 and 3.0): at most 1 kB
	gcc -std=c11 -D_GNU_SOURCE -O2 -Wall -Wextra -Werror \
	  -I "$$($(VPY) -c 'import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), "c-code"))')" \
	  tests/c/fmi_unload_leak.c -o target/c-test/fmi_unload_leak -ldl
	target/c-test/fmi_unload_leak $(FMU_DIR)/binaries/linux64/HydroGenerator.so \
	  "$$(sed -n 's/.*guid="\([^"]*\)".*/\1/p' $(FMU_DIR)/modelDescription.xml)" \
	  "file://$(CURDIR)/$(FMU_DIR)/resources" \
	  "$$(sed -n 's/.*instantiationToken="\([^"]*\)".*/\1/p' target/fmu/HydroGenerator-fmi3/modelDescription.xml)" \
	  200 1000


# The unload-leak harness (also run by test-memcheck under valgrind).
target/c-test/fmi_unload_leak: tests/c/fmi_unload_leak.c | venv
	mkdir -p target/c-test
	gcc -std=c11 -D_GNU_SOURCE -O2 -Wall -Wextra -Werror -I $(FMI_HEADERS) tests/c/fmi_unload_leak.c -o $@ -ldl

# Valgrind memcheck of a short life cycle of every FMU (FMI 2.0 life cycle, FMI 2.0 and 3.0
# instantiate/free/unload cycles): no leak, no invalid access, no uninitialised value beyond
# the explained entries of tools/valgrind.supp. Valgrind is installed with apt-get where
# possible, else the check is skipped with a message (tools/memcheck.sh). ~2 min.
test-memcheck: fmu portability-harness target/c-test/fmi_unload_leak
	tools/memcheck.sh $(HARNESS) target/c-test/fmi_unload_leak target/fmu/HydroGenerator $(addprefix target/fmu/,$(PARTNERS))

# 1 h of simulated time per preset at 10 ms with random bounded inputs, bit-exact rollbacks
# every 100 steps, RSS sampled (tests/soak.rs; `make test` runs 60 s of it). Several hours on a
# loaded 2-core machine (1 h of the default machine: 26 min; of paper_b: 55 min, under load);
# SOAK_PRESETS=a,b soaks only these presets, so that several processes can share the work.
SOAK_SECONDS ?= 3600
soak:
	HG_SOAK_SECONDS=$(SOAK_SECONDS) $(if $(SOAK_PRESETS),HG_SOAK_PRESETS=$(SOAK_PRESETS)) $(CARGO) test --release --locked --test soak -- --nocapture --test-threads 1

# Fuzzing (cargo-fuzz, libFuzzer, nightly): each target of fuzz/ for FUZZ_SECONDS (default
# 300 s); says so and fails where no nightly toolchain or cargo-fuzz can be had (tools/fuzz.sh).
fuzz:
	tools/fuzz.sh

test-python: fmu release venv
	$(CARGO) build --release --locked --example bench
	$(VPY) -m pytest -q python/tests

# Frequency-regulation study (docs/studies/frequency-regulation.md): Rust reference, fmpy and
# libcosim runs, comparison and plots; a few minutes.
study: fmu venv
	$(VPY) python/study/frequency_regulation.py --out target/study
	mkdir -p docs/studies/img
	cp target/study/frequency_regulation.png target/study/coupling_error.png docs/studies/img/
	cp target/study/figures.json docs/studies/frequency-regulation.json

# Tolerance Monte-Carlo study (docs/studies/tolerance-monte-carlo.md): 500 load steps of the
# default machine over manufacturing tolerances on Dask, with 1 and 2 workers; ~35 min on 2 cores.
# Re-running it after the default machine changes is this one command.
study-monte-carlo: fmu venv
	$(VPY) -m hydrogenerator.studies.tolerance_monte_carlo --out target/study-monte-carlo --docs docs/studies

# The lifecycle harness built for the glibc floor (runs on the host and in the old root).
portability-harness: $(HARNESS)

$(HARNESS): tests/c/fmi2_lifecycle.c | zig-toolchain venv
	mkdir -p target/portability
	$(ZIG_HOME)/ziglang/zig cc -target x86_64-linux-gnu.$(GLIBC_FLOOR) -std=c11 -O2 -Wall -Wextra -Werror \
	  -I $(FMI_HEADERS) tests/c/fmi2_lifecycle.c -o $(HARNESS) -ldl -lm

# Every FMU's Linux binary in a Debian 11 root against the same run on the host; skipped with a
# message where no root can be made (tools/portability.sh).
test-portability: fmu portability-harness
	tools/portability.sh $(HARNESS) $(LBUILD)/examples/libpanic_probe.so target/fmu/HydroGenerator \
	  $(addprefix target/fmu/,$(PARTNERS))

# Every FMU's Windows DLL under Wine against the Linux FMU; skipped with a message where no root
# can be made (tools/win64.sh). fmpy validates the FMUs with both platforms and lists them.
test-win64: WIN64 = $(WIN64_AUTO)
test-win64: fmu portability-harness
	@if [ -z "$(WIN64)" ]; then echo "test-win64: SKIPPED: $$(tools/root.sh check)"; exit 0; fi; \
	tools/win64.sh test target/fmu/HydroGenerator $(addprefix target/fmu/,$(PARTNERS)) && \
	$(VPY) tools/check_fmus.py --platforms linux64,win64 target/fmu/HydroGenerator.fmu $(addprefix target/fmu/,$(addsuffix .fmu,$(PARTNERS)))

# Benchmark (not a test; python/benchmarks/bench.py): target/bench/report.md and .json, every
# figure the min and median of 5 runs; BASELINE=<an earlier report.json> adds a "before" column.
BENCH_OUT ?= target/bench
bench: fmu venv
	$(CARGO) build --release --locked --example bench --bin hydrogenerator
	$(VPY) python/benchmarks/bench.py --out $(BENCH_OUT) $(if $(BASELINE),--baseline $(BASELINE)) $(if $(LABEL),--label $(LABEL))

clean:
	$(CARGO) clean
	rm -rf $(VENV) out
