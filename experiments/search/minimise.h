// A violation made small (issue 23, requirement 2): the input of an evaluation whose check FAILS
// under hypotheses that hold, reduced to the fewest vertices and digits that still violate, in
// the manner of delta debugging -- each candidate is a whole re-run of the case (mesh and verify:
// a violation is what the verifier decides, not a guess from the first run), so what is left
// violates for the same reason the search found.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "engine/core/pslg.h"

namespace drlab::search {

// Decides, for each candidate input, whether it still violates (true) -- a batch, so that the
// candidates of one step run --jobs at once.
using ViolationTest = std::function<std::vector<bool>(const std::vector<Pslg>&)>;

struct Minimised {
  Pslg input;
  std::size_t evaluations = 0;  // candidates tested
  std::size_t vertices_before = 0, vertices_after = 0;
  int digits_before = 17, digits_after = 17;  // the most significant digits of any coordinate
  bool budget_exhausted = false;
};

// The fewest significant digits (1..17) that write v back exactly; 17 for every double.
int significant_digits(double v);
// v rounded to `digits` significant digits (a decimal of at most that many, read back).
double round_to_digits(double v, int digits);

// Vertices first: a vertex of degree 0 or 1 is removed with its segment, one of degree 2 is
// removed and its two segments joined, while the input still violates (one removal per step,
// the last vertex first, until none is accepted). Then digits: each coordinate in turn at the
// fewest significant digits that still violate (all 16 roundings of a coordinate one batch).
// At most `budget` candidates; `g` itself must violate.
Minimised minimise_violation(const Pslg& g, const ViolationTest& violates, std::size_t budget);

}  // namespace drlab::search
