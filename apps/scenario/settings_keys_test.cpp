#include "apps/scenario/settings_keys.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "apps/scenario/host_scenario_keys.hpp"

namespace stylet {
namespace {

enum class Shape { round, square };

struct Inner {
  double gain = 0.5;
};

struct ExampleSettings {
  double length_mm = 12.5;
  double limit_N = std::numeric_limits<double>::infinity();
  int count = 3;
  std::uint32_t force_mN = 2500;
  bool enabled = true;
  std::string label = "plain";
  Shape shape = Shape::square;
  Eigen::Vector3d offset_mm{1.0, -2.0, 0.25};
  std::vector<double> levels{1, 2};
  std::optional<double> quoted_mm;
  Inner inner;
  std::vector<Eigen::Vector3d> points_mm;

  template <typename Keys>
  static void declareKeys(Keys& k) {
    using S = ExampleSettings;
    k.number("length_mm", &S::length_mm, "mm", "A length.").above(0);
    k.number("limit_N", &S::limit_N, "N", "A limit.");
    k.integer("count", &S::count, "", "A count.").within(1, 9);
    k.integer("force_N", &S::force_mN, "N", "A force held in mN.", 1e3);
    k.boolean("enabled", &S::enabled, "On or off.");
    k.text("label", &S::label, "A label.");
    k.enumChoice("shape", &S::shape, {{"round", Shape::round}, {"square", Shape::square}}, "A shape.");
    k.vector3("offset_mm", &S::offset_mm, "mm", "An offset.").when("example.shape", {"square"});
    k.numberList("levels", &S::levels, "", "Levels.");
    k.number("quoted_mm", &S::quoted_mm, "mm", "Optional.");
    k.number(
        "inner.gain", [](auto& s) -> auto& { return s.inner.gain; }, "", "Nested.");
    k.rows("points_mm", &S::points_mm, 3, "mm", "Points.",
           [](const double* r, std::vector<Eigen::Vector3d>& m) { m.emplace_back(r[0], r[1], r[2]); });
  }
};

const KeySpec& specOf(const std::vector<KeySpec>& specs, const std::string& path) {
  for (const KeySpec& s : specs)
    if (s.path == path) return s;
  throw std::runtime_error("no key " + path);
}

TEST(SettingsKeys, EveryDefaultIsTheMembersInitialiser) {
  const SettingsKeys<ExampleSettings> keys("example", "mode", {"closed_loop"});
  const std::vector<KeySpec> specs = keys.specs();
  EXPECT_EQ(specOf(specs, "example.length_mm").default_yaml, "12.5");
  EXPECT_TRUE(specOf(specs, "example.length_mm").minimum_exclusive);
  EXPECT_EQ(specOf(specs, "example.limit_N").default_yaml, ".inf");
  EXPECT_TRUE(specOf(specs, "example.limit_N").allow_infinity) << "an infinite default must be allowed";
  EXPECT_EQ(specOf(specs, "example.count").default_yaml, "3");
  EXPECT_EQ(specOf(specs, "example.force_N").default_yaml, "2.5");
  EXPECT_EQ(specOf(specs, "example.enabled").default_yaml, "true");
  EXPECT_EQ(specOf(specs, "example.label").default_yaml, "plain");
  EXPECT_EQ(specOf(specs, "example.shape").default_yaml, "square");
  EXPECT_EQ(specOf(specs, "example.offset_mm").default_yaml, "[1, -2, 0.25]");
  EXPECT_EQ(specOf(specs, "example.levels").default_yaml, "[1, 2]");
  EXPECT_EQ(specOf(specs, "example.quoted_mm").default_yaml, "");
  EXPECT_EQ(specOf(specs, "example.inner.gain").default_yaml, "0.5");
  // The section's condition applies to keys without their own.
  EXPECT_EQ(specOf(specs, "example.count").only_when_key, "mode");
  EXPECT_EQ(specOf(specs, "example.offset_mm").only_when_key, "example.shape");
  EXPECT_TRUE(keys.defaultsThatDiffer().empty());
}

TEST(SettingsKeys, FillsEveryMemberFromTheResolvedSection) {
  const SettingsKeys<ExampleSettings> keys("example");
  const YAML::Node resolved = YAML::Load(
      "example: {length_mm: 3, limit_N: 7, count: 5, force_N: 1.25, enabled: false, label: x, shape: round, "
      "offset_mm: [0, 0, 9], levels: [4, 5, 6], quoted_mm: 0.1, inner: {gain: 2}, "
      "points_mm: [[1, 2, 3], [4, 5, 6]]}");
  const ExampleSettings s = keys.read(resolved);
  EXPECT_DOUBLE_EQ(s.length_mm, 3.0);
  EXPECT_DOUBLE_EQ(s.limit_N, 7.0);
  EXPECT_EQ(s.count, 5);
  EXPECT_EQ(s.force_mN, 1250u);
  EXPECT_FALSE(s.enabled);
  EXPECT_EQ(s.label, "x");
  EXPECT_EQ(s.shape, Shape::round);
  EXPECT_EQ(s.offset_mm, Eigen::Vector3d(0, 0, 9));
  EXPECT_EQ(s.levels, (std::vector<double>{4, 5, 6}));
  ASSERT_TRUE(s.quoted_mm.has_value());
  EXPECT_DOUBLE_EQ(*s.quoted_mm, 0.1);
  EXPECT_DOUBLE_EQ(s.inner.gain, 2.0);
  ASSERT_EQ(s.points_mm.size(), 2u);
  EXPECT_EQ(s.points_mm[1], Eigen::Vector3d(4, 5, 6));
  // Absent keys keep their initialisers.
  const ExampleSettings defaults = keys.read(YAML::Load("example: {}"));
  EXPECT_DOUBLE_EQ(defaults.length_mm, 12.5);
  EXPECT_FALSE(defaults.quoted_mm.has_value());
}

struct UnwritableDefault {
  double value = std::nan("");  // no YAML text reads back as this
  template <typename Keys>
  static void declareKeys(Keys& k) {
    k.number("value", &UnwritableDefault::value, "", "A default that does not survive being written.");
  }
};

TEST(SettingsKeys, ADefaultThatDoesNotReadBackIsFound) {
  const SettingsKeys<UnwritableDefault> keys("odd");
  EXPECT_EQ(keys.defaultsThatDiffer(), std::vector<std::string>{"odd.value"});
}

TEST(HostScenarioKeys, NoDefaultIsWrittenTwice) {
  // Every host key's default is its member's initialiser, read back exactly.
  EXPECT_EQ(hostDefaultsThatDiffer(), std::vector<std::string>{});
  for (const KeySpec& key : hostScenarioKeys())
    EXPECT_FALSE(key.path.empty() || key.doc.empty()) << key.path << ": every key is documented";
}

}  // namespace
}  // namespace stylet
