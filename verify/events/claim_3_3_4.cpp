#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <unordered_map>

#include "verify/events/support.h"
#include "verify/hypotheses/constants.h"
#include "verify/theorems/theorem_support.h"
#include "verify/theorems/augmentation.h"

namespace drlab::verify::per_event {

// ---- Claim 3.3.4 ---------------------------------------------------------------------------

// Claim 3.3.4 under midpoint splitting: every current segment (a, b) on input segment (x, y)
// has log2(|x - y|/|a - b|) a nonnegative integer, and |x - a|/|a - b| (and the same for y, b)
// zero or an integral power of two. Checked on the two pieces each midpoint split creates (the
// input segments themselves have ratio 1), exactly: |x - y|^2 / |a - b|^2 must be 4^k for an
// integer k >= 1, and |x - a|^2 / |a - b|^2 the square of a nonnegative integer (a rational
// test each). The claim is about exact midpoints: a piece with an endpoint that is not an exact
// midpoint (exact_midpoints: an engine's midpoint rounded to doubles, or one on a piece rounding
// moved) is outside it, decided exactly and counted apart (`rounded_pieces`), never forgiven by a
// slack (issue 22). The second part as printed is not what the proof of Lemma 3.3.6 uses: it
// uses "a nonnegative integer" (k = |x - a|/(2 r_p)), and the printed "power of two" is false
// already for the second split of a segment ([4, 6] on [0, 8] has |x - b|/|a - b| = 3). The
// check decides the integer form and counts the pieces that break the printed one as a finding
// (`printed_form`), with a witness, without failing on them.
namespace {
// Is q = n/d (n, d > 0) the square of an integer j? Sets j.
bool integer_square(const Rational& q, Integer& j) {
  if (denominator(q) != 1 || q.sign() < 0) return false;
  j = sqrt(numerator(q));
  return j * j == numerator(q);
}
bool is_power_of_two(const Integer& j) { return j > 0 && (j & (j - 1)) == 0; }
}  // namespace

CheckResult claim_3_3_4(const EventCheckInput& in, Check& check) {
  const EventReplay& r = in.replay;
  Part lengths{"lengths", "each new piece has |x - y|/|a - b| = 2^k for an integer k >= 1 (exactly)"};
  Part positions{"positions", "each new piece's endpoints are at integer multiples of its length from x and from y "
                              "(exactly)"};
  std::size_t pieces = 0, printed_breaks = 0, rounded = 0;
  Json printed_witness = nullptr;
  int deepest = 0;
  const std::vector<bool> exact = exact_midpoints(in);
  Rational w2, p2, e2;
  Integer j;
  for (const LoggedEvent& e : in.log.events) {
    if (e.kind != LoggedKind::Midpoint) continue;
    const Segment& sg = in.input.segments[static_cast<std::size_t>(e.input_segment)];
    const Point2& x = in.input.points[sg.a];
    const Point2& y = in.input.points[sg.b];
    exact::squared_distance(x, y, w2);
    for (const std::pair<Index, Index>& piece_ends : {std::pair{e.sub_a, e.id}, std::pair{e.id, e.sub_b}}) {
      // Not a structured binding: clang 14 (the fuzz build) cannot capture one in a lambda.
      const Index u = piece_ends.first, v = piece_ends.second;
      if (!(u < exact.size() && v < exact.size() && exact[u] && exact[v])) {
        ++rounded;
        continue;
      }
      const Point2& a = r.points[u];
      const Point2& b = r.points[v];
      ++pieces;
      exact::squared_distance(a, b, p2);
      const auto witness = [&] {
        return Json{{"step", e.step}, {"line", e.line}, {"piece", {u, v}}, {"input_segment", e.input_segment},
                    {"ratio_squared", exact::str(w2 / p2)}};
      };
      // |x - y| / |a - b| = 2^k, k >= 1  <=>  the squared ratio is an integer 4^k (a power of two
      // with an even exponent), k >= 1.
      const Rational q = w2 / p2;
      int k = -1;
      if (denominator(q) == 1 && is_power_of_two(numerator(q))) {
        const std::size_t bits = msb(numerator(q));
        if (bits % 2 == 0) k = static_cast<int>(bits / 2);
      }
      if (k < 1) {
        lengths.add(witness);
        continue;
      }
      deepest = std::max(deepest, k);
      bool printed_ok = true;
      for (const Point2* end : {&x, &y}) {
        for (const Point2* pt : {&a, &b}) {
          exact::squared_distance(*end, *pt, e2);
          if (!integer_square(e2 / p2, j)) {
            positions.add(witness);
          } else if (j != 0 && !is_power_of_two(j)) {
            printed_ok = false;
          }
        }
      }
      if (!printed_ok) {
        ++printed_breaks;
        if (printed_witness.is_null()) printed_witness = witness();
      }
    }
  }
  CheckResult res = check.result();
  set_decided(res, lengths.count + positions.count, lengths.undecidable || positions.undecidable ? 1 : 0);
  check.details["applicable"] = true;
  check.details["events_checked"] = pieces;
  check.details["rounded_pieces"] =
      Json{{"pieces", rounded},
           {"note", "pieces with an endpoint that is not an exact midpoint (an engine's midpoint rounded to doubles, or "
                    "one on a piece rounding moved): outside the claim, not among the decided events"}};
  check.details["deepest_k"] = deepest;
  check.details["printed_form"] = Json{{"claim", "|x - a|/|a - b| is zero or an integral power of two (as printed)"},
                                 {"pieces_breaking_it", printed_breaks},
                                 {"witness", printed_witness},
                                 {"note", "the proof of Lemma 3.3.6 uses 'a nonnegative integer', which is checked"}};
  check.details["parts"] = Json::array({lengths.to_json(), positions.to_json()});
  res.details = std::move(check.details);
  res.worst = Json{{"lengths", lengths.count}, {"positions", positions.count}, {"deepest_k", deepest}};
  if (!lengths.witnesses.empty()) res.witness = lengths.witnesses[0];
  else if (!positions.witnesses.empty()) res.witness = positions.witnesses[0];
  res.summary = std::string(to_string(*res.verdict)) + ": " + std::to_string(pieces) + " pieces decided exactly (" +
                std::to_string(rounded) + " outside the claim: rounded midpoints), deepest k " +
                std::to_string(deepest) + "; " + std::to_string(printed_breaks) +
                " break the printed power-of-two form";
  return res;
}

}  // namespace drlab::verify::per_event
