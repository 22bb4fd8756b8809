// libFuzzer target for the case-file reader and validator (io/case_file.cpp): any input
// either loads or is refused with an InputError that names the file, on one line; nothing else may
// happen (no crash, no other exception, no hang, nothing undefined under the sanitizers).
// A case that loads must also read back from its resolved TOML (what `wisp check` prints
// and result files store) to the same resolved TOML.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "case_file.hpp"
#include "errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const wisp::Settings s = wisp::load_case_text(text, "fuzz.toml");
        const std::string resolved = wisp::settings_to_toml(s);
        const std::string again = wisp::settings_to_toml(wisp::load_case_text(resolved, "resolved.toml"));
        if (again != resolved) {
            std::fprintf(stderr, "resolved TOML does not read back the same:\n%s\n---\n%s\n", resolved.c_str(), again.c_str());
            std::abort();
        }
    } catch (const wisp::InputError& e) {
        const std::string what = e.what();
        if (what.find("fuzz.toml") == std::string::npos || what.find('\n') != std::string::npos) {
            std::fprintf(stderr, "an error that does not name the file on one line: %s\n", e.what());
            std::abort();
        }
    }
    return 0;
}
