// The benchmark's visiting orders (studies/bench/bench_pattern.hpp): every pass is a
// permutation of the pool, passes differ, and the window pattern's pass over the default pool
// visits at least 8192 distinct inputs (issue 19), so that no branch outcome can be learnt.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

#include "bench_pattern.hpp"

namespace {

using rot::bench::PassOrder;

std::vector<std::size_t> pass(PassOrder& order) {
  order.next();
  std::vector<std::size_t> v(order.size());
  for (std::size_t j = 0; j < v.size(); ++j) v[j] = order(j);
  return v;
}

TEST(BenchInputPattern, randomPermutationIsAPermutation) {
  for (std::size_t n : {1u, 2u, 7u, 1024u, 8192u}) {
    auto p = rot::bench::random_permutation(n, 42);
    std::sort(p.begin(), p.end());
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(p[i], i) << "n = " << n;
  }
}

TEST(BenchInputPattern, randomPermutationIsDeterministicAndScatters) {
  const auto a = rot::bench::random_permutation(4096, 7), b = rot::bench::random_permutation(4096, 7);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, rot::bench::random_permutation(4096, 8));
  // Not the identity nor a shift: fewer than 1% of neighbours in the order are neighbours in
  // the pool (a uniform permutation has about 2 of 4096 on average).
  std::size_t adjacent = 0;
  for (std::size_t j = 1; j < a.size(); ++j) adjacent += (a[j] == a[j - 1] + 1 || a[j] + 1 == a[j - 1]);
  EXPECT_LT(adjacent, a.size() / 100);
}

TEST(BenchInputPattern, everyPassIsAPermutationAndPassesDiffer) {
  PassOrder order(1u << 13, 3);
  std::set<std::vector<std::size_t>> seen;
  for (int k = 0; k < 16; ++k) {
    const auto v = pass(order);
    auto sorted = v;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], i) << "pass " << k;
    seen.insert(v);
  }
  EXPECT_EQ(seen.size(), 16u) << "a pass repeated the order of an earlier one";
}

TEST(BenchInputPattern, theWindowVisitsAtLeast8192DistinctInputs) {
  // The default pool and the smallest one ROT_BENCH_POOL_LOG2 accepts (13).
  for (unsigned log2 : {13u, rot::bench::kPoolLog2}) {
    PassOrder order(std::size_t{1} << log2, 20261217);
    const auto v = pass(order);
    const std::set<std::size_t> distinct(v.begin(), v.end());
    EXPECT_GE(distinct.size(), rot::bench::kMinWindow);
    EXPECT_EQ(distinct.size(), std::size_t{1} << log2);
  }
}

TEST(BenchInputPattern, theSequentialDiagnosticOrderRepeatsItself) {
  PassOrder order = PassOrder::sequential(1024);
  const auto a = pass(order), b = pass(order);
  EXPECT_EQ(a, b);
  for (std::size_t j = 0; j < a.size(); ++j) ASSERT_EQ(a[j], j);
}

TEST(BenchInputPattern, thePoolSizeMustBeAPowerOfTwo) {
  EXPECT_THROW(PassOrder(3000, 1), std::invalid_argument);
  EXPECT_NO_THROW(PassOrder(4096, 1));
}

}  // namespace
