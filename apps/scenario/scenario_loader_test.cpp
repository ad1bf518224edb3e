#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "apps/scenario/host_scenario_keys.hpp"
#include "apps/scenario/plugin_keys.hpp"
#include "apps/scenario/scenario.hpp"
#include "plugins/plugin_loader.hpp"

// This test opens stylet-media.so (the camera scenarios) and stylet-mesh.so (the meshes) in one process,
// where LeakSanitizer's scan of dynamic thread-local storage crashes at exit (glibc 2.36): it does not scan
// TLS here (what system libraries keep only there is suppressed in scripts/lsan.supp). Read only in sanitizer
// builds.
extern "C" const char* __lsan_default_options() { return "use_tls=0"; }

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
  EXPECT_FALSE(s.resolved["controller"]["sample_time_s"])
      << "no default: the MPC predicts at the loop period";
  // auto: LD_MMA in the paper's virtual input space, the one the paper's figures were measured with.
  EXPECT_EQ(s.resolved["controller"]["solver"]["algorithm"].as<std::string>(), "auto");
  EXPECT_EQ(s.resolved["controller"]["max_tension_rate_N_per_s"].as<double>(), 20.0);
  EXPECT_DOUBLE_EQ(s.safety.controller_deadline_s, 0.05);
  std::vector<KeySpec> keys = hostScenarioKeys();
  for (const auto& spec : keySpecsOf(inspectPlugin(PluginKind::driver, "geometric").keys, "plant"))
    keys.push_back(spec);
  for (const auto& spec :
       keySpecsOf(inspectPlugin(PluginKind::controller, "bilinear_mpc").keys, "controller"))
    keys.push_back(spec);
  for (const KeySpec& spec : keys) {
    if (spec.default_yaml.empty() || !spec.only_when_key.empty()) continue;
    if (spec.path.find(kOrganKeyPlaceholder) != std::string::npos) continue;  // no organs in this scenario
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

TEST(ScenarioLoader, AnOverrideWhoseAliasesExpandPastTheBoundIsRefused) {
  // {a: [10 x], b: [10 x a], ...}: 10^8 nodes in a value of under 300 bytes.
  std::string value = "{a: &a [x, x, x, x, x, x, x, x, x, x]";
  for (char level = 'b'; level <= 'h'; ++level) {
    const char previous = static_cast<char>(level - 1);
    value += std::string(", ") + level + ": &" + level + " [";
    for (int i = 0; i < 10; ++i) value += std::string(i ? ", *" : "*") + previous;
    value += "]";
  }
  value += "}";
  try {
    loadScenario("scenarios/paper/fixed_target_1.yaml", {"controller.horizon=" + value});
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("--set controller.horizon="), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("more than 100000 nodes"), std::string::npos) << e.what();
  }
}

TEST(ScenarioLoader, APluginGivenByPathWorksAsOneGivenByName) {
  const std::string driver = locatePlugin(PluginKind::driver, "multibody").string();
  const std::string controller = locatePlugin(PluginKind::controller, "bilinear_mpc").string();
  const Scenario by_name = loadScenario("scenarios/multibody/closed_loop_moving_target.yaml");
  const Scenario by_path = loadScenario("scenarios/multibody/closed_loop_moving_target.yaml",
                                        {"plant.driver=" + driver, "controller.plugin=" + controller});
  EXPECT_EQ(emitYaml(by_name.resolved["plant"]["stylet"]), emitYaml(by_path.resolved["plant"]["stylet"]));
  EXPECT_EQ(by_name.plant_config.values.size(), by_path.plant_config.values.size());
  EXPECT_EQ(by_path.plant_driver, driver);
  // The plugin's own keys are validated with the file's line as before.
  try {
    loadScenario("scenarios/multibody/default_insertion.yaml",
                 {"plant.driver=" + driver, "plant.tissue.young_modulus_N_mm2=-1"});
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("plant.tissue.young_modulus_N_mm2: expected a finite number > 0"),
              std::string::npos)
        << e.what();
  }
}

TEST(ScenarioLoader, AControllerStepThatIsNoMultipleOfTheLoopPeriodIsRejected) {
  EXPECT_NO_THROW(loadScenario("scenarios/paper/tracking_helix.yaml", {"controller.sample_time_s=0.2"}));
  try {
    loadScenario("scenarios/paper/tracking_helix.yaml", {"controller.sample_time_s=0.07"});
    ADD_FAILURE();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("predicts in steps of 0.07 s but is called every 0.05 s"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(loadScenario("scenarios/paper/tracking_helix.yaml", {"controller.sample_time_s=0.02"}),
               ScenarioError);
}

TEST(ScenarioLoader, DurationGivesSteps) {
  const fs::path file = fs::temp_directory_path() / "stylet_duration_test.yaml";
  std::ofstream(file)
      << "sample_time_s: 0.1\nduration_s: 2.0\nreference: {type: fixed, target_mm: [0, 0, 10]}\n";
  const Scenario scenario = loadScenario(file.string());
  EXPECT_EQ(scenario.steps, 20);
  // What a run saves beside its results runs again, the same.
  std::ofstream(file) << emitYaml(scenario.resolved);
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
  const std::vector<KeySpec> keys = documentedScenarioKeys();
  EXPECT_NE(readme.find(schemaMarkdown(keys)), std::string::npos)
      << "regenerate the table: scripts/update_scenario_docs.sh";
  for (const KeySpec& spec : keys) {
    EXPECT_FALSE(spec.doc.empty()) << spec.path;
  }
}

}  // namespace
}  // namespace stylet
