#include "common/strict_yaml.hpp"

#include <gtest/gtest.h>

#include <string>

namespace stylet {
namespace {

// A list of `width` copies of the previous level, `levels` deep: width^levels leaves once expanded.
std::string nestedAliases(int levels, int width) {
  std::string text = "l0: &l0 [x]\n";
  for (int level = 1; level <= levels; ++level) {
    text += "l" + std::to_string(level) + ": &l" + std::to_string(level) + " [";
    for (int i = 0; i < width; ++i) text += (i ? ", *l" : "*l") + std::to_string(level - 1);
    text += "]\n";
  }
  return text;
}

std::string refusal(const std::string& text) {
  try {
    loadStrictYamlText(text, "given");
  } catch (const StrictYamlError& e) {
    return e.what();
  }
  return "";
}

TEST(StrictYaml, NestedAliasesThatExpandPastTheLimitAreRefusedWithTheirPosition) {
  // 10^9 leaves: without the bound, the duplicate-key walk alone visits every one of them.
  const std::string message = refusal(nestedAliases(9, 10));
  EXPECT_NE(message.find("given:"), std::string::npos) << message;
  EXPECT_NE(message.find("more than 100000 nodes once its aliases are expanded"), std::string::npos)
      << message;
}

TEST(StrictYaml, AliasesBelowTheLimitLoadAndShareTheirValues) {
  // 10^4 leaves plus the lists: below the bound.
  const YAML::Node root = loadStrictYamlText(nestedAliases(4, 10), "given");
  EXPECT_EQ(root["l4"].size(), 10u);
  EXPECT_EQ(root["l4"][9][9][9][9][0].as<std::string>(), "x");
}

TEST(StrictYaml, TheBoundCountsExpandedNodesNotAliases) {
  // Few aliases, but each names a large anchor: 200 aliases of a 1000-entry list are 200000 nodes.
  std::string text = "big: &big [";
  for (int i = 0; i < 1000; ++i) text += i ? ", 1" : "1";
  text += "]\nuses: [";
  for (int i = 0; i < 200; ++i) text += i ? ", *big" : "*big";
  text += "]\n";
  EXPECT_NE(refusal(text).find("more than 100000 nodes"), std::string::npos);
}

TEST(StrictYaml, AnAliasInsideItsOwnAnchorIsRefusedWhereItStands) {
  EXPECT_NE(
      refusal("a: &loop\n  b: *loop\n").find("given:2:6: an alias inside the node its own anchor names"),
      std::string::npos)
      << refusal("a: &loop\n  b: *loop\n");
}

TEST(StrictYaml, AWideSelfReferenceIsRefusedBeforeAnyWalk) {
  // A fuzzer's find: each level of the endless tree holds 8^5 nodes through other aliases, so a walk that
  // stops only at its depth limit visits two million nodes first (0.8 s here, 20 s under AddressSanitizer).
  std::string text = nestedAliases(4, 8);
  text += "loop: &loop [*l4, *l4, *l4, *l4, *l4, *l4, *l4, *l4, *loop]\n";
  EXPECT_NE(refusal(text).find("given:6:"), std::string::npos) << refusal(text);
  EXPECT_NE(refusal(text).find("an alias inside the node its own anchor names"), std::string::npos);
}

TEST(StrictYaml, NestingDeeperThanTheLimitIsRefused) {
  const std::string deep = std::string(70, '[') + std::string(70, ']');
  EXPECT_NE(refusal("a: " + deep + "\n").find("nested deeper than 64 levels"), std::string::npos);
  const std::string fine = std::string(60, '[') + std::string(60, ']');
  EXPECT_EQ(refusal("a: " + fine + "\n"), "");
}

TEST(StrictYaml, DuplicateKeysAndSecondDocumentsAreRefusedInTexts) {
  EXPECT_NE(refusal("a: 1\na: 2\n").find("given:2:1: a: duplicate key"), std::string::npos);
  EXPECT_NE(refusal("a: 1\n---\nb: 2\n").find("a second YAML document"), std::string::npos);
  EXPECT_NE(refusal("a: [1, 2\n").find("not valid YAML"), std::string::npos);
}

}  // namespace
}  // namespace stylet
