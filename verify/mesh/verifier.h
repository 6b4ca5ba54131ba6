// The basic checks' shared state (internal to verify/, not part of the public API of
// verify/verify.h): class Verifier holds everything the checks share, prepared once --
// per-triangle exact orientations and the area sum, the coordinate -> vertex index, the
// point grids, the mesh topology, and the input segments' chains that conformality finds
// and the other checks read. Each check (or family of checks) is in its own file:
//   verify/mesh/verifier_prepare.cpp    orientations, vertex index, grids
//   verify/mesh/check_complex.cpp       complex (complex_local, complex_finish)
//   verify/mesh/check_conformality.cpp  conformality (the chains)
//   verify/mesh/check_delaunay.cpp      delaunay
//   verify/mesh/check_angles.cpp        angles
//   verify/mesh/check_holes.cpp         holes
//   verify/report/report.cpp              CheckResult / Report JSON
//   verify/verify.cpp              Verifier::run (also the theorem checks), verify_mesh
#pragma once

#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <future>
#include <limits>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "verify/exact.h"
#include "verify/mesh/input_domain.h"
#include "verify/mesh/mesh_topology.h"
#include "verify/mesh/point_grid.h"
#include "verify/verify.h"

namespace drlab::verify::basic {

using json = Json;

// Witness lists are capped; counts never are.
constexpr std::size_t kMaxListed = 20;
// The chain search never follows a vertex farther than this (relative to |s|) from the
// segment, or 2 * segment_tol if that is larger: far enough to find and report badly
// placed Steiner points, near enough to keep a failed search local.
constexpr double kChainSearchCap = 1e-2;

// The spacing of doubles at |x| (x >= 0): 2^(e - 52) for 2^e <= x < 2^(e+1), the smallest
// subnormal below the normal range.
inline double ulp_of(double x) {
  if (!(x >= std::numeric_limits<double>::min())) return std::numeric_limits<double>::denorm_min();
  int e = 0;
  std::frexp(x, &e);  // x = m 2^e, m in [0.5, 1)
  return std::ldexp(1.0, e - 53);
}

inline std::uint64_t edge_key(Index a, Index b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}
inline std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x == 0.0 ? 0.0 : x); }
struct PointKeyHash {
  std::size_t operator()(const std::pair<std::uint64_t, std::uint64_t>& k) const {
    return std::hash<std::uint64_t>()(k.first * 0x9E3779B97F4A7C15ull ^ k.second);
  }
};

inline json rational_json(const Rational& r) { return json{{"exact", exact::str(r)}, {"approx", exact::approx(r)}}; }

// One named part of a check: a count of defects, the first few witnesses, and extras.
struct Part {
  std::string name, what;
  std::size_t count = 0;
  bool undecidable = false;  // could not be decided: fails like a defect
  json witnesses = json::array();
  json extra = json::object();
  // Counts a defect; builds its witness only while the list is short (a mesh of a
  // million clockwise triangles must not build a million witnesses).
  template <class MakeWitness>
  void add(MakeWitness&& make) {
    ++count;
    if (witnesses.size() < kMaxListed) witnesses.push_back(make());
  }
  [[nodiscard]] bool passed() const { return count == 0 && !undecidable; }
  [[nodiscard]] json to_json() const {
    json j{{"part", name}, {"what", what}, {"passed", passed()}, {"count", count}};
    for (const auto& [k, v] : extra.items()) j[k] = v;
    if (!witnesses.empty()) j["witnesses"] = witnesses;
    return j;
  }
};

// Everything the checks share, built once.
class Verifier {
 public:
  // `threads`: how many the basic checks may use (Options::threads resolved; 1 runs them in
  // order on this thread).
  Verifier(const Pslg& input, const TriMesh& mesh, const Options& options, unsigned threads = 1)
      : in_(input), mesh_(mesh), opt_(options), basic_threads_(threads), start_(std::chrono::steady_clock::now()),
        topo_(mesh), P_(mesh.points) {}

  // `domain`, when valid, is build_input_domain(input) under way on another thread.
  Report run(std::future<InputDomain> domain = {});

 private:
  // --- shared preparation ---------------------------------------------------------------
  void compute_orientations();
  void index_vertices();
  void build_grid();

  // --- checks, in the order they run (the area part of complex needs the chains) --------
  void complex_local();
  CheckResult conformality();
  CheckResult delaunay();
  CheckResult angles();
  CheckResult holes();
  CheckResult complex_finish();
  // An empty result of the check `name`, claiming `what` (the report's line for it).
  static CheckResult named_result(const char* name, const char* what);

  // --- witnesses ------------------------------------------------------------------------
  [[nodiscard]] json vertex_json(Index v) const {
    return json{{"vertex", v + mesh_.first_index}, {"x", P_[v].x}, {"y", P_[v].y}};
  }
  [[nodiscard]] json triangle_json(Index t) const {
    json vs = json::array();
    for (Index v : mesh_.triangles[t].v) {
      if (v < P_.size()) vs.push_back(vertex_json(v));
      else vs.push_back(json{{"vertex", static_cast<long long>(v) + mesh_.first_index}, {"out_of_range", true}});
    }
    return json{{"triangle", t + mesh_.first_index}, {"vertices", vs}};
  }
  [[nodiscard]] json edge_json(Index a, Index b) const {
    return json{{"edge", json::array({vertex_json(a), vertex_json(b)})}};
  }
  [[nodiscard]] json segment_json(std::size_t s) const {
    const Segment& sg = in_.segments[s];
    json j{{"segment", s + in_.first_index}};
    if (sg.a < in_.points.size() && sg.b < in_.points.size()) {
      j["from"] = json{{"point", sg.a + in_.first_index}, {"x", in_.points[sg.a].x}, {"y", in_.points[sg.a].y}};
      j["to"] = json{{"point", sg.b + in_.first_index}, {"x", in_.points[sg.b].x}, {"y", in_.points[sg.b].y}};
    }
    return j;
  }
  [[nodiscard]] Index third(Index h) const { return topo_.origin(MeshTopology::prev(h)); }
  [[nodiscard]] bool is_subsegment(Index a, Index b) const { return subsegment_of_.count(edge_key(a, b)) != 0; }

  const Pslg& in_;
  const TriMesh& mesh_;
  const Options& opt_;
  unsigned basic_threads_ = 1;
  std::chrono::steady_clock::time_point start_;  // before topo_: its construction is timed
  MeshTopology topo_;
  const std::vector<Point2>& P_;
  InputDomain dom_;

  std::vector<std::int8_t> orient_;  // per triangle: sign of its area, or 2 when invalid
  Rational mesh_area2_;              // twice the signed area sum of valid triangles
  std::unordered_map<std::pair<std::uint64_t, std::uint64_t>, Index, PointKeyHash> vertex_at_;
  std::vector<Index> input_to_mesh_;  // input point -> mesh vertex at the same coordinates
  std::unique_ptr<PointGrid> grid_all_;   // every finite vertex
  std::unique_ptr<PointGrid> grid_used_;  // vertices of valid triangles

  // Conformality results used by the other checks.
  std::vector<std::vector<Index>> chain_;  // per input segment, empty when none was found
  std::unordered_map<std::uint64_t, Index> subsegment_of_;  // mesh edge -> input segment
  std::size_t chain_vertices_off_ = 0;
  std::size_t segments_without_chain_ = 0;
  std::size_t segments_outside_domain_ = 0;  // no chain, and the domain on neither side
  [[nodiscard]] bool face_in_domain(int f) const { return f >= 0 && dom_.faces[f].in_domain; }

  std::vector<Part> complex_parts_;
};

}  // namespace drlab::verify::basic
