# The two commands of the README: `make test` and `make demo`. Both install what is missing first.
MVN ?= mvn -B --no-transfer-progress
JAVA_LIB_PATH := /usr/lib/jni

.PHONY: all deps build test demo videos benchmark vision-accuracy clean

all: build

deps:
	scripts/setup.sh

build: deps
	$(MVN) -DskipTests install

test: deps
	$(MVN) install

demo: build
	scripts/demo.sh

videos: build
	scripts/generate-videos.sh

benchmark: deps
	scripts/benchmark.sh

vision-accuracy: deps
	scripts/vision-accuracy.sh

clean:
	$(MVN) clean
	rm -rf build
