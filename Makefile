# footlab: thin wrappers over scripts/install-deps.sh, CMake and CTest.
#   make run    install dependencies, build, run `footlab reproduce --scale quick`
#   make test   install dependencies, build, run the whole test suite through CTest
#   make reproduce-full  the same at the thesis's scale (`--scale full`, report in report-full/)
#   make bench  build and run the Google Benchmark binaries (JSON results in build/bench-results/) and
#               the Python module's benchmark (bench/python/approx_eval.py)
#   make fuzz   build the libFuzzer targets with clang in build-fuzz/ and run each FUZZ_SECONDS (60)
#   make sanitize  build with ASan+UBSan in build-sanitize/ and run the test suite there
#   make python build the Python module and copy it into the user's site-packages (docs/python.md)
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
GENERATOR := $(shell command -v ninja >/dev/null 2>&1 && echo "-G Ninja")
REPORT ?= report
# ccache keys on paths relative to the checkout, so that clones share the cache.
export CCACHE_BASEDIR := $(CURDIR)

.PHONY: deps configure build run reproduce-full test bench fuzz sanitize python clean

deps:
	@bash scripts/install-deps.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) $(GENERATOR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

configure: deps $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

run: build
	$(BUILD)/footlab reproduce --scale quick --out $(REPORT) --jobs $(JOBS)

reproduce-full: build
	$(BUILD)/footlab reproduce --scale full --out $(REPORT)-full --jobs $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	@mkdir -p $(BUILD)/bench-results
	@for b in $(BUILD)/bench/bench_*; do \
	  [ -x "$$b" ] || continue; \
	  echo "== $$b"; \
	  "$$b" --benchmark_out=$(BUILD)/bench-results/$$(basename $$b).json --benchmark_out_format=json || exit 1; \
	done
	@if ls $(BUILD)/python/footlab*.so >/dev/null 2>&1; then \
	  echo "== bench/python/approx_eval.py"; \
	  $(BUILD)/footlab approx build --function '0.5 - sqrt(x1^2 + x2^2)' --box -1,1,-1,1 --samples 5000 \
	    --variant farthest --seed 3 -o $(BUILD)/bench-results/disc.bin >/dev/null && \
	  PYTHONPATH=$(BUILD)/python /usr/bin/python3 bench/python/approx_eval.py $(BUILD)/bench-results/disc.bin 1000000 || exit 1; \
	fi

FUZZ_SECONDS ?= 60
# -O1 with line tables only: the ASan build of the readers compiles about twice as fast as -O2 -g
# and its reports keep file and line; without NDEBUG, so that the assertions of nlohmann::json,
# Eigen and CGAL report what the input broke.
fuzz: deps
	CC=clang CXX=clang++ cmake -S . -B build-fuzz $(GENERATOR) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DFOOTLAB_FUZZ=ON -DFOOTLAB_BENCH=OFF
	cmake --build build-fuzz -j $(JOBS) --target fuzz-all
	bash scripts/fuzz.sh build-fuzz $(FUZZ_SECONDS)

sanitize: deps
	cmake -S . -B build-sanitize $(GENERATOR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFOOTLAB_SANITIZE=ON -DFOOTLAB_BENCH=OFF
	cmake --build build-sanitize -j $(JOBS)
	cd build-sanitize && LSAN_OPTIONS=suppressions=$(CURDIR)/scripts/sanitizers/lsan.supp:print_suppressions=0 ctest --output-on-failure -j $(JOBS)

python: configure
	cmake --build $(BUILD) -j $(JOBS) --target footlab_python
	@site=$$(/usr/bin/python3 -m site --user-site) && mkdir -p "$$site" && \
	  cp $(BUILD)/python/footlab*.so $(BUILD)/python/footlab.pyi "$$site"/ && echo "footlab module -> $$site"

clean:
	rm -rf $(BUILD) build-sanitize build-fuzz
