# The README's two commands (demo, test) plus deps, build, bench, fuzz.
BUILD ?= build
JOBS ?= 2
CMAKE_FLAGS ?=
DEBIAN_PACKAGES = cmake g++ make libsimbody-dev libeigen3-dev libboost-graph-dev libyaml-cpp-dev \
  libgtest-dev libcli11-dev nlohmann-json3-dev libtbb-dev libbenchmark-dev libtinyxml2-dev \
  graphviz gnuplot-nox
BTFORGE = $(BUILD)/cli/btforge

.PHONY: deps build demo test bench clean fuzz test-sanitize

# Installs only what is missing, so a machine that has everything never touches apt.
deps:
	@missing=$$(for p in $(DEBIAN_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing missing Debian packages: $$missing"; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -q && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -q $$missing; \
	fi

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(if $(CI),-DBTFORGE_WERROR=ON) $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j$(JOBS)

demo: build
	$(BTFORGE) check domains/tower3.yaml
	$(BTFORGE) show domains/tower3.yaml --tree tests/data/tower3.solution.genome --format text
	$(BTFORGE) run domains/tower3.yaml --tree tests/data/tower3.solution.genome --episodes 10 --seed 1

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

bench: build
	$(BUILD)/bench/bench_bt

# libFuzzer (issue 7): clang++-14, every library instrumented for coverage and sanitized, each
# target run for FUZZ_SECONDS from its seed corpus in tests/fuzz_corpus/<target>/ (new inputs go
# to build-fuzz/corpus/, crash/leak/timeout inputs to build-fuzz/artifacts/). Exits non-zero when
# any target found something; the artifact names the input to reproduce with.
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_TIMEOUT ?= 10
FUZZ_TARGETS = fuzz_domain fuzz_genome fuzz_xml fuzz_json
fuzz:
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
	  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined" -DBTFORGE_SANITIZE=ON -DBTFORGE_FUZZ=ON \
	  -DBTFORGE_TESTS=OFF -DBTFORGE_BENCH=OFF -DBTFORGE_PHYSICS=OFF $(if $(CI),-DBTFORGE_WERROR=ON)
	cmake --build $(FUZZ_BUILD) -j$(JOBS) --target $(FUZZ_TARGETS)
	@failed=""; for t in $(FUZZ_TARGETS); do \
	  mkdir -p $(FUZZ_BUILD)/corpus/$$t $(FUZZ_BUILD)/artifacts/$$t; \
	  echo "== $$t: $(FUZZ_SECONDS) s"; \
	  $(FUZZ_BUILD)/fuzz/$$t -max_total_time=$(FUZZ_SECONDS) -timeout=$(FUZZ_TIMEOUT) -rss_limit_mb=2048 \
	    -max_len=4096 -print_final_stats=1 -artifact_prefix=$(FUZZ_BUILD)/artifacts/$$t/ \
	    $(FUZZ_BUILD)/corpus/$$t tests/fuzz_corpus/$$t 2>$(FUZZ_BUILD)/$$t.log; \
	  rc=$$?; grep -E '^(stat::number_of_executed_units|==[0-9]+==ERROR|SUMMARY|artifact_prefix|Test unit written)' $(FUZZ_BUILD)/$$t.log; \
	  if [ $$rc -ne 0 ]; then echo "$$t: FAILED (exit $$rc), log: $(FUZZ_BUILD)/$$t.log"; failed="$$failed $$t"; fi; \
	done; \
	if [ -n "$$failed" ]; then echo "fuzz: findings in:$$failed"; exit 1; fi; echo "fuzz: all targets clean"

clean:
	rm -rf $(BUILD)
