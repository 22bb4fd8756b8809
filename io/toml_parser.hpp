#pragma once
// toml++ for wisp's TOML readers (case files, a result file's case_toml). Include this,
// never <toml++/toml.h> directly.
//
// toml++ 3.3.0's parser states some of its expectations as TOML_ASSERT_ASSUME: an assert
// without NDEBUG, a compiler assumption with it. Malformed input can break them: "[" then
// a line end (a table header with no key) aborts a debug build, and is undefined
// behaviour in a clang release build (found by tests/fuzz). With the asserts compiled out
// and no assumption made, the parser goes on to its own error path and reports the
// input, line and column, as a release build with g++ (no __builtin_assume) always did.
#define TOML_ASSERT(expr) static_cast<void>(0)
#pragma push_macro("NDEBUG")
#undef NDEBUG
#include <toml++/toml.h>
#pragma pop_macro("NDEBUG")
