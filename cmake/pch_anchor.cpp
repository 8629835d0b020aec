// The one source of a precompiled-header group (cmake/precompiled_headers.cmake): CMake needs a
// target with a source to compile the header for; this file adds nothing to any program.
