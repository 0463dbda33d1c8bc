# glassgen — top-level entry points. `make scene` renders, `make test` tests.
# Every target installs the Debian packages it needs (deps-*), so a fresh
# Debian 12 machine needs nothing but these commands.
#   WERROR=ON       warnings fail the build (CI: .ci/run)
#   SANITIZE=address,undefined  an ASan+UBSan build in build-san
#   TEST_JOBS=N     tests `make test` runs at once (default twice the cores)

SHELL      := /bin/bash
JOBS       ?= $(shell nproc)
# `make test` runs twice as many tests as cores: every POV-Ray process spends
# ~0.7 s of wall time on its own timers whatever the render's size (the
# suite starts ~130 of them), and a core would idle beside each.
TEST_JOBS  ?= $(shell echo $$(( 2 * $(JOBS) )))
SANITIZE   ?=
BUILD      ?= $(if $(SANITIZE),build-san,build)
BIN        := $(BUILD)/bin/glassgen
QUALITY    ?= preview
SCENE      ?= pane
SIZE       ?=
QUICK      ?=

WERROR     ?= OFF
THREADS    ?=

# ---- Debian packages, per target: `make scene` installs only what builds
# bin/glassgen and renders; render-tiles/animate, test, bench and fuzz add
# their own. One installer, $(call install,LIST), used by every target.
BUILD_PACKAGES  := cmake ninja-build g++ make pkg-config libcgal-dev libgmp-dev libmpfr-dev libboost-dev \
  libopenimageio-dev libcli11-dev nlohmann-json3-dev
# Portable SIMD with runtime dispatch (the cell kernel); PNG layers' checksums
# on libdeflate (image/png_file.cpp); the print PDF (NAME_pattern.pdf) on cairo;
# PNG photos read on libpng (image/png_read.cpp).
BUILD_PACKAGES  += libhwy-dev zlib1g-dev libdeflate-dev libcairo2-dev libpng-dev
# glassgen studio (generator/studio): its HTTP server and the shop zip.
BUILD_PACKAGES  += libcpp-httplib-dev libzip-dev
RENDER_PACKAGES := povray povray-includes
# Tiled and animated renders (scripts/render_tiles.sh, scripts/animate.sh):
# GNU parallel, rsync for its --basefile/--return, oiiotool for the contact
# sheet, ffmpeg for the video and GIF, GNU time for the per-job timings.
TILES_PACKAGES  := parallel rsync openssh-client openimageio-tools ffmpeg time
BENCH_PACKAGES  := libbenchmark-dev gnuplot-nox time python3 python3-numpy
# The photo bench (generator/bench/photo_bench.py): sample photos, SLIC, Canny.
BENCH_PACKAGES  += python3-skimage
# The suite: GoogleTest; libpng (tests/support reads PNGs with it); readers the tests check outputs with (rsvg, xmllint;
# tests/pattern_test.cpp checks that Inkscape reads NAME.svg's layers); sshd
# and Slurm (munge, slurmctld, slurmd) for the tests that start a loopback
# sshd and a private one-node cluster; bench_quick_test runs the bench.
TEST_PACKAGES   := libgtest-dev googletest libpng-dev librsvg2-bin libxml2-utils inkscape openssh-server slurm-wlm \
  $(TILES_PACKAGES) $(BENCH_PACKAGES)
# DXF: tests/dxf_test.cpp reads NAME.dxf back with ezdxf, Debian's (0.18) and
# 1.4 from PyPI in $(BUILD)/venv (the venv needs python3-venv); the print PDF
# is measured with pdfinfo/pdftoppm.
TEST_PACKAGES   += python3-ezdxf python3-venv poppler-utils
# The studio's page in a real browser: headless Chromium driven by Selenium
# (tests/studio/), test photos and pixel checks with Pillow.
TEST_PACKAGES   += chromium chromium-driver python3-selenium python3-pil
EZDXF_PYPI := ezdxf==1.4.*
# svgelements for tests/curves_cli_test.cpp (SVG arcs read back by a reader of its own).
SVGELEMENTS_PYPI := svgelements==1.9.*
FUZZ_PACKAGES   := clang libclang-rt-14-dev
DEBIAN_PACKAGES  = $(BUILD_PACKAGES) $(RENDER_PACKAGES) $(TEST_PACKAGES) $(FUZZ_PACKAGES)

# $(call install,PACKAGES): apt-get installs those missing (one dpkg-query
# for the list, 25 ms, where a dpkg -s per package took 0.5 s of every make
# scene; apt-get update only when something is missing).
define install
	@installed=" $$(dpkg-query -W -f '$${Package}=$${db:Status-Abbrev}\n' $(sort $(1)) 2>/dev/null | \
	  sed -n 's/=ii *$$//p' | tr '\n' ' ')"; \
	missing=""; for p in $(sort $(1)); do case "$$installed" in *" $$p "*) ;; *) missing="$$missing $$p";; esac; done; \
	if [ -n "$$missing" ]; then \
	  echo "make $@: installing$$missing"; \
	  SUDO=""; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $$missing; \
	fi
endef

# $(call configure,TESTS): configures BUILD when it has no build.ninja or
# the settings changed. TESTS=OFF (make scene) keeps a build folder that
# already has the tests, so scene and test never undo each other's work.
# ccache caches precompiled-header builds only with this sloppiness (its manual).
CCACHE_ENV := CCACHE_SLOPPINESS=pch_defines,time_macros
CCACHE := $(if $(shell command -v ccache),-DCMAKE_CXX_COMPILER_LAUNCHER=env;$(CCACHE_ENV);ccache)
define configure
	@tests=$(1); grep -qs '^GLASSGEN_BUILD_TESTS:BOOL=ON' $(BUILD)/CMakeCache.txt && tests=ON; \
	flags="-DGLASSGEN_BUILD_TESTS=$$tests -DGLASSGEN_SANITIZE=$(SANITIZE) -DGLASSGEN_WERROR=$(WERROR) $(CCACHE)"; \
	if [ ! -f $(BUILD)/build.ninja ] || [ "$$(cat $(BUILD)/.make-flags 2>/dev/null)" != "$$flags" ]; then \
	  cmake -S . -B $(BUILD) -G Ninja $$flags && echo "$$flags" > $(BUILD)/.make-flags; fi
endef

.PHONY: all deps deps-build deps-render deps-tiles deps-test deps-bench build build-glassgen build-tiles studio \
  test scene scenes bench fuzz clean install
all: build

deps: ; $(call install,$(DEBIAN_PACKAGES))
deps-build: ; $(call install,$(BUILD_PACKAGES))
deps-render: ; $(call install,$(BUILD_PACKAGES) $(RENDER_PACKAGES))
deps-tiles: ; $(call install,$(BUILD_PACKAGES) $(RENDER_PACKAGES) $(TILES_PACKAGES))
deps-bench: ; $(call install,$(BUILD_PACKAGES) $(RENDER_PACKAGES) $(BENCH_PACKAGES))
deps-test: ; $(call install,$(BUILD_PACKAGES) $(RENDER_PACKAGES) $(TEST_PACKAGES))

# Everything: tool, stitch, tests and benchmarks.
build: deps-test
	$(call configure,ON)
	cmake --build $(BUILD) -j $(JOBS)

# Only what a render needs: bin/glassgen (and bin/stitch for tiles).
build-glassgen: deps-render
	$(call configure,OFF)
	cmake --build $(BUILD) -j $(JOBS) --target glassgen
build-tiles: deps-tiles
	$(call configure,OFF)
	cmake --build $(BUILD) -j $(JOBS) --target glassgen stitch

# ezdxf 1.4 for tests/dxf_test.cpp, svgelements for tests/curves_cli_test.cpp
# (pip is a no-op when they are already there).
$(BUILD)/venv/.ezdxf: Makefile | deps-test
	/usr/bin/python3 -m venv $(BUILD)/venv
	$(BUILD)/venv/bin/pip install -q --disable-pip-version-check '$(EZDXF_PYPI)' '$(SVGELEMENTS_PYPI)'
	touch $@

test: build $(BUILD)/venv/.ezdxf
	cd $(BUILD) && ctest --output-on-failure -j $(TEST_JOBS)

# glassgen studio: the design page on http://127.0.0.1:8640/ (STUDIO_ARGS,
# e.g. '--port 0 --open'); renders need POV-Ray, so deps-render.
STUDIO_ARGS ?=
studio: build-glassgen
	$(BIN) studio $(STUDIO_ARGS)

# make install PREFIX=/opt/glassgen (default /usr/local; DESTDIR for staging):
# bin/glassgen, its plugins in lib/glassgen/, the POV-Ray library in
# share/glassgen/pov/.
PREFIX ?= /usr/local
install: build-glassgen
	cmake --install $(BUILD) --prefix $(PREFIX)
	@echo "make install: for POV-Ray to find stainedglass.inc from any folder, add to ~/.povray/3.7/povray.ini:"
	@echo "  Library_Path=$(PREFIX)/share/glassgen/pov"
	@echo "(a new povray.ini starts with Include_Ini=/etc/povray/3.7/povray.ini, which keeps the standard includes)"

# One render per scene and quality: BUILD/renders/SCENE_QUALITY.png.
scene: build-glassgen
	@QUALITY=$(QUALITY) SIZE=$(SIZE) THREADS=$(THREADS) BUILD=$(BUILD) PHOTO='$(PHOTO)' scenes/render.sh $(SCENE)

# Every scenes/*.pov that has a .windows file.
scenes: build-glassgen
	@for w in scenes/*.windows; do s=$$(basename $$w .windows); [ -f scenes/$$s.pov ] || continue; \
	  QUALITY=$(QUALITY) SIZE=$(SIZE) THREADS=$(THREADS) BUILD=$(BUILD) scenes/render.sh $$s || exit 1; done

# Benchmarks: generator/bench/*.cpp, one binary each, and bin/glassgen.
BENCHES := $(basename $(notdir $(wildcard generator/bench/*.cpp)))
bench: deps-bench
	$(call configure,OFF)
	cmake --build $(BUILD) -j $(JOBS) --target glassgen $(BENCHES)
	@QUICK=$(QUICK) BUILD=$(BUILD) generator/bench/run.sh

# Fuzzing: make fuzz [FUZZ_SECONDS=60] [FUZZ_TARGETS="options cells"]. Each
# libFuzzer target (generator/fuzz/fuzz_*.cpp, clang + ASan + UBSan) runs for
# FUZZ_SECONDS from the committed seed corpus; new inputs go to
# build-fuzz/corpus/TARGET, crashes to build-fuzz/crashes/ (copy one into
# generator/fuzz/regressions/TARGET/ so the test suite keeps it).
FUZZ_SECONDS ?= 60
FUZZ_TARGETS ?= options palette layout cells
fuzz: deps-build
	$(call install,$(FUZZ_PACKAGES))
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
render-tiles: build-tiles
	@QUALITY=$(QUALITY) SIZE=$(SIZE) TILES=$(TILES) ENGINE=$(ENGINE) HOSTS=$(HOSTS) THREADS=$(THREADS) \
	  BUILD=$(BUILD) scripts/render_tiles.sh $(SCENE)

# Animation (clock 0..1 over the frames): make animate SCENE=church FRAMES=48 [ENGINE=..] [HOSTS=..]
# Frames, a contact sheet, an mp4 and a small GIF in BUILD/renders/.
animate: build-tiles
	@QUALITY=$(QUALITY) SIZE=$(SIZE) FRAMES=$(FRAMES) ENGINE=$(ENGINE) HOSTS=$(HOSTS) THREADS=$(THREADS) \
	  BUILD=$(BUILD) scripts/animate.sh $(SCENE)

# Every build folder the targets make: build, build-san (SANITIZE), build-fuzz.
clean:
	rm -rf $(sort build build-san build-fuzz $(BUILD))
