// The host of the unit-test programs' precompiled header (tests/CMakeLists.txt): nothing of its own.
