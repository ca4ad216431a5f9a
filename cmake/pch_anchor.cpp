// The one source file of the targets that own a precompiled header
// (cmake/precompiled_headers.cmake): CMake builds a target's header beside its sources.
