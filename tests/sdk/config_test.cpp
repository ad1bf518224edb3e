// The SDK reads the host's configuration values with the host's stride (compatibility rule 5).

#include "stylet/sdk/config.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

namespace stylet::sdk {
namespace {

// A value entry as a newer header might have it: the 4.x members, then one more.
struct NewerConfigValue {
  stylet_config_value base;
  double future_weight;
};

TEST(Config, ReadsValuesWithTheHostsStride) {
  const double first = 1.5, second[3] = {1.0, 2.0, 3.0};
  std::vector<NewerConfigValue> values(2);
  values[0].base = {"first_mm", STYLET_KEY_NUMBER, 1, &first, nullptr};
  values[1].base = {"second_mm", STYLET_KEY_VECTOR3, 3, second, nullptr};
  values[0].future_weight = values[1].future_weight = -1.0;
  stylet_config config{};
  config.struct_size = sizeof(config);
  config.value_count = 2;
  config.values = &values[0].base;
  config.value_size = sizeof(NewerConfigValue);
  const Config read(&config);
  EXPECT_DOUBLE_EQ(read.number("first_mm"), 1.5);
  EXPECT_EQ(read.vector3("second_mm"), (std::array<double, 3>{1.0, 2.0, 3.0}));
}

TEST(Config, AHostWithoutTheStrideGivesEntriesOfTheOriginalSize) {
  const double gain = 2.0, depth = 7.0;
  const stylet_config_value values[2] = {{"gain", STYLET_KEY_NUMBER, 1, &gain, nullptr},
                                         {"depth_mm", STYLET_KEY_NUMBER, 1, &depth, nullptr}};
  // A 4.1 host's struct ends at loop_period_s: value_size lies beyond its struct_size.
  stylet_config config{};
  config.struct_size = static_cast<uint32_t>(offsetof(stylet_config, value_size));
  config.value_count = 2;
  config.values = values;
  config.value_size = 12345;  // beyond struct_size: must not be read
  const Config read(&config);
  EXPECT_DOUBLE_EQ(read.number("depth_mm"), 7.0);
  EXPECT_FALSE(read.has("missing"));
}

}  // namespace
}  // namespace stylet::sdk
