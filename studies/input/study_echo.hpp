#pragma once
// The study as its file wrote it: every key in the file's order and every scalar as its text, so that the
// outputs echo the input itself (studies/SCHEMA.md, "The JSON result") and the echo, read back as a study,
// is the same study. Comments and layout are not kept; the values are.
#include <string>
#include <vector>

namespace ergopop::studies {

struct StudyEcho {
  enum class Kind { none, map, sequence, text, number };
  Kind kind = Kind::none;           // none: the study was not read from a file (built in code)
  std::string scalar;               // text or number as written ("1.759", "30", "1e-3")
  std::vector<std::string> keys;    // a map's keys, in the file's order
  std::vector<StudyEcho> children;  // a map's values (one per key) or a list's items
};

}  // namespace ergopop::studies
