# The two commands a newcomer runs (demo, test; README.md "Quick start") plus deps, build, bench, fuzz.
BUILD ?= build
JOBS ?= 2
CMAKE_FLAGS ?=
DEBIAN_PACKAGES = cmake g++ make libsimbody-dev libeigen3-dev libboost-graph-dev libyaml-cpp-dev \
  libgtest-dev libcli11-dev nlohmann-json3-dev libtbb-dev libbenchmark-dev libtinyxml2-dev \
  graphviz gnuplot-nox libopenmpi-dev openmpi-bin libjs-three chromium clang-format
BTFORGE = $(BUILD)/cli/btforge
# ccache, when the machine has it, makes a rebuild of unchanged sources (a second clone, the
# sanitizer build after a branch switch) nearly free; without it the build is the same.
LAUNCHER = $(if $(shell command -v ccache 2>/dev/null),-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

.PHONY: deps configure build demo test bench clean fuzz test-sanitize format format-check

# Installs only what is missing, so a machine that has everything never touches apt.
deps:
	@missing=$$(for p in $(DEBIAN_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing missing Debian packages: $$missing"; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -q && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -q $$missing; \
	fi

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(LAUNCHER) $(if $(CI),-DBTFORGE_WERROR=ON) $(CMAKE_FLAGS)

# Everything: libraries, both executables, tests, benchmarks, examples' install test.
build: configure
	cmake --build $(BUILD) -j$(JOBS)

# Plans the tower, runs it in the symbolic world with random action failures (ticked until it
# succeeds, then under the thesis's rule, which ends an episode at the tree's first failure: the
# difference is the success-rate line) and in the physics world with drops, and evolves a
# cheaper tree from the planner's. It builds only the target `btforge` (the lean front and the
# btforge-full it hands over to, with the libraries they link): no test, no benchmark.
demo: configure
	cmake --build $(BUILD) -j$(JOBS) --target btforge
	$(BTFORGE) check domains/tower3.yaml
	$(BTFORGE) plan domains/tower3.yaml --format text
	$(BTFORGE) run domains/tower3.yaml --episodes 100 --action-failure 0.1 --seed 1
	$(BTFORGE) run domains/tower3.yaml --episodes 100 --action-failure 0.1 --seed 1 --until status --list-failures 0
	$(BTFORGE) run domains/tower3.yaml --world physics --drop 0.2 --episodes 10 --seed 1
	$(BTFORGE) evolve domains/tower3.yaml --generations 200 --seed 1

# The whole suite (slow-labelled scenarios included), then the unit tests again under
# AddressSanitizer + UndefinedBehaviorSanitizer.
test: build
	$(MAKE) format-check
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)
	$(MAKE) test-sanitize

# Every C++ file tracked by git as .clang-format says (clang-format 14, Debian's). `make format`
# rewrites them; `make format-check` lists the files that differ and fails.
CXX_SOURCES = $(shell git ls-files '*.cpp' '*.hpp')
format-check: deps
	@clang-format --dry-run --Werror $(CXX_SOURCES) 2>/dev/null || \
	  { clang-format --dry-run $(CXX_SOURCES) 2>&1 | grep -o '^[^:]*' | sort -u | sed 's/^/not formatted: /'; \
	    echo "run 'make format' and commit the result"; exit 1; }
	@echo "format-check: $(words $(CXX_SOURCES)) files as .clang-format says"

format:
	clang-format -i $(CXX_SOURCES)

# Every benchmark program; figures and commands are recorded in bench/RESULTS.md.
bench: build
	$(BUILD)/bench/bench_bt
	$(BUILD)/bench/planner/bench_planner
	$(BUILD)/bench/planner/bench_planner_blocksworld
	$(BUILD)/bench/ga/bench_ga_tower
	if [ -x $(BUILD)/bench/physics/bench_physics ]; then \
	  $(BUILD)/bench/physics/bench_physics rtf --episodes 20 && \
	  $(BUILD)/bench/physics/bench_physics rtf --episodes 50 --drop 0.2 && \
	  $(BUILD)/bench/physics/bench_physics reliability --episodes 100; fi

# The unit tests under AddressSanitizer + UndefinedBehaviorSanitizer, without the
# physics world, MPI and the slow-labelled scenarios, at -O1 for speed. Any report fails its test:
# UBSan does not recover (-fno-sanitize-recover, see CMakeLists.txt) and LeakSanitizer is on.
SANITIZE_BUILD ?= build-asan
test-sanitize: deps
	cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" $(LAUNCHER) \
	  -DBTFORGE_SANITIZE=ON -DBTFORGE_PHYSICS=OFF -DBTFORGE_MPI=OFF -DBTFORGE_BENCH=OFF $(if $(CI),-DBTFORGE_WERROR=ON)
	cmake --build $(SANITIZE_BUILD) -j$(JOBS)
	cd $(SANITIZE_BUILD) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ctest --output-on-failure -j$(JOBS) -LE slow

# libFuzzer: clang++-14, every library instrumented for coverage and sanitized, each
# target run for FUZZ_SECONDS (one process, one job) from its seed corpus in
# tests/fuzz_corpus/<target>/ with the dictionary fuzz/<target>.dict (new inputs go
# to build-fuzz/corpus/, crash/leak/timeout inputs to build-fuzz/artifacts/). Exits non-zero when
# any target found something; the artifact names the input to reproduce with.
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_TIMEOUT ?= 10
FUZZ_TARGETS = fuzz_domain fuzz_genome fuzz_xml fuzz_json fuzz_pddl fuzz_trace fuzz_checkpoint
fuzz:
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
	  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined" -DBTFORGE_SANITIZE=ON -DBTFORGE_FUZZ=ON \
	  -DBTFORGE_TESTS=OFF -DBTFORGE_BENCH=OFF -DBTFORGE_PHYSICS=OFF $(if $(CI),-DBTFORGE_WERROR=ON)
	cmake --build $(FUZZ_BUILD) -j$(JOBS) --target $(FUZZ_TARGETS)
	@failed=""; for t in $(FUZZ_TARGETS); do \
	  mkdir -p $(FUZZ_BUILD)/corpus/$$t $(FUZZ_BUILD)/artifacts/$$t; \
	  echo "== $$t: $(FUZZ_SECONDS) s"; \
	  $(FUZZ_BUILD)/fuzz/$$t -max_total_time=$(FUZZ_SECONDS) -timeout=$(FUZZ_TIMEOUT) -rss_limit_mb=2048 \
	    -max_len=4096 -print_final_stats=1 -dict=fuzz/$$t.dict -artifact_prefix=$(FUZZ_BUILD)/artifacts/$$t/ \
	    $(FUZZ_BUILD)/corpus/$$t tests/fuzz_corpus/$$t 2>$(FUZZ_BUILD)/$$t.log; \
	  rc=$$?; grep -E '^(stat::number_of_executed_units|==[0-9]+==ERROR|SUMMARY|artifact_prefix|Test unit written)' $(FUZZ_BUILD)/$$t.log; \
	  if [ $$rc -ne 0 ]; then echo "$$t: FAILED (exit $$rc), log: $(FUZZ_BUILD)/$$t.log"; failed="$$failed $$t"; fi; \
	done; \
	if [ -n "$$failed" ]; then echo "fuzz: findings in:$$failed"; exit 1; fi; echo "fuzz: all targets clean"

clean:
	rm -rf $(BUILD)
