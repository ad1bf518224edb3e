#include "apps/run/column_memory.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

namespace stylet {
namespace {

TEST(ColumnMemory, EveryByteOfASmallBlockCanBeWrittenAndReadBack) {
  const ColumnMemory memory(10000);
  ASSERT_NE(memory.data(), nullptr);
  EXPECT_EQ(memory.bytes(), 10000u);
  EXPECT_FALSE(memory.hugePages());  // too small to ask for them
  auto* bytes = static_cast<unsigned char*>(memory.data());
  memory.populate(0, memory.bytes());
  for (std::size_t i = 0; i < memory.bytes(); ++i) bytes[i] = static_cast<unsigned char>(i * 7);
  for (std::size_t i = 0; i < memory.bytes(); ++i)
    ASSERT_EQ(bytes[i], static_cast<unsigned char>(i * 7)) << i;
}

TEST(ColumnMemory, ALargeBlockStartsOnA2MBBoundaryAndHoldsWhatIsWrittenInEitherHalf) {
  const std::size_t size = (std::size_t{9} << 20) + 123;  // not a whole number of huge pages
  const ColumnMemory memory(size);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(memory.data()) % (std::uintptr_t{2} << 20), 0u);
  auto* doubles = static_cast<double*>(memory.data());
  const std::size_t count = size / sizeof(double);
  memory.populate(size / 2,
                  size);  // as the second parsing thread does, while the first half faults as written
  for (std::size_t i = 0; i < count; ++i) doubles[i] = static_cast<double>(i) + 0.5;
  for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(doubles[i], static_cast<double>(i) + 0.5) << i;
  memory.populate(size - 1, size + 4096);  // a range past the end is cut to the block
}

TEST(ColumnMemory, AnEmptyBlockHasNoMemory) {
  const ColumnMemory memory(0);
  EXPECT_EQ(memory.data(), nullptr);
  EXPECT_EQ(memory.bytes(), 0u);
  memory.populate(0, 100);
}

}  // namespace
}  // namespace stylet
