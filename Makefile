# glassgen — top-level entry points. `make scene` renders, `make test` tests.
# Every target that needs packages depends on `deps`, so a fresh Debian 12
# machine needs nothing but these two commands.

SHELL      := /bin/bash
JOBS       ?= $(shell nproc)
SANITIZE   ?=
BUILD      ?= $(if $(SANITIZE),build-san,build)
BIN        := $(BUILD)/bin/glassgen
QUALITY    ?= preview
SCENE      ?= pane
SIZE       ?=
QUICK      ?=

DEBIAN_PACKAGES := povray povray-includes libcgal-dev libgmp-dev libmpfr-dev libboost-dev \
  libopenimageio-dev openimageio-tools cmake ninja-build g++ make libgtest-dev googletest \
  libbenchmark-dev libcli11-dev nlohmann-json3-dev librsvg2-bin gnuplot-nox time \
  python3 python3-numpy libxml2-utils pkg-config
# Portable SIMD with runtime dispatch (the cell kernel).
DEBIAN_PACKAGES += libhwy-dev
# PNG layers on zlib (image/png_file.cpp).
DEBIAN_PACKAGES += zlib1g-dev
# Cutting patterns: tests/pattern_test.cpp checks that Inkscape reads NAME.svg's layers.
DEBIAN_PACKAGES += inkscape
# DXF: tests/dxf_test.cpp reads NAME.dxf back with ezdxf, Debian's (0.18) and
# 1.4 from PyPI in $(BUILD)/venv (the venv needs python3-venv).
DEBIAN_PACKAGES += python3-ezdxf python3-venv
EZDXF_PYPI := ezdxf==1.4.*
# Print PDF (NAME_pattern.pdf): cairo; tests measure it with pdfinfo/pdftoppm.
DEBIAN_PACKAGES += libcairo2-dev poppler-utils
# Tiled and animated renders (scripts/render_tiles.sh, scripts/animate.sh):
# GNU parallel, rsync for its --basefile/--return; sshd and Slurm (munge, slurmctld,
# slurmd) for the tests that start a loopback sshd and a private one-node cluster.
DEBIAN_PACKAGES += parallel rsync openssh-client openssh-server slurm-wlm

.PHONY: all deps build test scene scenes bench fuzz clean
all: build

# Install only what is missing (dpkg -s is cheap; apt-get update only when needed).
deps:
	@missing=""; for p in $(DEBIAN_PACKAGES); do \
	  dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "make deps: installing$$missing"; \
	  SUDO=""; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $$missing; \
	fi

$(BUILD)/build.ninja: CMakeLists.txt | deps
	cmake -S . -B $(BUILD) -G Ninja -DGLASSGEN_SANITIZE=$(SANITIZE)

build: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

# ezdxf 1.4 for tests/dxf_test.cpp (pip is a no-op when it is already there).
$(BUILD)/venv/.ezdxf: Makefile | deps
	/usr/bin/python3 -m venv $(BUILD)/venv
	$(BUILD)/venv/bin/pip install -q --disable-pip-version-check '$(EZDXF_PYPI)'
	touch $@

test: build $(BUILD)/venv/.ezdxf
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

scene: build
	@QUALITY=$(QUALITY) SIZE=$(SIZE) BUILD=$(BUILD) scenes/render.sh $(SCENE)

scenes: build
	@for s in pane church turtle lamp; do [ -f scenes/$$s.pov ] || continue; \
	  QUALITY=$(QUALITY) SIZE=$(SIZE) BUILD=$(BUILD) scenes/render.sh $$s || exit 1; done

bench: build
	@QUICK=$(QUICK) BUILD=$(BUILD) generator/bench/run.sh

# Fuzzing: make fuzz [FUZZ_SECONDS=60] [FUZZ_TARGETS="options cells"]. Each
# libFuzzer target (generator/fuzz/fuzz_*.cpp, clang + ASan + UBSan) runs for
# FUZZ_SECONDS from the committed seed corpus; new inputs go to
# build-fuzz/corpus/TARGET, crashes to build-fuzz/crashes/ (copy one into
# generator/fuzz/regressions/TARGET/ so the test suite keeps it).
FUZZ_SECONDS ?= 60
FUZZ_TARGETS ?= options palette layout cells
FUZZ_PACKAGES := clang libclang-rt-14-dev
fuzz: deps
	@missing=""; for p in $(FUZZ_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then echo "make fuzz: installing$$missing"; SUDO=""; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $$missing; fi
	@[ -f build-fuzz/build.ninja ] || cmake -S generator/fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++
	cmake --build build-fuzz -j $(JOBS)
	@mkdir -p build-fuzz/crashes; status=0; \
	for t in $(FUZZ_TARGETS); do mkdir -p build-fuzz/corpus/$$t; \
	  echo "make fuzz: fuzz_$$t for $(FUZZ_SECONDS) s"; \
	  ASAN_OPTIONS=detect_leaks=0 build-fuzz/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -timeout=20 -rss_limit_mb=4096 \
	    -max_len=4096 -print_final_stats=1 -artifact_prefix=build-fuzz/crashes/$$t- \
	    build-fuzz/corpus/$$t generator/fuzz/corpus/$$t generator/fuzz/regressions/$$t \
	    > build-fuzz/fuzz_$$t.log 2>&1 || { status=1; echo "make fuzz: fuzz_$$t FOUND A PROBLEM: build-fuzz/fuzz_$$t.log"; \
	    grep -E "fuzz_$$t:|ERROR|SUMMARY|Test unit written" build-fuzz/fuzz_$$t.log | head -5; }; \
	  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" build-fuzz/fuzz_$$t.log | tr '\n' ' '; echo; \
	done; exit $$status

# Tiled render: make render-tiles SCENE=church QUALITY=final SIZE=6000x4000 TILES=4x4
#   [HOSTS=host1,host2] [ENGINE=slurm]; options in scripts/render_tiles.sh --help.
TILES   ?= 2x2
ENGINE  ?= parallel
HOSTS   ?=
FRAMES  ?= 24
.PHONY: render-tiles animate
render-tiles: build
	@QUALITY=$(QUALITY) SIZE=$(SIZE) TILES=$(TILES) ENGINE=$(ENGINE) HOSTS=$(HOSTS) BUILD=$(BUILD) \
	  scripts/render_tiles.sh $(SCENE)

# Animation (clock 0..1 over the frames): make animate SCENE=church FRAMES=48 [ENGINE=..] [HOSTS=..]
animate: build
	@QUALITY=$(QUALITY) SIZE=$(SIZE) FRAMES=$(FRAMES) ENGINE=$(ENGINE) HOSTS=$(HOSTS) BUILD=$(BUILD) \
	  scripts/animate.sh $(SCENE)

clean:
	rm -rf build build-san
