#pragma once
// The rules a study or posture file obeys beyond YAML's own grammar, checked on the text before it becomes a
// tree (studies/SCHEMA.md, "How the YAML is read"):
//   - valid UTF-8, and no control characters (other than tab, line feed and carriage return) in the text or,
//     after escapes, in any value: names reach CSV, Markdown and the terminal;
//   - exactly one document (a second `---` document would otherwise be ignored silently);
//   - no key twice in one mapping (yaml-cpp keeps the first and drops the second silently); both lines named;
//   - only plain keys, no anchors, aliases or explicit tags (an alias can repeat a subtree without limit);
//   - a quoted value closes on the line it opens (a forgotten quote would swallow the keys after it);
//   - nesting at most kMaxYamlDepth deep.
// Each violation throws studies::InputError "file:line:col: ..." (1-based).
#include <cstddef>
#include <string>

#include "motion/input_limits.hpp"

namespace ergopop::studies {

// A study file is a few kilobytes: the limit of every text input file (motion/input_limits.hpp).
inline constexpr long long kMaxYamlFileBytes = motion::kMaxTextFileBytes;
// Studies nest five levels deep; the limit keeps a hostile file from exhausting the parser's stack.
inline constexpr std::size_t kMaxYamlDepth = 64;

void check_yaml_document(const std::string& text, const std::string& file_name);

}  // namespace ergopop::studies
