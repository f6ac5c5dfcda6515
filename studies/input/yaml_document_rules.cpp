#include "studies/input/yaml_document_rules.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <sstream>
#include <vector>

#include "studies/input/input_error.hpp"

namespace ergopop::studies {

namespace {

std::string at(const std::string& file, std::size_t line, std::size_t column) {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

std::string at(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null()) return file;
  return at(file, static_cast<std::size_t>(mark.line) + 1, static_cast<std::size_t>(mark.column) + 1);
}

bool is_refused_control(unsigned char c) {
  return (c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f;
}

// Valid UTF-8 (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF) and no control character;
// the first offending byte is reported by line and column (columns count bytes).
void check_text_bytes(const std::string& text, const std::string& file) {
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      if (is_refused_control(c)) {
        std::ostringstream code;
        code << "0x" << std::hex << static_cast<int>(c);
        throw InputError(at(file, line, column) + ": control character " + code.str() +
                         " in the file; expected printable text");
      }
      if (c == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
      ++i;
      continue;
    }
    std::size_t length = 0;
    unsigned min_code = 0;
    unsigned code = 0;
    if (c >= 0xc2 && c <= 0xdf) {
      length = 2, min_code = 0x80, code = c & 0x1fU;
    } else if (c >= 0xe0 && c <= 0xef) {
      length = 3, min_code = 0x800, code = c & 0x0fU;
    } else if (c >= 0xf0 && c <= 0xf4) {
      length = 4, min_code = 0x10000, code = c & 0x07U;
    }
    bool valid = length != 0 && i + length <= text.size();
    for (std::size_t k = 1; valid && k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      valid = (next & 0xc0U) == 0x80U;
      code = (code << 6U) | (next & 0x3fU);
    }
    valid = valid && code >= min_code && code <= 0x10ffff && !(code >= 0xd800 && code <= 0xdfff);
    if (!valid) throw InputError(at(file, line, column) + ": invalid UTF-8; expected a UTF-8 text file");
    i += length;
    ++column;
  }
}

// Walks the parser's events: one frame per open mapping or sequence.
class DocumentRules : public YAML::EventHandler {
 public:
  DocumentRules(const std::string& file, const std::string& text) : file_(file), text_(text) {
    line_starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') line_starts_.push_back(i + 1);
  }

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1)
      throw InputError(at(file_, mark) + ": a second YAML document; a study or posture file holds one");
  }
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    check_anchor(mark, anchor);
    value(mark, "");
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t /*anchor*/) override {
    throw InputError(at(file_, mark) + ": YAML aliases (*name) are not used in study or posture files; " +
                     "write the value out");
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& text) override {
    check_anchor(mark, anchor);
    check_tag(mark, tag);
    if (tag == "!") check_quote_closes_on_its_line(mark);
    for (const char c : text)
      if (is_refused_control(static_cast<unsigned char>(c)))
        throw InputError(at(file_, mark) + ": control character in '" + printable(text) +
                         "'; expected printable text");
    value(mark, text);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value /*style*/) override {
    open(mark, tag, anchor, false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value /*style*/) override {
    open(mark, tag, anchor, true);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    bool is_map = false;
    bool expecting_key = true;
    std::map<std::string, std::size_t> key_lines;  // key -> 1-based line
  };

  static std::string printable(const std::string& text) {
    std::string out;
    for (const char c : text) out += is_refused_control(static_cast<unsigned char>(c)) ? '?' : c;
    return out;
  }

  void check_anchor(const YAML::Mark& mark, YAML::anchor_t anchor) const {
    if (anchor != YAML::NullAnchor)
      throw InputError(at(file_, mark) + ": YAML anchors (&name) are not used in study or posture files");
  }
  // "?" is a plain scalar or collection, "!" a quoted scalar; anything else is an explicit tag such as !!int.
  void check_tag(const YAML::Mark& mark, const std::string& tag) const {
    if (!tag.empty() && tag != "?" && tag != "!")
      throw InputError(at(file_, mark) + ": explicit YAML tag '" + tag +
                       "' is not used in study or posture files; write the value alone");
  }

  // A quoted value closes on the line it opens: YAML lets a quoted scalar run over lines, so a forgotten
  // closing quote would swallow the keys after it and surface as a missing key far away. Block scalars
  // (`>`, `|`) are the way to write a long text.
  void check_quote_closes_on_its_line(const YAML::Mark& mark) const {
    const auto line = static_cast<std::size_t>(mark.line);
    if (mark.is_null() || line >= line_starts_.size()) return;
    const std::size_t begin = line_starts_[line];
    const std::size_t end = line + 1 < line_starts_.size() ? line_starts_[line + 1] - 1 : text_.size();
    const std::size_t open_at = begin + static_cast<std::size_t>(mark.column);
    if (open_at >= end) return;
    const char quote = text_[open_at];
    if (quote != '"' && quote != '\'') return;
    for (std::size_t i = open_at + 1; i < end; ++i) {
      if (quote == '"' && text_[i] == '\\') {
        ++i;  // an escaped character, \" among them
        continue;
      }
      if (text_[i] != quote) continue;
      if (quote == '\'' && i + 1 < end && text_[i + 1] == '\'') {
        ++i;  // '' is a quote inside a single-quoted value
        continue;
      }
      return;
    }
    throw InputError(at(file_, mark) +
                     ": the quoted value opened here is not closed on its line; expected a " + "closing " +
                     quote + " before the end of the line (a long text is a block scalar, > or |)");
  }

  // A scalar or null completes a value or, in a mapping expecting a key, is the key.
  void value(const YAML::Mark& mark, const std::string& text) {
    if (frames_.empty()) return;
    Frame& frame = frames_.back();
    if (frame.is_map && frame.expecting_key) {
      const std::size_t line = static_cast<std::size_t>(mark.line) + 1;
      const auto [earlier, inserted] = frame.key_lines.emplace(text, line);
      if (!inserted)
        throw InputError(at(file_, mark) + ": duplicate key '" + printable(text) + "' (first given on line " +
                         std::to_string(earlier->second) + "); a key appears once in a mapping");
    }
    frame.expecting_key = !frame.expecting_key || !frame.is_map;
  }

  void open(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor, bool is_map) {
    check_anchor(mark, anchor);
    check_tag(mark, tag);
    if (!frames_.empty() && frames_.back().is_map && frames_.back().expecting_key)
      throw InputError(at(file_, mark) + ": a mapping or list used as a key; expected a plain key");
    if (frames_.size() >= kMaxYamlDepth)
      throw InputError(at(file_, mark) + ": nested more than " + std::to_string(kMaxYamlDepth) +
                       " levels deep");
    frames_.push_back(Frame{is_map, true, {}});
  }

  void close() {
    frames_.pop_back();
    if (!frames_.empty() && frames_.back().is_map) frames_.back().expecting_key = true;
  }

  const std::string& file_;
  const std::string& text_;
  std::vector<std::size_t> line_starts_;  // the offset of each line's first byte
  int documents_ = 0;
  std::vector<Frame> frames_;
};

}  // namespace

void check_yaml_document(const std::string& text, const std::string& file_name) {
  check_text_bytes(text, file_name);
  std::istringstream stream(text);
  DocumentRules rules(file_name, text);
  try {
    YAML::Parser parser(stream);
    while (parser.HandleNextDocument(rules)) {
    }
  } catch (const YAML::ParserException& e) {
    throw InputError(at(file_name, e.mark) + ": invalid YAML: " + e.msg);
  }
}

}  // namespace ergopop::studies
