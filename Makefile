# Set-up helpers: `make run` starts the menu, `make test` runs every test. Both install what
# is missing from Debian's packages first (as root) and build with the CMake presets.
.PHONY: deps build run test format clean

deps:
	@./scripts/install-deps.sh

build: deps
	cmake --preset default
	cmake --build --preset default

run: build
	@./build/default/tmbs

test: deps
	cmake --workflow --preset default

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf build
