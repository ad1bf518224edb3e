#include "apps/study/study_plan.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "apps/study/study_test_files.hpp"

namespace stylet {
namespace {

StudyPlan planOf(const std::string& name, const std::string& body) {
  return StudyPlan(
      readStudyFile(testing::writeStudy(name, "format: stylet-study/1\nscenarios: [base.yaml]\n" + body)));
}

TEST(StudyPlan, IndexOrderIsGridThenSampleThenReplicate) {
  const StudyPlan plan = planOf("order", R"(factors:
  - {key: a.x, values: [1, 2]}
  - {key: b.x, values: [10, 20, 30]}
  - {key: c.x, distribution: uniform, low: 0, high: 1}
sampling: {samples: 4}
replicates: {count: 2, seed_keys: [sensor.seed]}
)");
  ASSERT_EQ(plan.size(), 2u * 3u * 4u * 2u);
  const PlannedRun r = plan.run(1 * 3 * 8 + 2 * 8 + 3 * 2 + 1);  // a=2, b=30, sample 3, replicate 1
  EXPECT_EQ(r.factor_values[0], "2");
  EXPECT_EQ(r.factor_values[1], "30");
  EXPECT_EQ(r.sample, 3u);
  EXPECT_EQ(r.replicate, 1u);
  EXPECT_EQ(r.overrides.back(), "sensor.seed=" + std::to_string(r.seed));
  // Common random numbers: the same sample and replicate give the same draw and seed at every grid level.
  const PlannedRun other = plan.run(0 * 3 * 8 + 1 * 8 + 3 * 2 + 1);
  EXPECT_EQ(other.factor_values[2], r.factor_values[2]);
  EXPECT_EQ(other.seed, r.seed);
  EXPECT_NE(plan.run(3 * 2 + 0).seed, r.seed);
  EXPECT_LT(r.seed, kMaxReplicateSeed);
}

TEST(StudyPlan, RefinedFactorsVaryOneAtATimeInsideTheCrossedOnesAndLinkedKeysMoveTogether) {
  const StudyPlan plan = planOf("refined", R"(factors:
  - {key: load.x, values: [3, 7]}
  - {key: step.x, values: [0.5, 0.25, 0.125], refinement: {ratio: 2}}
  - keys: [links.count, links.length]
    values: [[24, 10], [48, 5]]
    refinement: {ratio: 2}
convergence: {metrics: [final_position_mm.0]}
)");
  // Per load: the base, two refinements of the step, one of the links.
  ASSERT_EQ(plan.size(), 2u * (1u + 2u + 1u));
  const std::vector<std::vector<std::string>> expected = {
      {"3", "0.5", "24", "10"},   {"3", "0.25", "24", "10"}, {"3", "0.125", "24", "10"},
      {"3", "0.5", "48", "5"},    {"7", "0.5", "24", "10"},  {"7", "0.25", "24", "10"},
      {"7", "0.125", "24", "10"}, {"7", "0.5", "48", "5"}};
  for (std::uint64_t i = 0; i < plan.size(); ++i) EXPECT_EQ(plan.run(i).factor_values, expected[i]) << i;
  const PlannedRun linked = plan.run(3);
  EXPECT_EQ(std::vector<std::string>(linked.overrides.end() - 2, linked.overrides.end()),
            (std::vector<std::string>{"links.count=48", "links.length=5"}));
  EXPECT_EQ(plan.study().factorKeys(),
            (std::vector<std::string>{"load.x", "step.x", "links.count", "links.length"}));
}

TEST(StudyPlan, AUsedStudysFilesAreAGridOrMatchedByTheValuesBothStudiesGive) {
  testing::writeStudy("used", R"(format: stylet-study/1
scenarios: [base.yaml]
set: {tip.model: rigid}
factors:
  - {key: tissue.e, values: [0.02, 0.19]}
  - {key: tip.factor, values: [1, 10]}
)");
  const StudyPlan grid = planOf("uses_grid", R"(uses: {calibration: ../stylet_study_test_used/used.yaml}
factors:
  - {key: tissue.e, values: [0.02, 0.19]}
  - {key: mapping.file, from: {study: calibration, file: calibration.yaml}}
)");
  ASSERT_EQ(grid.size(), 2u * 4u);
  const PlannedRun r = grid.run(6);  // e = 0.19, the used study's run 2
  EXPECT_EQ(r.factor_values[1], "uses/calibration/runs/0000/0000002/calibration.yaml");
  ASSERT_EQ(r.study_folder_paths.size(), 1u);
  EXPECT_EQ(r.overrides[r.study_folder_paths[0]],
            "mapping.file=uses/calibration/runs/0000/0000002/calibration.yaml");

  const StudyPlan matched = planOf("uses_match", R"(uses: {calibration: ../stylet_study_test_used/used.yaml}
set: {tip.model: rigid}
factors:
  - {key: tip.factor, values: [10, 1]}
  - {key: tissue.e, values: [0.190, 0.02]}
  - {key: mapping.file, from: {study: calibration, file: c.yaml, match: [tissue.e, tip.factor, tip.model]}}
)");
  ASSERT_EQ(matched.size(), 4u);  // the matched factor is no dimension of the grid
  // tip.factor 10, e 0.02: the used study's run 1 (e 0.02, factor 10); 0.190 matches 0.19 as a number.
  EXPECT_EQ(matched.run(1).factor_values[2], "uses/calibration/runs/0000/0000001/c.yaml");
  EXPECT_EQ(matched.run(0).factor_values[2], "uses/calibration/runs/0000/0000003/c.yaml");
  EXPECT_EQ(matched.run(2).factor_values[2], "uses/calibration/runs/0000/0000002/c.yaml");

  const auto refusal = [](const std::string& name, const std::string& body) {
    try {
      planOf(name, body);
    } catch (const StudyFileError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refusal("uses_missing", R"(uses: {calibration: ../stylet_study_test_used/used.yaml}
factors:
  - {key: tissue.e, values: [0.05]}
  - {key: tip.factor, values: [1]}
  - {key: mapping.file, from: {study: calibration, file: c.yaml, match: [tissue.e, tip.factor]}}
)")
                .find(":7: factor mapping.file: no run of calibration has tissue.e = 0.05, tip.factor = 1"),
            std::string::npos);
  EXPECT_NE(refusal("uses_ambiguous", R"(uses: {calibration: ../stylet_study_test_used/used.yaml}
factors:
  - {key: tissue.e, values: [0.02]}
  - {key: mapping.file, from: {study: calibration, file: c.yaml, match: [tissue.e]}}
)")
                .find("several runs of calibration have the same values"),
            std::string::npos);
}

TEST(StudyPlan, ARunDependsOnItsIndexAloneAndTheSeedChangesIt) {
  const std::string body =
      "factors:\n  - {key: c.x, distribution: normal, mean: 5, standard_deviation: 1}\nsampling: {samples: "
      "100}\n";
  const StudyPlan a = planOf("same_a", body), b = planOf("same_b", body);
  for (std::uint64_t i : {99u, 3u, 50u}) EXPECT_EQ(a.run(i).overrides, b.run(i).overrides);
  const StudyPlan c = planOf("seeded", "seed: 2\n" + body);
  EXPECT_NE(a.run(3).factor_values, c.run(3).factor_values);
}

TEST(StudyPlan, LatinHypercubePutsOneSampleInEachStratumOfEachFactor) {
  const StudyPlan plan = planOf("lhs", R"(factors:
  - {key: a.x, distribution: uniform, low: 0, high: 1}
  - {key: b.x, distribution: uniform, low: 0, high: 1}
sampling: {method: latin_hypercube, samples: 200}
)");
  for (std::size_t f = 0; f < 2; ++f) {
    std::set<int> strata;
    for (std::uint64_t k = 0; k < 200; ++k) strata.insert(static_cast<int>(plan.uniformFor(f, k) * 200));
    EXPECT_EQ(strata.size(), 200u) << "factor " << f;
  }
  // Plain Monte-Carlo leaves strata empty (about 1/e of them at this size).
  const StudyPlan mc = planOf("mc", R"(factors:
  - {key: a.x, distribution: uniform, low: 0, high: 1}
sampling: {samples: 200}
)");
  std::set<int> strata;
  for (std::uint64_t k = 0; k < 200; ++k) strata.insert(static_cast<int>(mc.uniformFor(0, k) * 200));
  EXPECT_LT(strata.size(), 170u);
}

TEST(StudyPlan, MonteCarloDrawsFollowTheirDistribution) {
  const StudyPlan plan =
      planOf("normal",
             "factors:\n  - {key: c.x, distribution: normal, mean: 5, standard_deviation: 2}\n"
             "sampling: {samples: 20000}\n");
  double sum = 0, squares = 0;
  for (std::uint64_t k = 0; k < 20000; ++k) {
    const double v = std::stod(plan.run(k).factor_values[0]);
    sum += v, squares += v * v;
  }
  const double mean = sum / 20000, variance = squares / 20000 - mean * mean;
  EXPECT_NEAR(mean, 5.0, 4 * 2.0 / std::sqrt(20000.0));
  EXPECT_NEAR(std::sqrt(variance), 2.0, 0.06);
}

TEST(StudyPlan, ShardsCoverEveryRunOnceInOrderAndEvenly) {
  for (const std::uint64_t runs : {1ull, 7ull, 1000ull, 1000000ull}) {
    for (const std::uint64_t count : {1ull, 2ull, 3ull, 7ull}) {
      if (count > runs) continue;
      std::uint64_t next = 0, smallest = runs, largest = 0;
      for (std::uint64_t i = 0; i < count; ++i) {
        const RunRange r = shardRange(runs, i, count);
        EXPECT_EQ(r.begin, next) << runs << " runs, shard " << i << "/" << count;
        next = r.end;
        smallest = std::min(smallest, r.size());
        largest = std::max(largest, r.size());
      }
      EXPECT_EQ(next, runs);
      EXPECT_LE(largest - smallest, 1u);
    }
  }
  EXPECT_THROW(shardRange(10, 3, 3), std::invalid_argument);
  EXPECT_THROW(shardRange(10, 0, 0), std::invalid_argument);
  EXPECT_THROW(shardRange(3, 0, 4), std::invalid_argument);
}

}  // namespace
}  // namespace stylet
