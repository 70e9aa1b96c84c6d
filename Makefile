# SPDX-License-Identifier: GPL-3.0-or-later
# The two commands of the README: `make test` and `make demo`. Both install what is missing first.
MVN ?= mvn -B --no-transfer-progress
JAVA_LIB_PATH := /usr/lib/jni

.PHONY: all deps build test demo videos benchmark vision-accuracy clean firmware firmware-check benchmark-serial \
  mutation mutation-protocol mutation-control mutation-vision mutation-hub

all: build

deps:
	scripts/setup.sh

build: deps
	$(MVN) -DskipTests install

test: deps firmware-check
	scripts/test-summary.sh $(MVN) install # a short summary; the whole log in build/make-test.log

# The ATmega328p firmware (both ELFs, size budget) and its simavr harness build/sim/glovearm_sim,
# which the Java link tests run; firmware-check adds the firmware's host unit tests and fuzzer.
firmware:
	$(MAKE) -C firmware elf size
	$(MAKE) -C sim/src/main/c

firmware-check: firmware
	$(MAKE) -C firmware test

# Commands/s and reply latency over the emulated 9600-bps link (docs/benchmarks.md).
benchmark-serial: firmware
	scripts/bench-serial.sh

# Mutation testing (docs/testing.md), not part of `make test`: PIT on the pure Java modules, each
# target's report in its module's target/pit-reports/<target>/index.html.
PIT := org.pitest:pitest-maven:mutationCoverage
mutation: mutation-protocol mutation-control mutation-vision mutation-hub

mutation-protocol: build
	$(MVN) -pl common-protocol test-compile $(PIT)@protocol

mutation-control: build
	$(MVN) -pl client test-compile $(PIT)@control

mutation-vision: build
	$(MVN) -pl client test-compile $(PIT)@vision

mutation-hub: build
	$(MVN) -pl server test-compile $(PIT)@hub

demo: build firmware
	scripts/demo.sh

videos: build
	scripts/generate-videos.sh

benchmark: deps
	scripts/benchmark.sh

vision-accuracy: deps
	scripts/vision-accuracy.sh

clean:
	$(MVN) clean
	$(MAKE) -C firmware clean
	rm -rf build
