// One function per family, each defined in generators/<family>.cpp together with its
// FamilyInfo (name, figure, thesis sentence, parameters). Use generators/registry.h to call
// them by name; these declarations are for the registry and for tests that want one family.
#pragma once

#include <cstdint>

#include "generators/registry.h"

namespace drlab::generators {

// Figure-local families: segments about one vertex. Each takes `box` (default on) and
// `box_margin` (see box_params() below).
Built make_ping_pong(const Params& p, std::uint64_t seed);
Built make_spiral(const Params& p, std::uint64_t seed);
Built make_recursion_1(const Params& p, std::uint64_t seed);
Built make_recursion_2(const Params& p, std::uint64_t seed);
Built make_fan(const Params& p, std::uint64_t seed);
Built make_sliver_pair(const Params& p, std::uint64_t seed);
Built make_small_angle_fan(const Params& p, std::uint64_t seed);
Built make_augment_demo(const Params& p, std::uint64_t seed);
// Domains and corpora.
Built make_lake(const Params& p, std::uint64_t seed);
Built make_spiral_mesh(const Params& p, std::uint64_t seed);
Built make_random_polygon(const Params& p, std::uint64_t seed);
Built make_random_segments(const Params& p, std::uint64_t seed);
Built make_grid(const Params& p, std::uint64_t seed);
// Inputs on which Assumptions 2.2.1 (hull of segments) and 5.4.1 hold exactly (issue 22 req 2).
Built make_pythagorean_fans(const Params& p, std::uint64_t seed);

FamilyInfo ping_pong_family();
FamilyInfo spiral_family();
FamilyInfo recursion_1_family();
FamilyInfo recursion_2_family();
FamilyInfo fan_family();
FamilyInfo sliver_pair_family();
FamilyInfo small_angle_fan_family();
FamilyInfo lake_family();
FamilyInfo spiral_mesh_family();
FamilyInfo augment_demo_family();
FamilyInfo random_polygon_family();
FamilyInfo random_segments_family();
FamilyInfo grid_family();
FamilyInfo pythagorean_fans_family();

// The two parameters shared by the figure-local families (Assumption 2.2.1(d) asks that the
// hull boundary be a union of segments; the figures show only the segments about a vertex):
//   box=true        surround the figure by an axis-parallel rectangle (4 points, 4 segments,
//                   appended after the figure's own points and segments);
//   box_margin=1    gap between the figure's bounding box and the rectangle, in units of the
//                   figure's extent D (larger side of its bounding box); the rectangle is then
//                   3 D across. Any margin >= 0.75 keeps the rectangle's vertices out of every
//                   figure segment's diametral disc, so the figure's encroachments are unchanged.
std::vector<ParamSpec> box_params();
// Applies them (no-op when box=false); records "box" in properties.
void apply_box(Built& b, const Params& p);

}  // namespace drlab::generators
