// doctest's runner and main(), compiled once and linked into every test program (each
// compiling it for itself cost about 6 s of the build a program).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
