#pragma once
// Every key a case file can hold, and which of them have no effect in a resolved case.
// The reader (io/case_file.cpp) notes each key a case sets that has none (docs/guide.md,
// "Case files": keys that belong to another choice are refused or noted, never silently
// ignored); `wisp check` lists them all; tests/test_case_keys.cpp runs every key in every
// context that can make it irrelevant, and checks that a key is noted exactly when the run
// does not depend on it.
#include <string>
#include <vector>

#include "settings.hpp"

namespace wisp {

// One key of a case file, as `wisp check --keys` prints it (docs/case-keys.md).
struct CaseKey {
    std::string key;             // dotted path; a [[probes]] table is the one key "probes"
    std::string type;            // what its value is, with its unit
    std::string default_value;   // a TOML value, or in words where it depends on other keys
    std::string allowed;         // the values the reader accepts
};

// Every key the reader reads, in the order docs/case-keys.md lists them.
const std::vector<CaseKey>& case_key_table();

// Every key by its dotted path.
const std::vector<std::string>& case_keys();

// The table as aligned columns (two spaces or more between them), one key a line.
std::string describe_case_keys();
bool is_case_key(const std::string& key);

struct InertKey {
    std::string key;
    std::string reason;   // the setting that makes it irrelevant, and why
};

// The keys whose value cannot change this run (refused keys are not listed: the reader
// has already turned them away).
std::vector<InertKey> inert_keys(const Settings& s);

}  // namespace wisp
