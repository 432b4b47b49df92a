# Set-up helpers: `make run` starts the menu, `make test` runs every test. Both install what
# is missing from Debian's packages first (as root) and build with the CMake presets.
.PHONY: deps build run test test-sanitize format clean

deps:
	@./scripts/install-deps.sh

build: deps
	cmake --preset default
	cmake --build --preset default

run: build
	@./build/default/tmbs

test: deps
	cmake --workflow --preset default

# The whole suite again under AddressSanitizer and UndefinedBehaviorSanitizer (CI runs it).
test-sanitize: deps
	cmake --workflow --preset asan

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf build
