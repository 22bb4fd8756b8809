#pragma once
// The two kinds of failure a user meets, each with its exit status (docs/design.md):
// bad input exits 2 before anything is written; a failed run exits 1 and keeps
// every frame written before it.
#include <stdexcept>
#include <string>

namespace wisp {

// Bad input, said on one line: a line end or control character that the input brought into
// the message (a quoted value, a token toml++ saw) is shown escaped.
struct InputError : std::runtime_error {
    explicit InputError(const std::string& message) : std::runtime_error(one_line(message)) {}

private:
    static std::string one_line(const std::string& message) {
        std::string out;
        out.reserve(message.size());
        for (const char c : message) {
            if (c == '\n') out += "\\n";
            else if (c == '\t' || static_cast<unsigned char>(c) >= 0x20) out += c;
            else out += '?';
        }
        return out;
    }
};

struct RunFailure : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace wisp
