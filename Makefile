# cram-xform: make run (the evaluation) and make test (every test) do everything,
# installing what is missing first.  See README.md.

# SBCL's heap in MB.  Debian's SBCL defaults to 1 GB; raising it here, and only
# here, is the documented way (the Prolog benchmarks on 10^6-node trees and the
# batch evaluation need more).
SBCL_HEAP ?= 4096
SBCL = sbcl --dynamic-space-size $(SBCL_HEAP) --noinform --non-interactive --no-userinit

# The Debian packages the project uses, installed when missing.
DEBIAN_PACKAGES = sbcl make g++ pkg-config \
  cl-cffi cl-alexandria cl-fiveam cl-trivial-garbage cl-bordeaux-threads \
  cl-lparallel cl-ppcre cl-yason cl-csv cl-sqlite \
  libbullet-dev liburdfdom-dev libconsole-bridge-dev libassimp-dev libeigen3-dev \
  libosmesa6-dev libsqlite3-dev graphviz gnuplot-nox swi-prolog-nox r-base-core

NATIVE_PACKAGES = bullet-float64 urdfdom console_bridge assimp eigen3 osmesa
LIBRARY = build/libcram-xform-bullet.so
WRAPPER_SOURCES = $(wildcard bullet-wrapper/src/*.cpp)
WRAPPER_HEADERS = $(wildcard bullet-wrapper/include/*.h bullet-wrapper/src/*.hpp)
WRAPPER_OBJECTS = $(patsubst bullet-wrapper/src/%.cpp,build/obj/%.o,$(WRAPPER_SOURCES))
# C++ programs that do what a benchmark does directly against the libraries, as peers.
BENCH_PROGRAMS = $(patsubst bullet-wrapper/bench/%.cpp,build/bench/%,$(wildcard bullet-wrapper/bench/*.cpp))

# Third-party headers are system headers, so that -Werror applies to ours only;
# urdfdom's .pc names /usr/include in a roundabout way, which must not become -isystem.
NATIVE_CFLAGS = $(patsubst -I%,-isystem %,$(filter-out %/pkgconfig/../../../include,\
  $(shell pkg-config --cflags $(NATIVE_PACKAGES))))
NATIVE_LIBS = $(shell pkg-config --libs $(NATIVE_PACKAGES))
CXXFLAGS = -std=c++17 -O2 -g -fPIC -fvisibility=hidden -Wall -Wextra -Werror \
  -Ibullet-wrapper/include $(NATIVE_CFLAGS)

SCENARIO ?= 1
ITEMS ?= 4
RULES ?= none
SAMPLES ?=
SEED ?= 1
WORKERS ?= 2
OUT ?= results
SHARD ?=

.PHONY: all deps build native library lisp test run eval merge bench bench-programs clean

all: build

deps:
	@missing=""; \
	for package in $(DEBIAN_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$package 2>/dev/null | grep -q 'install ok installed' \
	    || missing="$$missing $$package"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "Installing:$$missing"; \
	  apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q $$missing; \
	fi

# A second make, so that pkg-config is asked only once the packages are there;
# the lock keeps two builds in one checkout from linking the library at once.
build: deps
	@mkdir -p build
	@flock build/.library.lock $(MAKE) --no-print-directory library
	@$(MAKE) --no-print-directory lisp

native: deps
	@mkdir -p build
	@flock build/.library.lock $(MAKE) --no-print-directory library

library: $(LIBRARY)

$(LIBRARY): $(WRAPPER_OBJECTS)
	$(CXX) -shared -o $@ $(WRAPPER_OBJECTS) $(NATIVE_LIBS)

build/obj/%.o: bullet-wrapper/src/%.cpp $(WRAPPER_HEADERS)
	@mkdir -p build/obj
	$(CXX) $(CXXFLAGS) -c -o $@ $<

lisp: $(LIBRARY)
	$(SBCL) --load tools/build.lisp

# tools/test.lisp builds the Lisp side itself, strictly; with LAYER=<layer> it
# loads and runs that layer's tests only.
test: native
	LAYER='$(LAYER)' $(SBCL) --load tools/test.lisp

run: build
	SAMPLES='$(SAMPLES)' SEED='$(SEED)' WORKERS='$(WORKERS)' OUT='$(OUT)' SHARD='$(SHARD)' \
	  $(SBCL) --load tools/run.lisp

eval: build
	SCENARIO='$(SCENARIO)' ITEMS='$(ITEMS)' RULES='$(RULES)' SAMPLES='$(SAMPLES)' \
	SEED='$(SEED)' WORKERS='$(WORKERS)' OUT='$(OUT)' SHARD='$(SHARD)' \
	  $(SBCL) --load tools/eval.lisp

# make merge FROM="dir-1 dir-2" OUT=dir: the runs of evaluations made apart
# (the shards of one) combined in OUT, with their reports.
merge: build
	FROM='$(FROM)' OUT='$(OUT)' $(SBCL) --load tools/merge.lisp

bench: build
	@$(MAKE) --no-print-directory bench-programs
	$(SBCL) --load tools/bench.lisp

bench-programs: $(BENCH_PROGRAMS)

build/bench/%: bullet-wrapper/bench/%.cpp $(LIBRARY)
	@mkdir -p build/bench
	$(CXX) $(CXXFLAGS) -o $@ $< -Lbuild -lcram-xform-bullet -Wl,-rpath,$(CURDIR)/build $(NATIVE_LIBS)

clean:
	rm -rf build
