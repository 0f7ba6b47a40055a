# The two commands a newcomer needs: `make demo` and `make test`. Both install the
# Debian packages first (scripts/install-deps.sh), then configure and build.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
ifeq ($(CI),true)
  CMAKE_FLAGS += -DHANDJOG_WERROR=ON
endif

.PHONY: all deps test-deps configure build test demo clean

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo $(CMAKE_FLAGS) >/dev/null

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

# the tests also need what only they use (headless Chromium)
test-deps:
	@bash scripts/install-deps.sh --test

test: test-deps build
	@cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

demo: build
	@$(BUILD)/bin/handjog scenario scenarios/demo.yaml --out out/demo

clean:
	rm -rf $(BUILD) out
