// core/Glob.h: the dialect piece by piece, and agreement with POSIX fnmatch() (what
// `ptvr bench --modes` used before) on the same table.
#include "core/Glob.h"

#include <fnmatch.h>

#include <string>

#include <gtest/gtest.h>

namespace ptvr {
namespace {

struct Case {
  const char* pattern;
  const char* text;
  bool match;
};

// The dialect, one feature per line.
const Case kCases[] = {
    // * and ?
    {"temp_*", "temp_10", true},      {"temp_*", "temp_", true},       {"temp_*", "tem", false},
    {"*a*b", "xxaxxb", true},         {"*a*b", "xxaxxbx", false},      {"*", "", true},
    {"?", "", false},                 {"a?c", "abc", true},            {"a?c", "ac", false},
    {"**x**", "x", true},             {"hapt/*", "hapt/radix/k=2", true},  // '/' is not special
    {"*", ".hidden", true},           {"", "", true},                  {"", "a", false},
    // sets and ranges
    {"t?_[0-9]*", "tx_7abc", true},   {"t?_[0-9]*", "tx_abc", false},  {"[!a]*", "b", true},
    {"[!a]*", "a", false},            {"[^a]", "b", true},             {"[^a]", "a", false},
    {"[abc]", "b", true},             {"[abc]", "d", false},           {"[]a]", "]", true},
    {"[!]a]", "]", false},            {"[!]a]", "b", true},            {"[a-]", "-", true},
    {"[-a]", "-", true},              {"[z-a]", "m", false},           {"[]-a]", "^", true},
    // classes, [.c.] and [=c=]
    {"[[:digit:]]*", "7x", true},     {"[[:digit:]]*", "x7", false},   {"[[:alpha:]_]", "_", true},
    {"[[:upper:][:digit:]]", "Q", true}, {"[[:upper:][:digit:]]", "q", false},
    {"[[:space:]]", "\t", true},      {"[[:xdigit:]]", "F", true},     {"[[:xdigit:]]", "g", false},
    {"[[:punct:]]", "/", true},       {"[![:alnum:]]", "-", true},     {"[[.a.]-c]", "b", true},
    {"[[=b=]]", "b", true},           {"[[=b=]]", "a", false},
    // escapes
    {"temp\\*", "temp*", true},       {"temp\\*", "temp_1", false},    {"\\?", "?", true},
    {"\\?", "x", false},              {"[\\]]", "]", true},            {"[a\\-z]", "-", true},
    {"[a\\-z]", "m", false},          {"\\a", "a", true},
    // ill-formed pieces: a literal '[', or nothing matches
    {"[ab", "[ab", true},             {"[ab", "a", false},             {"a[", "a[", true},
    {"a\\", "a\\", false},            {"a\\", "a", false},             {"[[:foo:]]", "f", false},
    {"[![:foo:]]", "f", false},       {"[a[:foo:]]", "a", true},       {"[[.ab.]]", "a", false},
    // bytes above 127 compare as unsigned
    {"[\x80-\xff]", "\xe9", true},    {"\xe9*", "\xe9t\xe9", true},
};

TEST(GlobTest, MatchesTheDialectPieceByPiece) {
  for (const auto& c : kCases)
    EXPECT_EQ(globMatch(c.pattern, c.text), c.match) << "pattern '" << c.pattern << "', text '" << c.text << "'";
}

TEST(GlobTest, AgreesWithFnmatch) {
  for (const auto& c : kCases)
    EXPECT_EQ(globMatch(c.pattern, c.text), fnmatch(c.pattern, c.text, 0) == 0)
        << "pattern '" << c.pattern << "', text '" << c.text << "'";
}

TEST(GlobTest, MatchesLongTextsWithoutBlowingUp) {
  // One backtrack point: many stars over a long text that almost matches stay linear-ish.
  const std::string text(20000, 'a');
  EXPECT_FALSE(globMatch("*a*a*a*a*a*b", text));
  EXPECT_TRUE(globMatch("*a*a*a*a*a*", text));
}

TEST(GlobTest, GlobCharsAreStarQuestionAndBracket) {
  EXPECT_TRUE(hasGlobChars("temp_*"));
  EXPECT_TRUE(hasGlobChars("t?"));
  EXPECT_TRUE(hasGlobChars("[ab]"));
  EXPECT_FALSE(hasGlobChars("temp_1"));
  EXPECT_FALSE(hasGlobChars("a\\b"));  // a backslash alone does not make a glob
}

}  // namespace
}  // namespace ptvr
