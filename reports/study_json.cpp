#include "reports/study_json.hpp"

#include <cerrno>
#include <cstdlib>
#include <string>

#include <ergopop/version.hpp>

namespace ergopop::reports {

using namespace studies;  // the results this layer renders

namespace {

using Json = nlohmann::ordered_json;

// A whole number (optional minus, digits) that fits stays whole ("30", not 30.0); any other as the double it
// reads as, which JSON prints at its shortest round-trip form ("1.759", "0.001" for "1e-3").
Json number_json(const std::string& text) {
  const bool negative = !text.empty() && text[0] == '-';
  const std::string digits = negative ? text.substr(1) : text;
  if (!digits.empty() && digits.find_first_not_of("0123456789") == std::string::npos) {
    errno = 0;
    if (negative) {
      const long long value = std::strtoll(text.c_str(), nullptr, 10);
      if (errno == 0) return value;
    } else {
      const unsigned long long value = std::strtoull(text.c_str(), nullptr, 10);
      if (errno == 0) return value;
    }
  }
  return std::strtod(text.c_str(), nullptr);
}

Json echo_json(const StudyEcho& echo) {
  switch (echo.kind) {
    case StudyEcho::Kind::map: {
      Json out = Json::object();
      for (std::size_t i = 0; i < echo.keys.size(); ++i) out[echo.keys[i]] = echo_json(echo.children[i]);
      return out;
    }
    case StudyEcho::Kind::sequence: {
      Json out = Json::array();
      for (const StudyEcho& item : echo.children) out.push_back(echo_json(item));
      return out;
    }
    case StudyEcho::Kind::number:
      return number_json(echo.scalar);
    case StudyEcho::Kind::text:
      return echo.scalar;
    case StudyEcho::Kind::none:
      break;
  }
  return nullptr;
}

}  // namespace

nlohmann::ordered_json study_to_json(const Study& study) {
  // A study made in code, not read from a file, has no tree to echo: its name and size only.
  if (study.echo.kind != StudyEcho::Kind::map)
    return {{"name", study.name}, {"workers", study.workers}, {"seed", study.seed}};
  Json out = echo_json(study.echo);
  // As run: `ergopop run --workers/--seed` override the file's.
  out["workers"] = study.workers;
  out["seed"] = study.seed;
  return out;
}

nlohmann::ordered_json result_header(const Study& study) {
  return {{"study", study_to_json(study)},
          {"seed", study.seed},
          {"workers", study.workers},
          {"ergopop_version", kVersion},
          {"ergopop_source_commit", kSourceCommit}};
}

}  // namespace ergopop::reports
