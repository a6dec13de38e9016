// Empty: the target that makes the tests' precompiled header (CMakeLists.txt).
