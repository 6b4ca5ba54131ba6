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
// input segments themselves have ratio 1). The claim is about exact midpoints; the engine's are
// rounded to doubles, which moves each endpoint by at most about an ulp U of the coordinates,
// so a length (or position) is accepted when it is within 4U of the claimed one: the count of
// exact agreements is reported beside it. The second part as printed is not what the proof of
// Lemma 3.3.6 uses: it uses "a nonnegative integer" (k = |x - a|/(2 r_p)), and the printed
// "power of two" is false already for the second split of a segment ([4, 6] on [0, 8] has
// |x - b|/|a - b| = 3). The check decides the integer form and counts the pieces that break the
// printed one as a finding (`printed_form`), with a witness, without failing on them.
CheckResult claim_3_3_4(const EventCheckInput& in, Check& check) {
  const EventReplay& r = in.replay;
  Part lengths{"lengths", "each new piece has |x - y|/|a - b| = 2^k for an integer k >= 1 (within 4 ulps of the "
                          "coordinates)"};
  Part positions{"positions", "each new piece's endpoints are at integer multiples of its length from x and from y "
                              "(within 4 ulps of the coordinates)"};
  std::size_t pieces = 0, exact_lengths = 0, printed_breaks = 0;
  Json printed_witness = nullptr;
  int deepest = 0;
  using LD = long double;
  const auto len = [](const Point2& a, const Point2& b) {
    return std::hypot(static_cast<LD>(a.x) - b.x, static_cast<LD>(a.y) - b.y);
  };
  for (const LoggedEvent& e : in.log.events) {
    if (e.kind != LoggedKind::Midpoint) continue;
    const Segment& sg = in.input.segments[static_cast<std::size_t>(e.input_segment)];
    const Point2& x = in.input.points[sg.a];
    const Point2& y = in.input.points[sg.b];
    const LD whole = len(x, y);
    for (const std::pair<Index, Index>& piece_ends : {std::pair{e.sub_a, e.id}, std::pair{e.id, e.sub_b}}) {
      // Not a structured binding: clang 14 (the fuzz build) cannot capture one in a lambda.
      const Index u = piece_ends.first, v = piece_ends.second;
      const Point2& a = r.points[u];
      const Point2& b = r.points[v];
      ++pieces;
      const LD piece = len(a, b);
      const double big = std::max({std::abs(x.x), std::abs(x.y), std::abs(y.x), std::abs(y.y), std::abs(a.x),
                                   std::abs(a.y), std::abs(b.x), std::abs(b.y)});
      const LD slack = 4 * static_cast<LD>(basic::ulp_of(big));
      // In long double throughout: at the precision floor a piece can be 10^-310 of its
      // segment, past double's range (the ratio would overflow to inf).
      const int k = static_cast<int>(std::lround(std::log2(whole) - std::log2(piece)));
      const LD ideal = std::ldexp(whole, -k);
      deepest = std::max(deepest, k);
      const auto witness = [&] {
        return Json{{"step", e.step}, {"line", e.line}, {"piece", {u, v}}, {"input_segment", e.input_segment},
                    {"log2_ratio", static_cast<double>(std::log2(whole) - std::log2(piece))}};
      };
      if (k < 1 || std::abs(piece - ideal) > slack) {
        lengths.add(witness);
        continue;
      }
      Rational w2, p2;
      exact::squared_distance(x, y, w2);
      exact::squared_distance(a, b, p2);
      if (w2 == p2 * Rational(Integer(1) << (2 * k))) ++exact_lengths;
      bool printed_ok = true;
      for (const Point2* end : {&x, &y}) {
        for (const Point2* q : {&a, &b}) {
          const LD t = len(*end, *q) / ideal;
          const LD j = std::round(t);
          if (std::abs(len(*end, *q) - j * ideal) > slack * (1 + j)) {
            positions.add(witness);
          } else if (j != 0 && std::exp2(std::round(std::log2(j))) != j) {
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
  check.details["exact_lengths"] = exact_lengths;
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
  res.summary = std::string(res.passed ? "holds" : "FAILS") + ": " + std::to_string(pieces) + " pieces (" +
                std::to_string(exact_lengths) + " exactly), deepest k " + std::to_string(deepest) + "; " +
                std::to_string(printed_breaks) + " break the printed power-of-two form";
  return res;
}

}  // namespace drlab::verify::per_event
