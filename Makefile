# Thin wrapper over CMake. `make demo` and `make test` each do their own set-up (see README).
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
SCENARIO ?= scenarios/coupled_maneuver.yaml
OUT ?= out
DEBIAN_PACKAGES := cmake g++ make pkg-config libompl-dev libeigen3-dev coinor-libipopt-dev \
	libboost-dev libboost-program-options-dev libboost-serialization-dev \
	libboost-filesystem-dev libboost-system-dev libode-dev catch2 libyaml-cpp-dev python3 python3-matplotlib \
	python3-yaml libopenblas0-serial ompl-demos libglpk-dev libsuitesparse-dev \
	openmpi-bin libopenmpi-dev sqlite3 libjs-three chromium nodejs \
	r-base-core r-cran-shiny r-cran-dplyr r-cran-dbplyr r-cran-tidyr r-cran-ggplot2 r-cran-rsqlite

# `make sanitize`: the whole suite built with AddressSanitizer and UndefinedBehaviorSanitizer in its own
# build directory (cmake/FormationSanitize.cmake), under clang so that the libFuzzer harnesses are built
# and run too (SANITIZE_CXX=g++ works, without them); reports fail the test that raised them. The
# suppressions and their reasons are in tests/sanitize/. SANITIZE_EXCLUDE is a ctest -E regex of tests to
# leave out (none by default). fast_unwind_on_malloc=0: full allocation stacks through
# libraries without frame pointers (OMPL), so that a leak suppression can name the third-party function;
# OpenMPI keeps its components loaded (disable_dlclose), so that their leaks have a library to match.
# FORMATION_TEST_TIME_SCALE: the tests that check converged results stretch the time limits they give planners
# and smoothers 10-fold (tests/common/TestTimeScale.h), since the sanitized code is several times slower.
SANITIZE_DIR ?= build-sanitize
SANITIZE_CXX ?= clang++-14
SANITIZE_PACKAGES := clang-14 libclang-rt-14-dev
SANITIZE_EXCLUDE ?=
SANITIZE_ENV := FORMATION_TEST_TIME_SCALE=10 \
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1:fast_unwind_on_malloc=0 \
	OMPI_MCA_mca_base_component_disable_dlclose=1 \
	LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitize/lsan.supp:print_suppressions=0 \
	UBSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitize/ubsan.supp:print_stacktrace=1:halt_on_error=1

.PHONY: all deps configure build demo test sanitize results clean

all: build

deps:
	@bash cmake/install-deps.sh $(DEBIAN_PACKAGES)

configure: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

demo: build
	$(BUILD_DIR)/apps/formation-plan $(SCENARIO) --out $(OUT)
	/usr/bin/python3 scripts/plot_trajectory.py $(OUT)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

sanitize: deps
	@bash cmake/install-deps.sh $(SANITIZE_PACKAGES)
	cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=$(SANITIZE_CXX) \
		-DFORMATION_SANITIZE=ON
	cmake --build $(SANITIZE_DIR) -j $(JOBS)
	cd $(SANITIZE_DIR) && $(SANITIZE_ENV) ctest --output-on-failure -j $(JOBS) \
		$(if $(SANITIZE_EXCLUDE),-E '$(SANITIZE_EXCLUDE)')

# Every benchmark config -> results/logs -> results/benchmarks.db (Planner Arena) and results/tables.md; the
# coverage maps -> results/coverage; the smoother studies (benchmarks/configs/smoother_studies.txt) ->
# results/smoother; formation-ocp on scenarios/ocp -> results/ocp; then the generated part of
# docs/results.md and docs/figures/*.png.
# RESULTS_CONFIGS narrows the campaigns, e.g. RESULTS_CONFIGS=benchmarks/configs/table_3_1_*.cfg;
# NO_SMOOTHER=1 skips the smoother studies (about 30 min); MPIRUN="mpirun -np 4".
results: build
	/usr/bin/python3 scripts/make_results.py --app $(BUILD_DIR)/apps/formation-benchmark --out results \
		--coverage-app $(BUILD_DIR)/benchmarks/coverage-map --doc docs/results.md \
		$(if $(NO_SMOOTHER),,--smoother-app $(BUILD_DIR)/benchmarks/smoother-benchmark) \
		--ocp-app $(BUILD_DIR)/apps/formation-ocp \
		$(if $(MPIRUN),--mpirun "$(MPIRUN)") $(or $(RESULTS_CONFIGS),$(filter-out %/ci_smoke.cfg,$(wildcard benchmarks/configs/*.cfg)))

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_DIR) $(OUT)
