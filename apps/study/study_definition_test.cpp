#include "apps/study/study_definition.hpp"

#include <gtest/gtest.h>

#include "apps/study/study_test_files.hpp"

namespace stylet {
namespace {

using testing::writeStudy;

std::string refusal(const std::string& name, const std::string& text) {
  try {
    readStudyFile(writeStudy(name, text));
  } catch (const StudyFileError& e) {
    return e.what();
  }
  return "";
}

const std::string kHead = "format: stylet-study/1\nscenarios: [base.yaml]\n";

TEST(StudyDefinition, ReadsGridsDistributionsSamplingReplicatesMetricsAndCriteria) {
  const StudyDefinition s = readStudyFile(writeStudy("full", kHead + R"(name: robustness
set: {outputs.plots: false, sensor.type: gaussian}
seed: 7
factors:
  - key: plant.tissue.young_modulus_N_mm2
    values: [0.05, 0.1, 0.19]
  - key: sensor.noise_mm
    distribution: truncated_normal
    mean: 0.1
    standard_deviation: 0.05
    low: 0
    high: 0.3
  - key: reference.target_mm
    values: [[0, 10, 120], [0, -10, 120]]
sampling: {method: latin_hypercube, samples: 50}
replicates: {count: 3, seed_keys: [sensor.seed]}
metrics: [final_error_mm, solve_time_us.median]
success:
  final_error_mm: {at_most: 1}
  state: {equals: finished}
run_timeout_s: 30
)"));
  EXPECT_EQ(s.name, "robustness");
  EXPECT_EQ(s.scenarios.size(), 1u);
  EXPECT_TRUE(s.scenarios[0].is_absolute());
  EXPECT_EQ(s.overrides, (std::vector<std::string>{"outputs.plots=false", "sensor.type=gaussian"}));
  EXPECT_EQ(readStudyFile(writeStudy("plots", kHead)).overrides,
            std::vector<std::string>{"outputs.plots=false"});
  ASSERT_EQ(s.factors.size(), 3u);
  EXPECT_EQ(s.factors[2].levels[0], std::vector<std::string>{"[0, 10, 120]"});
  EXPECT_TRUE(s.factors[1].random());
  EXPECT_EQ(s.factors[1].line, 9);
  EXPECT_EQ(s.sampling, SamplingMethod::latin_hypercube);
  EXPECT_EQ(s.gridCombinations(), 6u);
  EXPECT_EQ(s.runCount(), 6u * 50u * 3u);
  EXPECT_EQ(s.seed_keys, std::vector<std::string>{"sensor.seed"});
  EXPECT_EQ(s.success.size(), 2u);
  EXPECT_EQ(s.run_timeout_s, 30);
}

TEST(StudyDefinition, BadFilesNameLineColumnAndKey) {
  EXPECT_NE(refusal("format", "format: stylet-study/2\nscenarios: [base.yaml]\n").find("format"),
            std::string::npos);
  EXPECT_NE(refusal("unknown", kHead + "factorz: []\n").find(":3:1: factorz: unknown key"),
            std::string::npos);
  EXPECT_NE(
      refusal("noscenario", "format: stylet-study/1\nscenarios: [nope.yaml]\n").find("no such scenario file"),
      std::string::npos);
  const std::string bad_distribution =
      refusal("dist", kHead +
                          "factors:\n  - {key: a.b, distribution: uniform, low: 2, high: 1}\n"
                          "sampling: {samples: 3}\n");
  EXPECT_NE(bad_distribution.find(":4:30: factors[0]: a uniform distribution needs finite low < high"),
            std::string::npos)
      << bad_distribution;
  EXPECT_NE(
      refusal("kind", kHead + "factors:\n  - {key: a.b, distribution: cauchy}\nsampling: {samples: 3}\n")
          .find("unknown distribution 'cauchy'"),
      std::string::npos);
  EXPECT_NE(
      refusal("param",
              kHead +
                  "factors:\n  - {key: a.b, distribution: normal, mean: 0, standard_deviation: 1, low: 0}\n"
                  "sampling: {samples: 3}\n")
          .find("low: not a parameter of a normal distribution"),
      std::string::npos);
  EXPECT_NE(
      refusal("nosampling", kHead + "factors:\n  - {key: a.b, distribution: uniform, low: 0, high: 1}\n")
          .find("sampling: missing"),
      std::string::npos);
  EXPECT_NE(refusal("twice", kHead + "set: {a.b: 1}\nfactors:\n  - {key: a.b, values: [1, 2]}\n")
                .find("a.b is already given under set"),
            std::string::npos);
  EXPECT_NE(refusal("empty", kHead + "factors:\n  - {key: a.b, values: []}\n").find("non-empty list"),
            std::string::npos);
  EXPECT_NE(refusal("seedkeys", kHead + "replicates: {count: 3}\n").find("replicates.seed_keys"),
            std::string::npos);
  EXPECT_NE(refusal("criterion", kHead + "success: {final_error_mm: {at_most: 1, at_least: 2}}\n")
                .find("no run could succeed"),
            std::string::npos);
}

TEST(StudyDefinition, LinkedRefinedAndUsedFactorsAreCheckedAtTheirLines) {
  writeStudy("plainused", kHead);
  EXPECT_NE(refusal("linked", kHead + "factors:\n  - {keys: [a.b, c.d], values: [[1, 2], [3]]}\n")
                .find(":4:41: factors[0].values[1]: expected a list of 2 values, one for each of keys"),
            std::string::npos)
      << refusal("linked", kHead + "factors:\n  - {keys: [a.b, c.d], values: [[1, 2], [3]]}\n");
  EXPECT_NE(
      refusal("linkedtwice", kHead + "set: {c.d: 1}\nfactors:\n  - {keys: [a.b, c.d], values: [[1, 2]]}\n")
          .find("c.d is already given under set"),
      std::string::npos);
  EXPECT_NE(refusal("bothkeys", kHead + "factors:\n  - {key: a.b, keys: [c.d], values: [1]}\n")
                .find("give one of key, keys and name"),
            std::string::npos);
  EXPECT_NE(refusal("ratio", kHead + "factors:\n  - {key: a.b, values: [1, 2], refinement: {ratio: 1}}\n"
                                     "convergence: {metrics: [x]}\n")
                .find("factors[0].refinement.ratio: expected the ratio"),
            std::string::npos);
  EXPECT_NE(
      refusal("noconvergence", kHead + "factors:\n  - {key: a.b, values: [1, 2], refinement: {ratio: 2}}\n")
          .find("convergence: missing"),
      std::string::npos);
  EXPECT_NE(refusal("nothingrefined",
                    kHead + "factors:\n  - {key: a.b, values: [1, 2]}\nconvergence: {metrics: [x]}\n")
                .find("no factor has a refinement"),
            std::string::npos);
  EXPECT_NE(refusal("nouse", kHead + "factors:\n  - {key: a.b, from: {study: cal, file: c.yaml}}\n")
                .find("factors[0].from.study: no study cal under uses"),
            std::string::npos);
  EXPECT_NE(refusal("nousefile", kHead + "uses: {cal: nope.yaml}\n").find("uses.cal: no such study file"),
            std::string::npos);
  // A study that uses itself.
  EXPECT_NE(refusal("circle", kHead + "uses: {me: circle.yaml}\n").find("the uses go round in a circle"),
            std::string::npos);
  EXPECT_NE(
      refusal("outside", kHead + "uses: {cal: ../stylet_study_test_plainused/plainused.yaml}\nfactors:\n"
                                 "  - {key: a.b, from: {study: cal, file: ../../x.yaml}}\n")
          .find("expected a file inside each run's folder"),
      std::string::npos);
  EXPECT_NE(
      refusal("matchdrawn", kHead + "uses: {cal: ../stylet_study_test_plainused/plainused.yaml}\nfactors:\n"
                                    "  - {key: a.b, distribution: uniform, low: 0, high: 1}\n"
                                    "  - {key: c.d, from: {study: cal, file: x.yaml, match: [a.b]}}\n"
                                    "sampling: {samples: 2}\n")
          .find("a.b is not a grid factor or a set key of this study"),
      std::string::npos);
}

TEST(StudyDefinition, VariablesDerivedKeysAndPairsAreCheckedAtTheirLines) {
  const std::filesystem::path calibration = writeStudy("calibrationfile", "tendons:\n  - {c: 2.5e-4}\n");
  const StudyDefinition s = readStudyFile(
      writeStudy("derived", kHead + "variables:\n  g: 9.81\n  c_1: {file: " + calibration.string() +
                                ", key: tendons.0.c}\n"
                                "factors:\n  - {name: side, values: [1, -1]}\n"
                                "derived:\n  reference.target_mm: [0, side * c_1 * g, 100]\n"
                                "paired: side\n"));
  EXPECT_EQ(s.expressionNames(), (std::vector<std::string>{"g", "c_1", "side"}));
  ASSERT_EQ(s.constants.size(), 2u);
  EXPECT_DOUBLE_EQ(s.constants[1].second, 2.5e-4);
  EXPECT_EQ(s.variable_files, std::vector<std::filesystem::path>{calibration});
  ASSERT_EQ(s.derived.size(), 1u);
  EXPECT_TRUE(s.derived[0].list);
  EXPECT_DOUBLE_EQ(s.derived[0].parts[1].evaluate({9.81, 2.5e-4, -1}), -2.5e-4 * 9.81);
  EXPECT_EQ(s.paired_factor, "side");

  EXPECT_NE(
      refusal("unknownname", kHead + "factors:\n  - {name: side, values: [1]}\nderived:\n  a.b: sied * 2\n")
          .find(":6:8: derived.a.b: at character 1 of 'sied * 2': unknown name 'sied'"),
      std::string::npos)
      << refusal("unknownname",
                 kHead + "factors:\n  - {name: side, values: [1]}\nderived:\n  a.b: sied * 2\n");
  EXPECT_NE(refusal("textvariable", kHead + "factors:\n  - {name: side, values: [left, right]}\n")
                .find("factors[0].values[0]: expected a finite number, got 'left'"),
            std::string::npos);
  EXPECT_NE(refusal("dottedname", kHead + "factors:\n  - {name: a.b, values: [1]}\n")
                .find("expected a variable name"),
            std::string::npos);
  EXPECT_NE(refusal("derivedtwice", kHead + "factors:\n  - {key: a.b, values: [1]}\nderived:\n  a.b: 2\n")
                .find("derived.a.b: a.b is already a factor"),
            std::string::npos);
  EXPECT_NE(
      refusal("nokey", kHead + "variables:\n  c: {file: " + calibration.string() + ", key: tendons.3.c}\n")
          .find("variables.c.key: " + calibration.string() + " has no tendons.3"),
      std::string::npos);
  EXPECT_NE(refusal("pairedthree", kHead + "factors:\n  - {name: side, values: [1, 0, -1]}\npaired: side\n")
                .find("side must be a grid factor of two levels"),
            std::string::npos);
  EXPECT_NE(refusal("pairednone", kHead + "paired: side\n").find("no factor side"), std::string::npos);
}

TEST(StudyDefinition, ABillionCombinationsAreRefusedWithoutWrappingAround) {
  std::string text = kHead + "factors:\n";
  for (int f = 0; f < 9; ++f)
    text += "  - {key: k" + std::to_string(f) + ".x, values: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}\n";
  EXPECT_NE(refusal("billion", text).find("the study plans 1000000000 runs"), std::string::npos)
      << refusal("billion", text);
  std::string huge = kHead + "factors:\n";
  for (int f = 0; f < 30; ++f)
    huge += "  - {key: k" + std::to_string(f) + ".x, values: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}\n";
  EXPECT_NE(refusal("huge", huge).find("more than 2^64 runs"), std::string::npos);
}

}  // namespace
}  // namespace stylet
