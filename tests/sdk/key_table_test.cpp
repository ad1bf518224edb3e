// The SDK's key declarations are safe to keep, copy, move and grow (run under ASan by the sanitized tests).

#include "stylet/sdk/key_table.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace stylet::sdk {
namespace {

// A table whose strings are long enough to live on the heap (not in a std::string's own buffer).
std::unique_ptr<KeyTable> tableOfMany(int count) {
  auto table = std::make_unique<KeyTable>();
  for (int i = 0; i < count; ++i)
    table->number("section.a_rather_long_key_name_" + std::to_string(i), "mm", std::to_string(i),
                  "A documentation line long enough to leave the small-string buffer " + std::to_string(i));
  table->choice("mode", {"first_choice_of_several", "second_choice_of_several"}, "first_choice_of_several",
                "Which mode.");
  return table;
}

TEST(KeyTable, ACopyOutlivesTheOriginal) {
  std::unique_ptr<KeyTable> original = tableOfMany(40);
  const KeyTable copy = *original;
  original.reset();  // the copy must not point into the original's storage
  ASSERT_EQ(copy.size(), 41u);
  EXPECT_STREQ(copy.data()[7].path, "section.a_rather_long_key_name_7");
  EXPECT_STREQ(copy.data()[7].default_yaml, "7");
  EXPECT_STREQ(copy.data()[40].choices, "first_choice_of_several|second_choice_of_several");
}

TEST(KeyTable, ACopyAssignedOverAnotherTableReplacesIt) {
  KeyTable target;
  target.text("old", "x", "An old key.");
  {
    const std::unique_ptr<KeyTable> source = tableOfMany(3);
    target = *source;
  }
  ASSERT_EQ(target.size(), 4u);
  EXPECT_STREQ(target.data()[0].doc, "A documentation line long enough to leave the small-string buffer 0");
}

TEST(KeyTable, AMovedTableKeepsItsStrings) {
  std::unique_ptr<KeyTable> original = tableOfMany(20);
  const char* path_before = original->data()[5].path;
  const KeyTable moved = std::move(*original);
  original.reset();
  EXPECT_EQ(moved.data()[5].path, path_before);  // moved, not copied
  EXPECT_STREQ(moved.data()[5].path, "section.a_rather_long_key_name_5");
}

TEST(KeyBuilder, StaysValidWhileItsTableGrows) {
  KeyTable table;
  KeyBuilder first = table.number("gain", "1/s", "2", "Steering gain.");
  for (int i = 0; i < 1000; ++i)  // many reallocations of the key array
    table.integer("filler_" + std::to_string(i), "0", "Filler.");
  first.above(0.5).atMost(10.0).required();
  EXPECT_DOUBLE_EQ(table.data()[0].minimum, 0.5);
  EXPECT_DOUBLE_EQ(table.data()[0].maximum, 10.0);
  EXPECT_TRUE(table.data()[0].flags & STYLET_KEY_MINIMUM_EXCLUSIVE);
  EXPECT_TRUE(table.data()[0].flags & STYLET_KEY_REQUIRED);
  EXPECT_EQ(table.data()[1].flags, 0u) << "the builder changed another key";
}

}  // namespace
}  // namespace stylet::sdk
