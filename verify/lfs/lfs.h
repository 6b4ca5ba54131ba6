// Local feature size, exactly (Definition 2.5.1), and the distinct input distance d1
// (Definition 2.5.5), relative to an input PSLG — the verifier's own (verify/ includes only
// engine/core: this is a second opinion, not the engine's geometry).
//
// Features are the input points and the closed input segments. Two features are disjoint
// when they share no point: a segment and its endpoint are not, two segments with a common
// endpoint are not (the input is a valid PSLG: segments meet only at common endpoints, and
// no point lies inside a segment). For a point x with double (so rational) coordinates the
// squared distance d_f(x)^2 to every feature is an exact rational, and
//
//   lfs(x)^2 = min over disjoint features f, g of max(d_f^2, d_g^2)
//            (the smallest closed disc about x that meets two disjoint features),
//   d1(x)^2  = min over features f that do not contain x of d_f^2,
//
// both exact rationals. Queries take the features whose bounding boxes meet a square window
// about x from a Boost.Geometry R-tree, doubling the window until both answers are within
// its half-width (a feature outside is farther, so it cannot change them; the window is
// rounded outward): every answer is decided by exact arithmetic over every feature that
// matters. tests/verify/test_lfs.cpp compares with the brute force over all pairs.
//
// Designed for the proof checks: lfs at output vertices, at segment midpoints and on
// integration cells (issue #11), and at every logged event of a run (issue #12), so one
// LfsIndex is built per input and queried many times.
#pragma once

#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include "engine/core/pslg.h"
#include "verify/exact.h"
#include "verify/lfs/outward.h"

namespace drlab::verify {

// A feature: input point i (segment == false) or input segment i (segment == true).
struct Feature {
  bool segment = false;
  Index index = kNoIndex;
  friend bool operator==(const Feature&, const Feature&) = default;
};

struct LfsValue {
  bool has_lfs = false;   // false when the input has no two disjoint features (one point)
  bool has_d1 = false;    // false when every feature contains x
  Rational lfs2;          // lfs(x)^2
  Feature lfs_pair[2];    // two disjoint features the disc of radius lfs(x) meets
  Rational d1_2;          // d1(x)^2
  Feature d1_feature;     // the nearest feature that does not contain x
  std::size_t features_visited = 0;
};

// A rigorous enclosure of d1(x)^2 from outward-rounded doubles (LfsIndex::enclose_d1_squared).
struct D1Enclosure {
  bool undecided = false;  // a feature's distance is not bounded away from 0: use query()
  bool has_d1 = false;     // false when every feature contains x
  double lo2 = 0, hi2 = 0; // lo2 <= d1(x)^2 <= hi2
};

class LfsIndex {
 public:
  // `input` must be a valid PSLG (kernel/validate.h's rules); it is kept by reference.
  explicit LfsIndex(const Pslg& input);
  ~LfsIndex();
  LfsIndex(const LfsIndex&) = delete;
  LfsIndex& operator=(const LfsIndex&) = delete;

  // `on`, when given, names a feature x lies on by the mesh's claim although its rounded
  // coordinates may miss it by an ulp (a split point on its input segment, within the
  // conformality check's tolerance): that feature's distance is taken as 0, so it contains
  // x for d1 and is not disjoint-far for lfs, as for the exact point the engine meant.
  [[nodiscard]] LfsValue query(const Point2& x, const Feature* on = nullptr) const;

  // A rigorous enclosure [lo, hi] of lfs(x) (not squared), about 1e-15 wide, computed with
  // outward-rounded doubles (verify/lfs/outward.h) over the same candidate search as query():
  // for the integrals, which need lfs at millions of cell centers and only to within their
  // gap, at a fraction of the exact query's cost. lo = hi = +inf when there are no two
  // disjoint features. `r_start` > 0, an upper bound of lfs(x) known to the caller (a
  // neighbouring cell's, plus the distance: lfs is 1-Lipschitz), replaces the nearest-box
  // search that otherwise sizes the first window; the answer is the same either way.
  [[nodiscard]] std::pair<double, double> enclose_lfs(const Point2& x, double r_start = 0) const;

  // The same for d1(x)^2, with query()'s `on`: `undecided` when x may lie on a feature it is
  // not known to lie on (its distance's enclosure reaches 0), which only the exact query
  // decides. For the checks that read d1 at every output vertex (Lemma 2.5.6): the exact
  // query is then needed only where the enclosure does not decide.
  [[nodiscard]] D1Enclosure enclose_d1_squared(const Point2& x, const Feature* on = nullptr,
                                               double r_start = 0) const;

  // d1(x)^2 exactly, the value query(x, on).d1_2 is (false: every feature contains x, query's
  // has_d1), without lfs. For the checks that read only d1 (Lemma 2.5.6's exact ratios):
  // query() widens its window until lfs is inside it too, which beside a long segment is far
  // beyond d1, and computes every candidate's distance exactly; here the window stops at d1
  // and only the features whose outward-rounded distance can be the minimum are computed
  // exactly (a feature whose enclosure's lower end exceeds another's upper end is farther).
  [[nodiscard]] bool exact_d1_squared(const Point2& x, const Feature* on, Rational& d1_2) const;

  // An enclosure of the squared distance from x to f, in outward-rounded doubles.
  [[nodiscard]] outward::Interval enclose_squared_distance(const Point2& x, const Feature& f) const;

  // Exact squared distance from x to a feature, and whether the feature contains x.
  void squared_distance(const Point2& x, const Feature& f, Rational& out) const;
  [[nodiscard]] bool disjoint(const Feature& f, const Feature& g) const;
  [[nodiscard]] std::size_t feature_count() const { return input_.points.size() + input_.segments.size(); }

 private:
  // enclose_lfs's next search radius after r (verify/lfs/lfs.cpp).
  [[nodiscard]] double next_window(const Point2& x, double r, double hi2, std::size_t k) const;
  // f contains x by exact comparisons of doubles alone: f is `on`, or the point x, or a segment
  // with x as an endpoint. (A segment with x inside it is left to the exact distance.)
  [[nodiscard]] bool surely_contains(const Feature& f, const Point2& x, const Feature* on) const;
  // The first search radius: r_start when given, else from the 8 nearest boxes.
  [[nodiscard]] double first_window(const Point2& x, double r_start) const;
  struct Tree;
  const Pslg& input_;
  std::unique_ptr<Tree> tree_;
};

// The same by brute force over every feature and every pair (for tests: quadratic).
LfsValue lfs_brute_force(const LfsIndex& index, const Pslg& input, const Point2& x);

// "3.25" style decimal of sqrt(r) (r >= 0), correctly rounded to double then printed
// shortest: for reading only.
double sqrt_approx(const Rational& r);

}  // namespace drlab::verify
