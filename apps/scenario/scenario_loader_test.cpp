#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "apps/scenario/scenario.hpp"
#include "apps/scenario/scenario_schema.hpp"

namespace stylet {
namespace {

namespace fs = std::filesystem;

// Each file in tests/broken_scenarios starts with "# expect: <text>": the error it must give.
TEST(ScenarioLoader, EveryBrokenScenarioGivesItsMessage) {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator("tests/broken_scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    std::ifstream in(entry.path());
    std::string first;
    std::getline(in, first);
    ASSERT_EQ(first.rfind("# expect: ", 0), 0u) << entry.path();
    const std::string expected = first.substr(10);
    try {
      loadScenario(entry.path().string());
      ADD_FAILURE() << entry.path() << " was accepted";
    } catch (const ScenarioError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(expected), std::string::npos) << entry.path() << "\n got: " << message;
      EXPECT_EQ(message.rfind(entry.path().string(), 0), 0u)
          << "message must start with the file: " << message;
    }
    ++checked;
  }
  EXPECT_GE(checked, 20);
}

TEST(ScenarioLoader, ShippedScenariosLoadAndResolveEveryDefault) {
  const Scenario s = loadScenario("scenarios/paper/fixed_target_1.yaml");
  EXPECT_EQ(s.name, "fixed_target_1");
  EXPECT_EQ(s.steps, 210);
  EXPECT_DOUBLE_EQ(s.resolved["controller"]["sample_time_s"].as<double>(), 0.05);
  EXPECT_EQ(s.resolved["controller"]["solver"]["algorithm"].as<std::string>(), "LD_MMA");
  EXPECT_DOUBLE_EQ(s.safety.controller_deadline_s, 0.05);
  for (const KeySpec& spec : scenarioSchema()) {
    if (spec.default_yaml.empty() || !spec.only_when_key.empty()) continue;
    YAML::Node node = YAML::Clone(s.resolved);
    std::stringstream parts(spec.path);
    std::string part;
    while (std::getline(parts, part, '.')) node = node[part];
    EXPECT_TRUE(node.IsDefined()) << spec.path << " missing from the resolved scenario";
  }
}

TEST(ScenarioLoader, OverridesApplyAndAreValidated) {
  const Scenario s =
      loadScenario("scenarios/paper/fixed_target_1.yaml", {"controller.horizon=8", "steps=20"});
  EXPECT_EQ(s.steps, 20);
  EXPECT_EQ(s.resolved["controller"]["horizon"].as<int>(), 8);
  try {
    loadScenario("scenarios/paper/fixed_target_1.yaml", {"controller.horizon=-3"});
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("--set controller.horizon: controller.horizon: expected an integer"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(loadScenario("scenarios/paper/fixed_target_1.yaml", {"controller.nope=1"}), ScenarioError);
}

TEST(ScenarioLoader, DurationGivesSteps) {
  const fs::path file = fs::temp_directory_path() / "stylet_duration_test.yaml";
  std::ofstream(file)
      << "sample_time_s: 0.1\nduration_s: 2.0\nreference: {type: fixed, target_mm: [0, 0, 10]}\n";
  EXPECT_EQ(loadScenario(file.string()).steps, 20);
  fs::remove(file);
}

TEST(ScenarioLoader, MissingFileIsAnError) {
  EXPECT_THROW(loadScenario("no/such/scenario.yaml"), ScenarioError);
}

// scenarios/README.md embeds `stylet schema`; they must not drift apart.
TEST(ScenarioSchema, ReadmeDocumentsEveryKey) {
  std::ifstream in("scenarios/README.md");
  const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(readme.find(scenarioSchemaMarkdown()), std::string::npos)
      << "regenerate the table: stylet schema > the key table in scenarios/README.md";
  for (const KeySpec& spec : scenarioSchema()) {
    EXPECT_FALSE(spec.doc.empty()) << spec.path;
  }
}

}  // namespace
}  // namespace stylet
