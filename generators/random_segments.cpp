// random-segments: random non-crossing segments inside a box, the box boundary included so
// that the hull condition of Assumption 2.2.1(d) holds.
//
// The box is [0, size]^2 (4 points, 4 segments, first in the output). Each of the `count`
// segments gets a centre uniform in the box, a direction uniform in [0, pi) and a length
// uniform in [length_min, length_max], all from the seed; it is kept when it is disjoint from
// every kept segment and from the box (decided exactly, kernel::classify) and at least `gap`
// away from them (measured in floating point: a knob against needle-thin features, not a
// validity test). Rejected draws are retried up to 200 * count times in all; a parameter set
// that cannot be packed in that many draws is refused (deterministically: it depends only on
// the parameters and the seed). Exactly `count` random segments, so count + 4 segments and
// 2 count + 4 points in all.
#include <cmath>
#include <cstdint>

#include "engine/kernel/predicates.h"
#include "generators/families.h"
#include "generators/geometry.h"
#include "generators/random.h"

namespace drlab::generators {

FamilyInfo random_segments_family() {
  FamilyInfo f;
  f.name = "random-segments";
  f.figure = "";
  f.description = "random non-crossing segments inside a box (box boundary included: Assumption 2.2.1(d))";
  f.thesis_sentence =
      "No figure: \"item (d) can always be satisfied by augmenting an arbitrary PSLG which does not satisfy it "
      "with a bounding polygon (typically a rectangle)\" (section 2.2); random segments are the arbitrary PSLG.";
  f.params = {int_param("count", "50", 0, 20000, "number of random segments (the box adds 4 more)"),
              real_param("length_min", "0.02", 0, kInf, true, false, "shortest segment"),
              real_param("length_max", "0.2", 0, kInf, true, false, "longest segment"),
              real_param("size", "1", 0, kInf, true, false, "side of the box [0, size]^2"),
              real_param("gap", "0.002", 0, kInf, false, false,
                         "minimum distance between distinct segments and to the box")};
  f.uses_seed = true;
  f.random_family = true;
  f.make = make_random_segments;
  return f;
}

Built make_random_segments(const Params& p, std::uint64_t seed) {
  const std::string F = "random-segments";
  const auto count = static_cast<std::size_t>(p.integer("count"));
  const double lmin = p.real("length_min"), lmax = p.real("length_max"), size = p.real("size"), gap = p.real("gap");
  if (lmin > lmax) refuse(F, "length_min=" + shortest(lmin) + " exceeds length_max=" + shortest(lmax));
  if (lmin + 2 * gap >= size)
    refuse(F, "length_min + 2 gap = " + shortest(lmin + 2 * gap) + " must be below size=" + shortest(size) +
                  " for a segment to fit in the box");
  Built b;
  Pslg& g = b.pslg;
  g.points = {{0, 0}, {size, 0}, {size, size}, {0, size}};
  g.segments = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 0, 0}};
  // Uniform grid of buckets over the box for the candidate tests (cell >= length_max + gap,
  // so a candidate can only meet segments whose midpoint is in the 3 x 3 neighbouring cells).
  const double cell = std::max(lmax + gap, size / 256);
  const auto cells = static_cast<std::size_t>(std::ceil(size / cell)) + 1;
  std::vector<std::vector<Index>> bucket(cells * cells);
  auto cell_of = [&](double v) { return std::min(cells - 1, static_cast<std::size_t>(std::max(0.0, v / cell))); };
  Rng rng(sub_seed(seed, 1));
  const std::size_t max_draws = 200 * std::max<std::size_t>(count, 1);
  // The draws bound the attempts, not the work: on a crowded box each attempt tests thousands
  // of placed segments (issue 26: count=20000 was refused only after 109 s). The candidate
  // tests are counted too and bounded; a refusal stays deterministic (it depends only on the
  // parameters and the seed), and about a second of tests is far above what any packing that
  // succeeds needs (the golden count=12 makes a few hundred).
  constexpr std::uint64_t kMaxTests = 20000000;
  std::uint64_t tests = 0;
  std::size_t draws = 0;
  while (g.segments.size() - 4 < count) {
    if (tests > kMaxTests)
      refuse(F, "could place only " + std::to_string(g.segments.size() - 4) + " of count=" + std::to_string(count) +
                    " non-crossing segments (lengths in [" + shortest(lmin) + ", " + shortest(lmax) + "], gap " +
                    shortest(gap) + ") within " + std::to_string(kMaxTests) +
                    " candidate tests; lower count, the lengths or the gap");
    if (++draws > max_draws)
      refuse(F, "could place only " + std::to_string(g.segments.size() - 4) + " of count=" + std::to_string(count) +
                    " non-crossing segments (lengths in [" + shortest(lmin) + ", " + shortest(lmax) + "], gap " +
                    shortest(gap) + ") in " + std::to_string(max_draws) +
                    " draws; lower count, the lengths or the gap");
    const double len = rng.uniform(lmin, lmax);
    const double cx = rng.uniform(0, size), cy = rng.uniform(0, size);
    const Point2 u = unit_radians(rng.uniform(0, kPi));
    const Point2 a{cx - 0.5 * len * u.x, cy - 0.5 * len * u.y}, c{cx + 0.5 * len * u.x, cy + 0.5 * len * u.y};
    // Inside the box with the gap (strict, so no endpoint touches the box).
    if (!(std::min(a.x, c.x) > gap && std::min(a.y, c.y) > gap && std::max(a.x, c.x) < size - gap &&
          std::max(a.y, c.y) < size - gap))
      continue;
    if (a == c) continue;
    const std::size_t ci = cell_of(cx), cj = cell_of(cy);
    bool ok = true;
    for (std::size_t dj = cj == 0 ? 0 : cj - 1; ok && dj <= std::min(cells - 1, cj + 1); ++dj)
      for (std::size_t di = ci == 0 ? 0 : ci - 1; ok && di <= std::min(cells - 1, ci + 1); ++di)
        for (Index s : bucket[dj * cells + di]) {
          ++tests;
          const Point2 p0 = g.points[g.segments[s].a], p1 = g.points[g.segments[s].b];
          if (kernel::classify(a, c, p0, p1) != kernel::SegmentRelation::Disjoint ||
              segment_segment_distance(a, c, p0, p1) < gap) {
            ok = false;
            break;
          }
        }
    if (!ok) continue;
    const auto ia = static_cast<Index>(g.points.size());
    g.points.push_back(a);
    g.points.push_back(c);
    bucket[cj * cells + ci].push_back(static_cast<Index>(g.segments.size()));
    g.segments.push_back({ia, ia + 1, 0});
  }
  b.properties["random_segments"] = count;
  b.properties["draws"] = draws;
  return b;
}

}  // namespace drlab::generators
