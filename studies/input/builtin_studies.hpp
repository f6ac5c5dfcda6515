#pragma once
// The study files shipped in studies/*.yaml, compiled into the program (cmake/embed_studies.cmake).
#include <span>
#include <string_view>

namespace ergopop::studies {

struct BuiltinStudy {
  std::string_view name;  // file name without ".yaml", e.g. "drilling"
  std::string_view yaml;
};

std::span<const BuiltinStudy> builtin_studies();

inline constexpr std::string_view kDefaultStudy = "drilling";

}  // namespace ergopop::studies
