#include "argus/fusion/optimal_region.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace argus {

size_t most_tolerated_faults(size_t n) { return n == 0 ? 0 : (n - 1) / 2; }

namespace {

void check(std::span<const Interval> intervals, size_t tolerated) {
  if (intervals.empty()) throw ArgusError("optimal region: no interval to fuse");
  if (tolerated >= intervals.size())
    throw ArgusError("optimal region: cannot tolerate " + std::to_string(tolerated) + " faults among " +
                     std::to_string(intervals.size()) + " intervals");
  for (size_t i = 0; i < intervals.size(); ++i) {
    const Interval& v = intervals[i];
    if (!std::isfinite(v.lo) || !std::isfinite(v.hi) || v.lo > v.hi)
      throw ArgusError("optimal region: interval " + std::to_string(i) + " is not a finite [lo, hi] with lo <= hi");
  }
}

// The arrangement of the intervals as alternating pieces, left to right: each distinct end
// point, then the open stretch up to the next one, with the number of intervals covering it.
struct Piece {
  Interval span;
  size_t count = 0;
};

std::vector<Piece> arrangement(std::span<const Interval> intervals) {
  std::vector<double> opens, closes;
  for (const Interval& v : intervals) {
    opens.push_back(v.lo);
    closes.push_back(v.hi);
  }
  std::sort(opens.begin(), opens.end());
  std::sort(closes.begin(), closes.end());
  std::vector<double> ends(opens);
  ends.insert(ends.end(), closes.begin(), closes.end());
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());

  std::vector<Piece> pieces;
  size_t count = 0, o = 0, c = 0;  // count: intervals covering the stretch left of ends[e]
  for (size_t e = 0; e < ends.size(); ++e) {
    const double x = ends[e];
    while (o < opens.size() && opens[o] == x) ++o, ++count;
    pieces.push_back({{x, x}, count});  // closed intervals: x is in those that open or close at x
    while (c < closes.size() && closes[c] == x) ++c, --count;
    if (e + 1 < ends.size()) pieces.push_back({{x, ends[e + 1]}, count});
  }
  return pieces;
}

// Neighbouring pieces with the same count are covered by the same intervals (a change of
// set at a point shows as a different count there), so they make one region.
std::vector<ProbableRegion> regions_with_at_least(const std::vector<Piece>& pieces, size_t needed) {
  std::vector<ProbableRegion> regions;
  bool extending = false;
  for (const Piece& p : pieces) {
    if (p.count < needed) {
      extending = false;
      continue;
    }
    if (extending && regions.back().count == p.count) {
      regions.back().span.hi = p.span.hi;
    } else {
      regions.push_back({p.span, p.count});
    }
    extending = true;
  }
  return regions;
}

}  // namespace

OptimalRegion optimal_region(std::span<const Interval> intervals, size_t tolerated) {
  check(intervals, tolerated);
  const std::vector<Piece> pieces = arrangement(intervals);
  OptimalRegion out;
  out.tolerated = tolerated;
  const size_t needed = intervals.size() - tolerated;
  size_t most = 0;
  for (const Piece& p : pieces) most = std::max(most, p.count);
  const bool enough_meet = most >= needed;
  out.guaranteed = enough_meet && 2 * tolerated < intervals.size();
  // Too many faults: fall back on where the most intervals meet, and say so.
  out.probable = regions_with_at_least(pieces, enough_meet ? needed : most);
  out.region = {out.probable.front().span.lo, out.probable.back().span.hi};
  double weighted = 0.0, weights = 0.0;
  for (const ProbableRegion& r : out.probable) {
    const double s = static_cast<double>(r.count);
    weighted += s * 0.5 * (r.span.lo + r.span.hi);
    weights += s;
  }
  out.estimate = weighted / weights;
  for (size_t i = 0; i < intervals.size(); ++i)
    if (intervals[i].hi < out.region.lo || intervals[i].lo > out.region.hi) out.inconsistent.push_back(i);
  return out;
}

size_t most_boxes_sharing_a_point(std::span<const Box> boxes) {
  if (boxes.empty()) return 0;
  const size_t axes = boxes.front().size();
  // A deepest point can be moved down, axis by axis, to the largest lower end of the boxes
  // holding it without leaving any of them: so the candidates are the points whose every
  // coordinate is some box's lower end (n^axes of them; n and axes are small here).
  std::vector<size_t> pick(axes, 0);
  size_t most = 0;
  for (;;) {
    size_t holding = 0;
    for (const Box& b : boxes) {
      bool in = true;
      for (size_t a = 0; a < axes && in; ++a) in = b[a].contains(boxes[pick[a]][a].lo);
      holding += in;
    }
    most = std::max(most, holding);
    size_t a = 0;
    while (a < axes && ++pick[a] == boxes.size()) pick[a++] = 0;
    if (a == axes) return most;
  }
}

}  // namespace argus
