#pragma once
// Every key a case file can hold, and which of them have no effect in a resolved case.
// The reader (io/case_file.cpp) notes each key a case sets that has none (README, "Case
// files": keys that belong to another choice are refused or noted, never silently
// ignored); `wisp check` lists them all; tests/test_case_keys.cpp runs every key in every
// context that can make it irrelevant, and checks that a key is noted exactly when the run
// does not depend on it.
#include <string>
#include <vector>

#include "settings.hpp"

namespace wisp {

// Every key by its dotted path; a [[probes]] table is the one key "probes".
const std::vector<std::string>& case_keys();
bool is_case_key(const std::string& key);

struct InertKey {
    std::string key;
    std::string reason;   // the setting that makes it irrelevant, and why
};

// The keys whose value cannot change this run (refused keys are not listed: the reader
// has already turned them away).
std::vector<InertKey> inert_keys(const Settings& s);

}  // namespace wisp
