# The two commands of the README: `make test` and `make demo`. Both install what is missing first.
MVN ?= mvn -B --no-transfer-progress
JAVA_LIB_PATH := /usr/lib/jni

.PHONY: all deps build test demo videos benchmark vision-accuracy clean firmware firmware-check benchmark-serial \
  mutation mutation-protocol mutation-control mutation-vision mutation-hub mutation-firmware pi-check

all: build

deps:
	scripts/setup.sh

build: deps
	$(MVN) -DskipTests install

test: deps firmware-check
	$(MVN) install

# The ATmega328p firmware (both ELFs, size budget) and its simavr harness build/sim/glovearm_sim,
# which the Java link tests run; firmware-check adds the firmware's host unit tests and fuzzer.
firmware:
	$(MAKE) -C firmware elf size
	$(MAKE) -C sim/src/main/c

firmware-check: firmware
	$(MAKE) -C firmware test

# The built client package on an arm64 Debian 12 root under qemu (scripts/pi-check.sh; .ci/run calls
# it after `make test`, whose install step built the package). The root is cached outside the repository.
pi-check: deps
	@ls client/target/glovearm-client_*.deb sim/target/sim-*.jar >/dev/null 2>&1 || $(MVN) -DskipTests install
	scripts/pi-check.sh

# Commands/s and reply latency over the emulated 9600-bps link (docs/benchmarks.md).
benchmark-serial: firmware
	scripts/bench-serial.sh

# Mutation testing (docs/testing.md), not part of `make test`: PIT on the pure Java modules, each
# target's report in its module's target/pit-reports/<target>/index.html.
PIT := org.pitest:pitest-maven:mutationCoverage
mutation: mutation-protocol mutation-control mutation-vision mutation-hub mutation-firmware

mutation-protocol: build
	$(MVN) -pl common-protocol test-compile $(PIT)@protocol

mutation-control: build
	$(MVN) -pl client test-compile $(PIT)@control

mutation-vision: build
	$(MVN) -pl client test-compile $(PIT)@vision

mutation-hub: build
	$(MVN) -pl server test-compile $(PIT)@hub

# The firmware's host-side logic: a scripted source mutator over firmware/test's host tests.
mutation-firmware:
	scripts/mutate-firmware.py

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
