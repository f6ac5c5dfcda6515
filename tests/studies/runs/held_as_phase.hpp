#pragma once
// A study of a held posture (task.duration_s and task.state, studies/SCHEMA.md) rewritten as a task of one
// hold phase of the same duration and state, run once (no cycle), everything else unchanged: the fixture of
// the tests that hold a task of phases against the held posture's own route.
#include <sstream>
#include <string>
#include <vector>

namespace ergopop::studies::testing {

inline std::size_t indent_of(const std::string& line) {
  const std::size_t first = line.find_first_not_of(' ');
  return first == std::string::npos ? line.size() : first;
}

inline bool is_blank_or_comment(const std::string& line) {
  const std::size_t first = line.find_first_not_of(' ');
  return first == std::string::npos || line[first] == '#';
}

// `held` must have a top-level `task:` block with `  duration_s:` and `  state:` (a nested block) in it.
inline std::string held_as_phase(const std::string& held) {
  std::vector<std::string> lines;
  std::istringstream in(held);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::ostringstream out;
  std::string duration;
  std::vector<std::string> state;
  bool in_task = false;
  std::size_t i = 0;
  const auto emit_phase = [&] {
    out << "  phases:\n    - hold:\n        duration_s: " << duration << "\n        state:\n";
    for (const std::string& s : state) out << "      " << s << '\n';
  };
  for (; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (in_task && !is_blank_or_comment(line) && indent_of(line) == 0) {
      emit_phase();
      in_task = false;
    }
    if (line == "task:") in_task = true;
    if (in_task && line.rfind("  duration_s:", 0) == 0) {
      duration = line.substr(line.find(':') + 1);
      continue;
    }
    if (in_task && line == "  state:") {
      while (i + 1 < lines.size() && (is_blank_or_comment(lines[i + 1]) || indent_of(lines[i + 1]) > 2))
        state.push_back(lines[++i]);
      continue;
    }
    out << line << '\n';
  }
  if (in_task) emit_phase();
  return out.str();
}

}  // namespace ergopop::studies::testing
