# The README's two commands (demo, test) plus deps, build, bench, fuzz.
BUILD ?= build
JOBS ?= 2
CMAKE_FLAGS ?=
DEBIAN_PACKAGES = cmake g++ make libsimbody-dev libeigen3-dev libboost-graph-dev libyaml-cpp-dev \
  libgtest-dev libcli11-dev nlohmann-json3-dev libtbb-dev libbenchmark-dev libtinyxml2-dev \
  graphviz gnuplot-nox
BTFORGE = $(BUILD)/cli/btforge

.PHONY: deps build demo test bench clean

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

clean:
	rm -rf $(BUILD)
