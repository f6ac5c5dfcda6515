#pragma once
// Reads a study file (YAML) into a Study, checking every key, type and range; errors name the
// file, line and column and what was expected. The schema is documented in studies/SCHEMA.md.
#include <string>

#include "studies/input/study.hpp"

namespace ergopop::studies {

// `text` is the file's contents, `source` the name used in errors and recorded in outputs.
Study parse_study(const std::string& text, const std::string& source);
Study load_study_file(const std::string& path);
// The study a user names: an existing file, else a built-in study by name (studies/<name>.yaml,
// compiled in); anything else is an error listing the built-in names.
Study resolve_study(const std::string& file_or_name);

}  // namespace ergopop::studies
