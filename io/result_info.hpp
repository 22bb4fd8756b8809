#pragma once
#include <iosfwd>
#include <string>

namespace wisp {
// `wisp info FILE.h5`: prints what a result file holds. Throws InputError if it is not one.
void print_result_info(const std::string& path, std::ostream& os);
}
