// Empty: the target that makes the Python modules' precompiled header (CMakeLists.txt).
