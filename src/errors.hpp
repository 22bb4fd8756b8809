#pragma once
// The two kinds of failure a user meets, each with its exit status (docs/design.md):
// bad input exits 2 before anything is written; a failed run exits 1 and keeps
// every frame written before it.
#include <stdexcept>
#include <string>

namespace wisp {

struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct RunFailure : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace wisp
