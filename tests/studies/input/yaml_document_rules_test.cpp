// studies/input/yaml_document_rules: UTF-8 by RFC 3629's table (well-formed byte sequences, section 4), no
// control characters, one document, no key twice, no anchors, aliases or tags, bounded nesting. Each refused
// case names its line and column; the accepted ones show the rules do not refuse valid text.
#include "studies/input/yaml_document_rules.hpp"

#include <gtest/gtest.h>

#include <string>

#include "studies/input/input_error.hpp"

namespace ergopop::studies {
namespace {

// The message of the InputError the rules throw for `text`, or "" if it passes.
std::string error_of(const std::string& text) {
  try {
    check_yaml_document(text, "f.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlDocumentRules, AcceptsUtf8OfEveryLength) {
  // é (2 bytes), € (3), U+10FFFF and 😀 (4): RFC 3629's largest and a common supplementary character.
  EXPECT_EQ(error_of("name: caf\xc3\xa9 \xe2\x82\xac \xf4\x8f\xbf\xbf \xf0\x9f\x98\x80\n"), "");
}

TEST(YamlDocumentRules, RefusesIllFormedUtf8WithItsPlace) {
  // Overlong "/" (C0 AF), a surrogate (ED A0 80), above U+10FFFF (F4 90 80 80), a lone continuation (80),
  // a truncated sequence (E2 82 at the end): all ill-formed by RFC 3629.
  for (const std::string bad : {"\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\x80", "\xe2\x82"}) {
    EXPECT_EQ(error_of("a: 1\nname: x" + bad + "\n").rfind("f.yaml:2:8: invalid UTF-8", 0), 0U) << bad;
  }
}

TEST(YamlDocumentRules, RefusesControlCharactersRawAndEscaped) {
  EXPECT_EQ(error_of("name: a\x1b[31m\n").rfind("f.yaml:1:8: control character 0x1b", 0), 0U);
  EXPECT_EQ(error_of("name: \"a\\x07b\"\n").rfind("f.yaml:1:7: control character in 'a?b'", 0), 0U);
  EXPECT_EQ(error_of("name: \"a\\x7fb\"\n").rfind("f.yaml:1:7: control character", 0), 0U);  // DEL
  // Tab, CR LF and a line break inside a value are text (a label on one line is the parser's rule).
  EXPECT_EQ(error_of("name:\ta\r\ndescription: \"a\\nb\"\n"), "");
}

TEST(YamlDocumentRules, DuplicateKeyNamesBothLines) {
  EXPECT_EQ(error_of("a: 1\nb:\n  c: 1\n  c: 2\n"),
            "f.yaml:4:3: duplicate key 'c' (first given on line 3); a key appears once in a mapping");
  // The same key in two different mappings is fine.
  EXPECT_EQ(error_of("a: {c: 1}\nb: {c: 1}\nd: [{c: 1}, {c: 2}]\n"), "");
}

TEST(YamlDocumentRules, OneDocumentNoAnchorsAliasesOrTags) {
  EXPECT_EQ(error_of("a: 1\n---\nb: 2\n").rfind("f.yaml:2:1: a second YAML document", 0), 0U);
  EXPECT_EQ(error_of("---\na: 1\n...\n"), "");  // one explicit document
  EXPECT_EQ(error_of("a: &x 1\n").rfind("f.yaml:1:4: YAML anchors", 0), 0U);
  EXPECT_NE(error_of("a: !!int 1\n").find("explicit YAML tag"), std::string::npos);
  EXPECT_NE(error_of("? [a, b]\n: 1\n").find("used as a key"), std::string::npos);
}

TEST(YamlDocumentRules, NestingIsBounded) {
  const std::string deep(kMaxYamlDepth + 1, '[');
  EXPECT_NE(error_of("a: " + deep + std::string(kMaxYamlDepth + 1, ']') + "\n").find("nested more than 64"),
            std::string::npos);
  const std::string ok(kMaxYamlDepth - 1, '[');
  EXPECT_EQ(error_of("a: " + ok + std::string(kMaxYamlDepth - 1, ']') + "\n"), "");
}

}  // namespace
}  // namespace ergopop::studies

namespace ergopop::studies {
namespace {

TEST(YamlDocumentRules, RefusesAQuoteLeftOpenWhereItOpens) {
  // Without the rule the quoted value runs on to the end of the file and the study reports a missing key.
  EXPECT_EQ(error_of("name: \"abc\ntask:\n  duration_s: 10\n")
                .rfind("f.yaml:1:7: the quoted value opened here is not closed on its line", 0),
            0U);
  EXPECT_EQ(error_of("a: 1\nname: 'abc\nb: 2'\n").rfind("f.yaml:2:7: the quoted value opened here", 0), 0U);
  // Closed quotes with an escaped \" or a doubled '' inside, a quoted key, and a block scalar spanning lines
  // with an apostrophe in it are all accepted.
  EXPECT_EQ(error_of("name: 'it''s'\ndescription: \"a \\\" b\"\n\"key\": 1\ntext: >\n  it's long\n  text\n"),
            "");
}

}  // namespace
}  // namespace ergopop::studies
