#pragma once
// Case files (TOML, docs/design.md "Case files"): read, override with --set, validate, print.
#include <string>
#include <vector>

#include "settings.hpp"

namespace wisp {

// Reads `path`, applies each "dotted.key=value" override, checks every key and
// value, and fills the derived values. Throws InputError naming the file and key.
Settings load_case(const std::string& path, const std::vector<std::string>& overrides = {});
// The same from a case file's text (a result file's case_toml); `origin` names it in errors.
Settings load_case_text(const std::string& text, const std::string& origin, const std::vector<std::string>& overrides = {});

// The resolved settings as a complete TOML case file (every key, defaults filled in).
std::string settings_to_toml(const Settings& s);

// With ISPH and isph.preconditioner = "auto": what it chose and why, on one line ("" otherwise).
// Not part of the TOML, which holds the choice itself, so that it reads back the same.
std::string auto_preconditioner_choice(const Settings& s);

}  // namespace wisp
