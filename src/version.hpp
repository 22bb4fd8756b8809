#pragma once
namespace wisp {
inline constexpr const char* wisp_version = "0.1.0";
}
