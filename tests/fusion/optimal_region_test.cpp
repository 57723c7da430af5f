#include "argus/fusion/optimal_region.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace argus {
namespace {

// Brute force, by a different road than the sweep: every subset of n - n_f intervals,
// intersected; the points covered by n - n_f intervals are the union of those intersections.
struct Covered {
  bool any = false;
  Interval hull;
};

Covered brute_force_region(const std::vector<Interval>& v, size_t needed) {
  Covered out;
  const size_t n = v.size();
  for (unsigned mask = 0; mask < (1u << n); ++mask) {
    if (static_cast<size_t>(__builtin_popcount(mask)) != needed) continue;
    double lo = -1e300, hi = 1e300;
    for (size_t i = 0; i < n; ++i)
      if (mask & (1u << i)) lo = std::max(lo, v[i].lo), hi = std::min(hi, v[i].hi);
    if (lo > hi) continue;
    out.hull = out.any ? Interval{std::min(out.hull.lo, lo), std::max(out.hull.hi, hi)} : Interval{lo, hi};
    out.any = true;
  }
  return out;
}

size_t coverage(const std::vector<Interval>& v, double x) {
  return static_cast<size_t>(std::count_if(v.begin(), v.end(), [x](const Interval& i) { return i.contains(x); }));
}

// Eq 19 by direct counting at every end point and between neighbouring end points.
double brute_force_estimate(const std::vector<Interval>& v, size_t needed) {
  std::vector<double> ends;
  for (const Interval& i : v) ends.insert(ends.end(), {i.lo, i.hi});
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  struct Piece { double lo, hi; size_t count; };
  std::vector<Piece> pieces;
  for (size_t e = 0; e < ends.size(); ++e) {
    pieces.push_back({ends[e], ends[e], coverage(v, ends[e])});
    if (e + 1 < ends.size()) pieces.push_back({ends[e], ends[e + 1], coverage(v, 0.5 * (ends[e] + ends[e + 1]))});
  }
  double weighted = 0.0, weights = 0.0, lo = 0.0;
  size_t count = 0;
  bool open = false;
  double hi = 0.0;
  auto close = [&] {
    if (!open) return;
    weighted += static_cast<double>(count) * 0.5 * (lo + hi);
    weights += static_cast<double>(count);
    open = false;
  };
  for (const Piece& p : pieces) {
    if (p.count < needed) { close(); continue; }
    if (open && p.count == count) { hi = p.hi; continue; }
    close();
    open = true, lo = p.lo, hi = p.hi, count = p.count;
  }
  close();
  return weighted / weights;
}

TEST(OptimalRegion, ToleratedFaultsFollowEq18) {
  EXPECT_EQ(most_tolerated_faults(1), 0u);
  EXPECT_EQ(most_tolerated_faults(2), 0u);
  EXPECT_EQ(most_tolerated_faults(3), 1u);
  EXPECT_EQ(most_tolerated_faults(4), 1u);
  EXPECT_EQ(most_tolerated_faults(5), 2u);
}

TEST(OptimalRegion, NoFaultRegionIsTheIntersection) {
  const std::vector<Interval> v{{0.0, 4.0}, {1.0, 5.0}, {2.0, 3.5}};
  const OptimalRegion r = optimal_region(v, 0);
  EXPECT_TRUE(r.guaranteed);
  EXPECT_DOUBLE_EQ(r.region.lo, 2.0);
  EXPECT_DOUBLE_EQ(r.region.hi, 3.5);
  EXPECT_DOUBLE_EQ(r.estimate, 2.75);
  EXPECT_TRUE(r.inconsistent.empty());
}

TEST(OptimalRegion, TouchingIntervalsMeetAtAPoint) {
  const std::vector<Interval> v{{0.0, 1.0}, {1.0, 2.0}};
  const OptimalRegion r = optimal_region(v, 0);
  EXPECT_TRUE(r.guaranteed);
  EXPECT_DOUBLE_EQ(r.region.lo, 1.0);
  EXPECT_DOUBLE_EQ(r.region.hi, 1.0);
  EXPECT_DOUBLE_EQ(r.estimate, 1.0);
}

TEST(OptimalRegion, OneFaultyIntervalOfFourIsFlagged) {
  const std::vector<Interval> v{{0.9, 1.1}, {0.95, 1.2}, {0.8, 1.05}, {3.0, 3.2}};
  const OptimalRegion r = optimal_region(v, 1);
  EXPECT_TRUE(r.guaranteed);
  EXPECT_TRUE(r.region.contains(1.0));
  EXPECT_LE(r.region.hi, 1.2);
  ASSERT_EQ(r.inconsistent.size(), 1u);
  EXPECT_EQ(r.inconsistent[0], 3u);
}

TEST(OptimalRegion, TwoFaultyOfFourIsNotGuaranteed) {
  const std::vector<Interval> v{{0.9, 1.1}, {0.95, 1.2}, {3.0, 3.2}, {5.0, 5.1}};
  const OptimalRegion r = optimal_region(v, 1);
  EXPECT_FALSE(r.guaranteed);
}

// Eq 18 needs n_f < n/2: with as many faulty intervals as sound ones, the faulty can agree.
TEST(OptimalRegion, HalfOrMoreToleratedIsNeverGuaranteed) {
  const std::vector<Interval> two{{0.0, 1.0}, {2.0, 3.0}};
  const OptimalRegion r = optimal_region(two, 1);
  EXPECT_FALSE(r.guaranteed);
  EXPECT_DOUBLE_EQ(r.region.lo, 0.0);  // still the region where n - n_f meet, for what it is worth
  EXPECT_DOUBLE_EQ(r.region.hi, 3.0);
  const std::vector<Interval> four{{0.0, 1.0}, {0.5, 1.5}, {0.6, 1.0}, {0.7, 0.9}};
  EXPECT_TRUE(optimal_region(four, 1).guaranteed);
  EXPECT_FALSE(optimal_region(four, 2).guaranteed);
}

// Brute force over subsets: the largest set of boxes whose intersection is not empty.
size_t brute_force_deepest(const std::vector<Box>& boxes) {
  size_t most = 0;
  for (unsigned mask = 1; mask < (1u << boxes.size()); ++mask) {
    bool meet = true;
    for (size_t a = 0; a < boxes.front().size() && meet; ++a) {
      double lo = -1e300, hi = 1e300;
      for (size_t i = 0; i < boxes.size(); ++i)
        if (mask & (1u << i)) lo = std::max(lo, boxes[i][a].lo), hi = std::min(hi, boxes[i][a].hi);
      meet = lo <= hi;
    }
    if (meet) most = std::max(most, static_cast<size_t>(__builtin_popcount(mask)));
  }
  return most;
}

TEST(OptimalRegion, MostBoxesSharingAPointAgreesWithBruteForce) {
  // The case: three 2-D boxes that meet pairwise on each axis, no two of them whole.
  const std::vector<Box> three{{{0, 2}, {0, 2}}, {{1, 3}, {10, 12}}, {{10, 12}, {1, 3}}};
  EXPECT_EQ(most_boxes_sharing_a_point(three), 1u);
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> count(1, 7), axes(1, 3), grid(0, 10);
  for (int c = 0; c < 3000; ++c) {
    std::vector<Box> boxes(static_cast<size_t>(count(rng)));
    const int d = axes(rng);
    for (Box& b : boxes)
      for (int a = 0; a < d; ++a) {
        const int x = grid(rng), y = grid(rng);
        b.push_back({0.5 * std::min(x, y), 0.5 * std::max(x, y)});
      }
    ASSERT_EQ(most_boxes_sharing_a_point(boxes), brute_force_deepest(boxes)) << "case " << c;
  }
}

TEST(OptimalRegion, BadInputIsRefused) {
  const std::vector<Interval> none;
  EXPECT_THROW(optimal_region(none, 0), ArgusError);
  const std::vector<Interval> reversed{{1.0, 0.0}};
  EXPECT_THROW(optimal_region(reversed, 0), ArgusError);
  const std::vector<Interval> nan{{std::nan(""), 1.0}, {0.0, 1.0}};
  EXPECT_THROW(optimal_region(nan, 0), ArgusError);
  const std::vector<Interval> two{{0.0, 1.0}, {0.0, 1.0}};
  EXPECT_THROW(optimal_region(two, 2), ArgusError);
}

// 10 000 random cases on a coarse grid, so that ties, touching and zero-width intervals are
// common, against the brute force above.
TEST(OptimalRegion, AgreesWithBruteForceOnRandomCases) {
  std::mt19937 rng(20261213);
  std::uniform_int_distribution<int> count(1, 7), grid(0, 12);
  int ties = 0, touching = 0, unguaranteed = 0;
  for (int c = 0; c < 10000; ++c) {
    std::vector<Interval> v(static_cast<size_t>(count(rng)));
    for (Interval& i : v) {
      const int a = grid(rng), b = grid(rng);
      i = {0.5 * std::min(a, b), 0.5 * std::max(a, b)};
    }
    for (size_t i = 0; i < v.size(); ++i)
      for (size_t j = i + 1; j < v.size(); ++j) {
        ties += v[i].lo == v[j].lo || v[i].hi == v[j].hi;
        touching += v[i].hi == v[j].lo || v[j].hi == v[i].lo;
      }
    std::uniform_int_distribution<size_t> faults(0, v.size() - 1);
    const size_t nf = faults(rng);
    const OptimalRegion r = optimal_region(v, nf);
    const Covered truth = brute_force_region(v, v.size() - nf);
    ASSERT_EQ(r.guaranteed, truth.any && 2 * nf < v.size()) << "case " << c;
    size_t most = 0;
    for (const Interval& i : v) most = std::max({most, coverage(v, i.lo), coverage(v, i.hi)});
    const Covered expected = truth.any ? truth : brute_force_region(v, most);
    unguaranteed += !truth.any;
    ASSERT_DOUBLE_EQ(r.region.lo, expected.hull.lo) << "case " << c;
    ASSERT_DOUBLE_EQ(r.region.hi, expected.hull.hi) << "case " << c;
    ASSERT_NEAR(r.estimate, brute_force_estimate(v, truth.any ? v.size() - nf : most), 1e-12) << "case " << c;
    ASSERT_TRUE(r.region.contains(r.estimate)) << "case " << c;
    for (size_t i = 0; i < v.size(); ++i) {
      const bool misses = v[i].hi < r.region.lo || v[i].lo > r.region.hi;
      ASSERT_EQ(misses, std::count(r.inconsistent.begin(), r.inconsistent.end(), i) == 1) << "case " << c;
    }
  }
  // The cases did exercise what they are meant to.
  EXPECT_GT(ties, 1000);
  EXPECT_GT(touching, 1000);
  EXPECT_GT(unguaranteed, 100);
}

// Marzullo's guarantee: when at most n_f of the intervals miss the true value, the optimal
// region holds it.
TEST(OptimalRegion, HoldsTheTrueValueWithFewerThanHalfFaulty) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> width(0.05, 1.0), shift(-1.0, 1.0), far(2.0, 10.0);
  for (int c = 0; c < 2000; ++c) {
    const size_t n = 3 + static_cast<size_t>(c % 5);
    const size_t nf = most_tolerated_faults(n);
    std::vector<Interval> v;
    for (size_t i = 0; i < n; ++i) {
      const double w = width(rng);
      if (i < nf) {
        const double centre = (c % 2 ? 1.0 : -1.0) * far(rng);
        v.push_back({centre - w, centre + w});
      } else {
        const double centre = shift(rng) * w;  // holds 0
        v.push_back({centre - w, centre + w});
      }
    }
    const OptimalRegion r = optimal_region(v, nf);
    ASSERT_TRUE(r.guaranteed);
    ASSERT_TRUE(r.region.contains(0.0)) << "case " << c;
  }
}

}  // namespace
}  // namespace argus
