// Building blocks for the polygon families (`lake`, `random-polygon`): star-shaped rings,
// disjoint discs for islands, and vertex budgets.
//
// Simplicity by construction: a ring whose vertices have strictly increasing polar angles
// about a centre c (each gap below pi) and positive radii is star-shaped about c, hence
// simple -- every edge lies in its own angular wedge, and wedges meet only along the rays
// through the vertices. A linear map (the `aspect` squeeze) keeps this, and so does moving one
// vertex along its own ray. Islands live in pairwise disjoint discs inside the inscribed disc of
// the outer ring, so no two rings can meet. Everything is checked again afterwards by the exact
// validator; the construction only makes the check pass.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "engine/core/pslg.h"
#include "generators/random.h"

namespace drlab::generators {

// Vertices at polar angles `angles` (strictly increasing, within one turn) and radii `radii`
// about `center`, then scaled by (sx, sy) about `center`. Counter-clockwise for sx, sy > 0.
std::vector<Point2> star_ring(Point2 center, const std::vector<double>& angles, const std::vector<double>& radii,
                              double sx = 1.0, double sy = 1.0);

// Angle between the two edges at every vertex of the closed ring, in radians, in [0, pi].
std::vector<double> ring_angles(const std::vector<Point2>& ring);

// A lower bound on the distance from the centre to the ring (before any scaling): for the edge
// between polar (a1, r1) and (a2, r2), min(r1, r2) cos((a2 - a1) / 2).
double star_inradius(const std::vector<double>& angles, const std::vector<double>& radii);

// Largest angular gap of a closed sequence of polar angles (including the wrap-around).
double largest_gap(const std::vector<double>& angles);

struct Disc {
  Point2 center;
  double radius = 0.0;
};

// Places discs of the given radii (final coordinates) at random, pairwise separated by at
// least `gap`, such that the preimage of each under the map (x, y) -> (x, aspect y) lies in the
// disc of radius `region` about the origin. Deterministic in `rng`. Shrinks all radii by 0.85
// and starts over when a disc cannot be placed in 400 tries; nullopt after 40 shrinks.
std::optional<std::vector<Disc>> place_discs(Rng& rng, std::vector<double> radii, double region, double aspect,
                                             double gap);

// Splits `total` into `weights.size()` parts, each at least `minimum`, proportionally to the
// weights for the rest (largest remainder; ties to the lower index). Requires
// total >= minimum * weights.size().
std::vector<std::size_t> split_counts(std::size_t total, const std::vector<double>& weights, std::size_t minimum);

// Appends the ring as points and a closed loop of segments; returns the index of its first point.
Index append_ring(Pslg& g, const std::vector<Point2>& ring);

}  // namespace drlab::generators
