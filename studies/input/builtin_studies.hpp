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

// The CSV clips of studies/clips/, compiled in beside the studies: a built-in study's motion phase names its
// clip as the study file does ("clips/assembly_cycle.csv") and reads it from here, from any directory.
struct BuiltinClip {
  std::string_view path;  // relative to studies/, e.g. "clips/assembly_cycle.csv"
  std::string_view text;
};

std::span<const BuiltinClip> builtin_clips();

inline constexpr std::string_view kDefaultStudy = "drilling";

}  // namespace ergopop::studies
