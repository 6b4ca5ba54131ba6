// pythagorean-fans: many small-angle clusters whose input meets Assumptions 2.2.1 (Omega = the
// convex hull, its boundary made of segments) and 5.4.1 EXACTLY, as the verifier decides them
// (issue 22, requirement 2). No thesis figure: the family exists so that the grading theorems
// of Chapters II, V and VI (Lemma 2.5.4, Lemma 5.4.3, Theorem 5.4.4, Theorem 6.2.3, ...) get a
// verdict instead of `n/a`.
//
// Why the lengths are exact. Assumption 5.4.1 (a) (thesis line 1173): two adjoining input
// segments meeting at an angle other than pi have |S1|/|S2| = 2^k. The verifier decides it on
// the doubles of the file, exactly (verify/hypotheses/assumptions.cpp: |S1|^2/|S2|^2 must be a
// power of 4 as a rational). A segment of direction angle phi and length L ends at
// x + L (cos phi, sin phi); for that to be a double exactly, (cos phi, sin phi) must be
// rational, i.e. (a/c, b/c) for a Pythagorean triple a^2 + b^2 = c^2, and L a multiple of c
// (times a power of two). So:
//   * M = the product of `primes` (each a prime = 1 mod 4; default 5 13 17 29, M = 32045);
//   * the palette = the unit directions (a/c, b/c) of every primitive triple with c | M, under
//     the 8 symmetries (x, y) -> (+-x, +-y), (+-y, +-x), plus the 4 axis directions (c = 1).
//     Every c of the palette divides M, so M (a/c, b/c) is an integer vector;
//   * every spoke has length M 2^(1-t), t in [0, levels-1]: its endpoint is the apex plus an
//     integer vector times 2^(1-t), a dyadic rational, exact in binary (magnitudes < 2^34,
//     denominators <= 2^(levels-1): far inside 53 bits);
//   * every box segment has length S = 8 M (a cell side), again M times a power of two.
// Hence any two segments sharing a vertex have lengths M 2^i and M 2^j: ratio 2^(i-j) exactly,
// and Assumption 5.4.1 holds with no rounding anywhere. Every midpoint of midpoint splitting is
// the mean of two dyadics, again a dyadic with one more bit, so the lengths of Claim 3.3.4
// (|x - y|/|a - b| = 2^k) stay exact for ~15 levels of splitting beyond what any run reaches.
// The final scaling by 2^-s (s = floor(log2 S), so a cell is in [1, 2) across) is exact.
//
// The layout (no crossings by construction; kernel::validate_pslg rechecks it exactly):
//   * a `cols` x `rows` grid of square cells of side S inside the box [0, cols S] x [0, rows S];
//     the box boundary is the chain of the cells' sides (2 (cols + rows) segments of length S),
//     so the hull's boundary is a union of segments (Assumption 2.2.1 (d)) and Omega is the hull
//     (no holes);
//   * one fan (a cluster) at every cell center, and (`boundary_fans`) one at every vertex of the
//     box chain, its spokes pointing strictly into the box. Every spoke is at most S/4 long:
//     interior fans stay in the disc of radius S/4 about their cell center, boundary fans in the
//     disc of radius S/4 about their vertex, and these discs are pairwise disjoint (centers at
//     least S/sqrt 2 apart), so two fans never meet and no spoke meets the box but at its apex;
//   * per fan: k spokes, k uniform in [spokes_min, spokes_max]; when tight_window > 0 the first
//     two are a random palette pair meeting at an angle in [angle_min, angle_min + tight_window]
//     (so theta* of the input is in that window whenever some fan has one), the others random
//     palette directions at least angle_min from every spoke already chosen (and, at a boundary
//     vertex, from the two box segments); each spoke's t uniform in [0, levels - 1]. A fan gets
//     fewer spokes when 64 draws find no room.
//   The angles used for the choice are double readings (atan2) of the exact directions, and a
//   choice needs a margin of 1e-9 degrees over angle_min: the exact angle then is >= angle_min
//   too (atan2's error is ~1e-14 degrees). No palette angle is exactly 45 or 60 degrees (their
//   cosines are irrational, a palette dot product is rational).
//
// What the generator guarantees, exactly: Assumption 2.2.1 (a)-(d) and Assumption 5.4.1, hence
// Assumption 3.3.3 (5.4.1 gives ess = 1 for every pair, Definition 3.3.2; thesis line 1177);
// theta* >= angle_min. With angle_min >= 45 and spokes_max <= 6 also Assumption 3.2.1: (a)
// theta* >= pi/4; (b) degree <= 6 at a cell center, at most 2 + 3 at a box vertex (three
// spokes 45 degrees apart fit strictly inside a half turn at most); (c) only a vertex whose
// angles are all acute is tested, i.e. a cell center with k in {5, 6} spokes (k <= 4 angles
// below 90 do not fill 360), and ln(2 cos theta) is concave on (0, pi/2), so by Jensen
// prod 2 cos theta_i <= (2 cos(2 pi/k))^k <= 1 <= 2. The family's test (tests/generators/
// test_exact_inputs.cpp) decides all of this with the verifier's own classification for many
// seeds, and that one ulp on one coordinate breaks Assumption 5.4.1.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "generators/families.h"
#include "generators/random.h"

namespace drlab::generators {

namespace {

const std::string F = "pythagorean-fans";

// A palette direction: the integer vector (x, y) of length c (a primitive triple, or an axis
// with c = 1), and its direction angle in degrees in [0, 360) (a reading).
struct Dir {
  std::int64_t x, y, c;
  double deg;
};

bool is_prime(std::int64_t n) {
  if (n < 2) return false;
  for (std::int64_t d = 2; d * d <= n; ++d)
    if (n % d == 0) return false;
  return true;
}

std::int64_t gcd(std::int64_t a, std::int64_t b) {
  while (b != 0) { const std::int64_t t = a % b; a = b; b = t; }
  return a;
}

double angle_deg(std::int64_t x, std::int64_t y) {
  double d = std::atan2(static_cast<double>(y), static_cast<double>(x)) * (180.0 / std::numbers::pi);
  if (d < 0) d += 360.0;
  if (d >= 360.0) d -= 360.0;
  return d;
}

// The palette of M, sorted counter-clockwise exactly (upper half plane first, then the sign of
// the cross product; the integers are below 2^25, their products below 2^50).
std::vector<Dir> palette(std::int64_t M) {
  std::vector<Dir> out;
  auto add = [&](std::int64_t x, std::int64_t y, std::int64_t c) {
    for (const Dir& d : out)
      if (d.x == x && d.y == y) return;
    out.push_back({x, y, c, angle_deg(x, y)});
  };
  add(1, 0, 1); add(0, 1, 1); add(-1, 0, 1); add(0, -1, 1);
  // Primitive triples (m^2 - n^2, 2 m n, m^2 + n^2), m > n > 0 coprime of opposite parity.
  for (std::int64_t m = 2; m * m < M + 1; ++m)
    for (std::int64_t n = 1; n < m; ++n) {
      if ((m - n) % 2 == 0 || gcd(m, n) != 1) continue;
      const std::int64_t c = m * m + n * n;
      if (c > M || M % c != 0) continue;
      const std::int64_t a = m * m - n * n, b = 2 * m * n;
      for (int swap = 0; swap < 2; ++swap)
        for (int sx = -1; sx <= 1; sx += 2)
          for (int sy = -1; sy <= 1; sy += 2) {
            const std::int64_t u = swap ? b : a, v = swap ? a : b;
            add(sx * u, sy * v, c);
          }
    }
  auto upper = [](const Dir& d) { return d.y > 0 || (d.y == 0 && d.x > 0); };
  std::sort(out.begin(), out.end(), [&](const Dir& p, const Dir& q) {
    const bool up = upper(p), uq = upper(q);
    if (up != uq) return up;
    // Integers scaled to a common length would overflow; the sign of the cross product of the
    // integer vectors is the sign of the cross product of the unit vectors.
    return p.x * q.y - p.y * q.x > 0;
  });
  return out;
}

double gap_deg(double a, double b) {
  const double d = std::fabs(a - b);
  return std::min(d, 360.0 - d);
}

constexpr double kMargin = 1e-9;  // degrees over angle_min (see the header)

// Where the spokes of an apex may point: everywhere (a cell center), or strictly inside the
// sector (from, from + width) (a box vertex; its sides are the box segments' directions).
struct Sector {
  bool full = true;
  double from = 0, width = 360;
};

bool in_sector(const Sector& s, double deg, double amin) {
  if (s.full) return true;
  double rel = deg - s.from;
  if (rel < 0) rel += 360.0;
  return rel >= amin + kMargin && s.width - rel >= amin + kMargin;
}

}  // namespace

FamilyInfo pythagorean_fans_family() {
  FamilyInfo f;
  f.name = "pythagorean-fans";
  f.figure = "";
  f.description =
      "clusters of segments along Pythagorean directions, lengths M 2^j, in a box made of segments: Assumptions "
      "2.2.1 (Omega = hull) and 5.4.1 hold exactly, input angles down to angle_min";
  f.thesis_sentence =
      "No figure: inputs on which the hypotheses of the grading theorems hold exactly (issue 22, requirement 2): "
      "Assumption 2.2.1 with the hull's boundary made of segments and Assumption 5.4.1 (a), 'If S1, S2 are two "
      "adjoining input segments that meet at angle other than pi, then |S1|/|S2| = 2^k' (section 5.4), hence "
      "Assumption 3.3.3; Assumption 3.2.1 too when angle_min >= 45 and spokes_max <= 6.";
  f.params = {
      int_param("cols", "3", 1, 64, "cells across (one cluster at each cell center)"),
      int_param("rows", "3", 1, 64, "cells up"),
      int_param("spokes_min", "3", 1, 24, "fewest segments of a cluster"),
      int_param("spokes_max", "8", 1, 24, "most segments of a cluster"),
      real_param("angle_min", "2", 0.25, 60, false, false,
                 "smallest angle between two segments of a cluster (and a boundary cluster's segment and the box), "
                 "degrees"),
      real_param("tight_window", "1", 0, 30, false, false,
                 "the first two segments of every cluster meet at an angle in [angle_min, angle_min + tight_window] "
                 "degrees (0: no such pair is forced)"),
      int_param("levels", "4", 1, 8, "segment lengths M 2^(1-t), t uniform in [0, levels - 1] (box sides 8 M)"),
      bool_param("boundary_fans", "true", "a cluster also at every vertex of the box chain, pointing inward"),
      list_param("primes", "5,13,17,29", 1, 12, 5, 1e7, false, false,
                 "primes = 1 mod 4 (repeats allowed) whose product M <= 2^24 is the common multiple of the "
                 "hypotenuses: the palette is every primitive Pythagorean direction with hypotenuse dividing M"),
  };
  f.uses_seed = true;
  f.random_family = false;  // the thesis corpus's rotation is unchanged; see `corpus --exact`
  f.make = make_pythagorean_fans;
  return f;
}

Built make_pythagorean_fans(const Params& p, std::uint64_t seed) {
  const std::int64_t cols = p.integer("cols"), rows = p.integer("rows");
  const std::int64_t kmin = p.integer("spokes_min"), kmax = p.integer("spokes_max");
  const double amin = p.real("angle_min"), window = p.real("tight_window");
  const std::int64_t levels = p.integer("levels");
  const bool boundary = p.boolean("boundary_fans");
  if (kmin > kmax) refuse(F, "spokes_min=" + std::to_string(kmin) + " exceeds spokes_max=" + std::to_string(kmax));
  std::int64_t M = 1;
  for (double q : p.list("primes")) {
    const auto n = static_cast<std::int64_t>(q);
    if (static_cast<double>(n) != q || !is_prime(n) || n % 4 != 1)
      refuse(F, "primes: " + shortest(q) + " is not a prime = 1 mod 4 (only those are hypotenuses of primitive "
                "Pythagorean triples)");
    M *= n;
    if (M > (std::int64_t{1} << 24)) refuse(F, "primes: their product exceeds 2^24 (coordinates would leave 53 bits)");
  }
  const std::vector<Dir> pal = palette(M);
  const std::int64_t S = 8 * M;  // cell side: 8 M, so a spoke (<= 2 M) is at most S/4
  int s = 0;
  while ((std::int64_t{2} << s) <= S) ++s;  // 2^s <= S < 2^(s+1)
  const auto coord = [&](double units) { return std::ldexp(units, -s); };  // exact

  // Palette pairs in the tight window, once.
  std::vector<std::pair<std::size_t, std::size_t>> tight;
  if (window > 0)
    for (std::size_t i = 0; i < pal.size(); ++i)
      for (std::size_t j = 0; j < pal.size(); ++j) {
        if (i == j) continue;
        const double g = gap_deg(pal[i].deg, pal[j].deg);
        if (g >= amin + kMargin && g <= amin + window) tight.emplace_back(i, j);
      }

  Built b;
  // The box chain first: its vertices counter-clockwise from (0, 0), each side cut at the cells.
  struct Apex {
    double x, y;  // in units (integers)
    Sector sector;
    Index index;
  };
  std::vector<Apex> apexes;
  {
    std::vector<std::pair<std::int64_t, std::int64_t>> chain;
    for (std::int64_t i = 0; i < cols; ++i) chain.emplace_back(i, 0);
    for (std::int64_t j = 0; j < rows; ++j) chain.emplace_back(cols, j);
    for (std::int64_t i = cols; i > 0; --i) chain.emplace_back(i, rows);
    for (std::int64_t j = rows; j > 0; --j) chain.emplace_back(0, j);
    const auto n = static_cast<Index>(chain.size());
    for (Index v = 0; v < n; ++v) {
      const auto [i, j] = chain[v];
      const double x = static_cast<double>(i * S), y = static_cast<double>(j * S);
      b.pslg.points.push_back({coord(x), coord(y)});
      b.pslg.segments.push_back({v, (v + 1) % n, 0});
      // The inward sector at this vertex: a side's open half plane, or a corner's quarter.
      Sector sec;
      sec.full = false;
      const bool left = i == 0, right = i == cols, bottom = j == 0, top = j == rows;
      if (bottom && left) sec = {false, 0, 90};
      else if (bottom && right) sec = {false, 90, 90};
      else if (top && right) sec = {false, 180, 90};
      else if (top && left) sec = {false, 270, 90};
      else if (bottom) sec = {false, 0, 180};
      else if (right) sec = {false, 90, 180};
      else if (top) sec = {false, 180, 180};
      else sec = {false, 270, 180};
      if (boundary) apexes.push_back({x, y, sec, v});
    }
  }
  for (std::int64_t j = 0; j < rows; ++j)
    for (std::int64_t i = 0; i < cols; ++i) {
      const double x = static_cast<double>(i * S + S / 2), y = static_cast<double>(j * S + S / 2);
      b.pslg.points.push_back({coord(x), coord(y)});
      apexes.push_back({x, y, Sector{}, static_cast<Index>(b.pslg.points.size() - 1)});
    }

  nlohmann::json clusters = nlohmann::json::array();
  double smallest = HUGE_VAL;
  std::size_t spokes_total = 0;
  for (std::size_t a = 0; a < apexes.size(); ++a) {
    const Apex& ap = apexes[a];
    Rng rng(sub_seed(seed, a));
    const auto k = static_cast<std::size_t>(rng.between(kmin, kmax));
    std::vector<std::size_t> chosen;
    const auto fits = [&](std::size_t d) {
      if (!in_sector(ap.sector, pal[d].deg, amin)) return false;
      for (std::size_t c : chosen)
        if (gap_deg(pal[c].deg, pal[d].deg) < amin + kMargin) return false;
      return true;
    };
    if (k >= 2 && !tight.empty()) {
      std::vector<std::size_t> ok;  // the tight pairs inside this apex's sector
      for (std::size_t t = 0; t < tight.size(); ++t)
        if (in_sector(ap.sector, pal[tight[t].first].deg, amin) && in_sector(ap.sector, pal[tight[t].second].deg, amin))
          ok.push_back(t);
      if (!ok.empty()) {
        const auto& pr = tight[ok[rng.below(ok.size())]];
        chosen = {pr.first, pr.second};
      }
    }
    for (int tries = 0; chosen.size() < k && tries < 64; ++tries) {
      const auto d = static_cast<std::size_t>(rng.below(pal.size()));
      if (fits(d)) chosen.push_back(d);
    }
    // The cluster's own smallest angle (a reading), for the sidecar.
    double own = HUGE_VAL;
    for (std::size_t u = 0; u < chosen.size(); ++u)
      for (std::size_t v = u + 1; v < chosen.size(); ++v) own = std::min(own, gap_deg(pal[chosen[u]].deg, pal[chosen[v]].deg));
    std::vector<std::int64_t> ts;
    for (std::size_t d : chosen) {
      const std::int64_t t = rng.between(0, levels - 1);
      ts.push_back(t);
      const Dir& dir = pal[d];
      // The spoke's vector: (M / c) (x, y) 2^(1 - t), integers times a power of two (exact).
      const double f = std::ldexp(1.0, static_cast<int>(1 - t));
      const double dx = static_cast<double>((M / dir.c) * dir.x) * f, dy = static_cast<double>((M / dir.c) * dir.y) * f;
      b.pslg.points.push_back({coord(ap.x + dx), coord(ap.y + dy)});
      b.pslg.segments.push_back({ap.index, static_cast<Index>(b.pslg.points.size() - 1), 0});
    }
    spokes_total += chosen.size();
    if (own < smallest) smallest = own;
    clusters.push_back({{"apex", ap.index}, {"boundary", !ap.sector.full}, {"spokes", chosen.size()},
                        {"smallest_angle_deg", own == HUGE_VAL ? nlohmann::json(nullptr) : nlohmann::json(own)}});
  }
  b.properties["M"] = M;
  b.properties["palette_directions"] = pal.size();
  b.properties["cell_side"] = coord(static_cast<double>(S));
  // The common length unit: every segment is shell_unit 2^j long. drlab mesh --shell-unit takes
  // it so that the shell engines' off-center points are exact (docs/exact-inputs.md).
  b.properties["shell_unit"] = coord(static_cast<double>(M));
  b.properties["clusters"] = clusters.size();
  b.properties["spokes"] = spokes_total;
  b.properties["smallest_cluster_angle_deg"] = smallest == HUGE_VAL ? nlohmann::json(nullptr) : nlohmann::json(smallest);
  b.properties["exact"] =
      "every segment has length M 2^j (j an integer) and dyadic endpoints: Assumptions 2.2.1 (hull of segments) and "
      "5.4.1 hold exactly";
  b.properties["cluster_list"] = clusters;
  return b;
}

}  // namespace drlab::generators
