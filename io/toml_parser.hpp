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
#include <charconv>
#include <sstream>
#include <string>

#define TOML_ASSERT(expr) static_cast<void>(0)
#pragma push_macro("NDEBUG")
#undef NDEBUG
#include <toml++/toml.h>
#pragma pop_macro("NDEBUG")

namespace wisp {

// A value as wisp's messages and comparisons show it: strings quoted, floats in the
// shortest form that reads back the same. Arrays and tables are written here, element by
// element: toml++ 3.3.0's formatter sizes them up with static_cast<size_t>(log10(x)), which
// is undefined for a float below 0.1 (found by tests/fuzz).
inline std::string toml_text(const toml::node& n) {
    std::ostringstream os;
    if (auto s = n.value_exact<std::string>()) {
        os << '"' << *s << '"';
    } else if (auto d = n.value_exact<double>()) {
        char buf[32];
        os << std::string(buf, std::to_chars(buf, buf + sizeof buf, *d).ptr);
    } else if (const toml::array* a = n.as_array()) {
        os << '[';
        for (std::size_t k = 0; k < a->size(); ++k) os << (k ? ", " : "") << toml_text((*a)[k]);
        os << ']';
    } else if (const toml::table* t = n.as_table()) {
        os << '{';
        bool first = true;
        for (const auto& [key, value] : *t) os << (first ? "" : ", ") << key.str() << " = " << toml_text(value), first = false;
        os << '}';
    } else {
        n.visit([&](const auto& v) { os << v; });
    }
    return os.str();
}

}  // namespace wisp
