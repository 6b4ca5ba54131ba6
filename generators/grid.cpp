// grid: a k x k lattice of points inside a square boundary, a degeneracy stress (every unit
// square of the lattice is a cocircular quadruple). No thesis figure: Chapter II's
// "the common strategy of ignoring degeneracy is employed" (section 2.1) is what this
// family tests against.
//
// Geometry: lattice points (i s, j s) for i, j = 1..k and the square [0, (k + 1) s]^2 (its four
// corners and four sides), s = `spacing`. With the default s = 1 every coordinate is a small
// integer, so every cocircularity is exact in floating point; the boundary corners extend the
// lattice and are cocircular with it too. The optional `boundary_points` also puts lattice
// points on the sides (the sides are then split into k + 1 segments), making the whole point
// set the (k + 2) x (k + 2) lattice.
#include "generators/families.h"

namespace drlab::generators {

FamilyInfo grid_family() {
  FamilyInfo f;
  f.name = "grid";
  f.figure = "";
  f.description = "k x k lattice of points inside a square boundary (cocircular quadruples everywhere)";
  f.thesis_sentence =
      "No figure: a degeneracy stress (\"In this thesis, the common strategy of ignoring degeneracy is employed to "
      "simplify the exposition.\", section 2.1).";
  f.params = {int_param("k", "8", 1, 1000, "lattice points per side"),
              real_param("spacing", "1", 0, kInf, true, false, "lattice spacing"),
              bool_param("boundary_points", "false", "also put lattice points on the square's sides")};
  f.make = make_grid;
  return f;
}

Built make_grid(const Params& p, std::uint64_t) {
  const auto k = static_cast<Index>(p.integer("k"));
  const double s = p.real("spacing");
  const bool on_sides = p.boolean("boundary_points");
  Built b;
  const double side = static_cast<double>(k + 1) * s;
  // Boundary loop, counter-clockwise from (0, 0).
  std::vector<Point2> loop;
  const Index per_side = on_sides ? k + 1 : 1;
  auto at = [&](Index t) { return on_sides ? static_cast<double>(t) * s : (t == 0 ? 0.0 : side); };
  for (Index t = 0; t < per_side; ++t) loop.push_back({at(t), 0});
  for (Index t = 0; t < per_side; ++t) loop.push_back({side, at(t)});
  for (Index t = 0; t < per_side; ++t) loop.push_back({at(per_side - t), side});
  for (Index t = 0; t < per_side; ++t) loop.push_back({0, at(per_side - t)});
  for (Index i = 0; i < loop.size(); ++i) {
    b.pslg.points.push_back(loop[i]);
    b.pslg.segments.push_back({i, static_cast<Index>((i + 1) % loop.size()), 0});
  }
  for (Index j = 1; j <= k; ++j)
    for (Index i = 1; i <= k; ++i) b.pslg.points.push_back({static_cast<double>(i) * s, static_cast<double>(j) * s});
  b.properties["lattice_points"] = static_cast<std::uint64_t>(k) * k;
  b.properties["side"] = side;
  return b;
}

}  // namespace drlab::generators
