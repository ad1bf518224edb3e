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
