// drlab lfs INPUT.poly [X,Y ...] [--points FILE] [--augmented AUG.poly] [--integrals [--gap G]]
// [--out J]: the local feature size lfs(x) (Definition 2.5.1) and the distinct input distance
// d1(x) (Definition 2.5.5) at each point, computed exactly by the verifier's own geometry
// (verify/lfs/lfs.h), each as a decimal and as the exact rational of its square, with the features
// that realise it. With --augmented AUG.poly also lfs'(x), the local feature size relative to
// the augmented PSLG (P', S') of Chapter IV (Theorems 4.1.2 / 4.2.2 compare the two): the same
// LfsIndex built on AUG.poly. With --integrals, certified intervals of the thesis's lfs
// integrals (verify/lfs/integrals.h).
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <iostream>
#include <optional>

#include "cli/commands.h"
#include "cli/common.h"
#include "engine/core/diagnostics.h"
#include "engine/core/envelope.h"
#include "engine/core/io.h"
#include "engine/core/json_input.h"
#include "verify/lfs/integrals.h"
#include "verify/lfs/integrals_edges.h"
#include "verify/lfs/lfs.h"

namespace drlab::cli {

namespace {

// Version 2: "augmented" (the --augmented file or null) and, with it, per point "lfs_prime",
// "lfs_prime_squared" and "lfs_prime_features" (features of the augmented PSLG); with --integrals, "integrals".
constexpr const char* kLfsSchema = "drlab.lfs/2";

// "x,y" or "x y" (one point); false when it is not two finite numbers.
bool parse_point(std::string text, Point2& p) {
  for (char& c : text) {
    if (c == ',' || c == '\t') c = ' ';
  }
  const char* b = text.data();
  const char* e = b + text.size();
  double v[2];
  for (double& d : v) {
    while (b < e && *b == ' ') ++b;
    const auto r = std::from_chars(b, e, d);
    if (r.ec != std::errc() || !std::isfinite(d)) return false;
    b = r.ptr;
  }
  while (b < e && *b == ' ') ++b;
  if (b != e) return false;
  p = {v[0], v[1]};
  return true;
}

// One point per line ("x y" or "x,y"); '#' starts a comment; blank lines are skipped.
std::vector<Point2> read_points(const std::string& path) {
  // Bounded as every input (engine/core/json_input.h): a FIFO refused, 1 GiB, 1 MiB lines.
  std::istringstream in(read_bounded_text(path, "points file", kMaxInputBytes));
  Diagnostics problems;
  std::vector<Point2> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    Point2 p;
    if (!parse_point(line, p)) {
      problems.add(path, n, "not a point (two finite numbers, 'x y' or 'x,y'): '" + line + "'");
      if (problems.full()) break;
      continue;
    }
    if (out.size() >= kMaxSectionItems) {
      problems.add(path, n, "more than " + std::to_string(kMaxSectionItems) + " points, the input limit");
      break;
    }
    out.push_back(p);
  }
  if (!problems.empty()) throw InputError(problems);
  return out;
}

nlohmann::json feature_json(const Pslg& g, const verify::Feature& f) {
  const long long id = static_cast<long long>(f.index) + g.first_index;
  if (!f.segment) return {{"kind", "point"}, {"id", id}, {"at", {g.points[f.index].x, g.points[f.index].y}}};
  const Segment& s = g.segments[f.index];
  return {{"kind", "segment"},
          {"id", id},
          {"vertices", {static_cast<long long>(s.a) + g.first_index, static_cast<long long>(s.b) + g.first_index}}};
}

nlohmann::json integral_json(const verify::CertifiedIntegral& r) {
  return {{"lower", r.lower},      {"upper", r.upper}, {"relative_gap", r.relative_gap()}, {"status", r.status},
          {"cells", r.cells},      {"lfs_queries", r.lfs_queries}, {"seconds", r.seconds}};
}

}  // namespace

void add_lfs_command(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand("lfs", "Exact local feature size (Definition 2.5.1) and distinct input distance d1 "
                                        "(Definition 2.5.5) at given points, as JSON");
  struct Args {
    std::string input, points_file, out, augmented, mesh;
    std::vector<std::string> points;
    bool integrals = false;
    double gap = 0.01;
    std::size_t max_cells = verify::IntegralOptions{}.max_cells;
    double time_limit = 600;
  };
  auto a = std::make_shared<Args>();
  sub->add_option("input", a->input, "Input .poly or .node file")->required()->check(CLI::ExistingFile);
  sub->add_option("point", a->points, "Query points X,Y (as many as wanted)");
  sub->add_option("--points", a->points_file, "A file of query points, one 'x y' or 'x,y' per line ('#' comments)")
      ->check(CLI::ExistingFile);
  sub->add_flag("--integrals", a->integrals,
                "Certified intervals of the integral of lfs^-2 over the domain and of lfs^-1 along each input segment "
                "(verify/lfs/integrals.h)");
  sub->add_option("--gap", a->gap, "Relative gap (upper - lower) / lower at which the integrals stop")
      ->check(real_in(1e-6, 10))
      ->capture_default_str();
  sub->add_option("--max-cells", a->max_cells, "Cell budget of the area integral (segment pieces: half of it)")
      ->transform(count_in(std::uint64_t{1} << 32, 1))
      ->capture_default_str();
  sub->add_option("--time-limit", a->time_limit, "Seconds for the integrals; at the limit the intervals stay "
                                                 "certified, only wider, with status time-budget")
      ->check(real_in(0.001, 1e6))
      ->capture_default_str();
  sub->add_option("--augmented", a->augmented,
                  "An augmented PSLG (P', S') of INPUT (Chapter IV; drlab mesh --augment writes DIR/augmented.poly): "
                  "also print lfs'(x) relative to it")
      ->check(CLI::ExistingFile);
  sub->add_option("--mesh", a->mesh,
                  "With --integrals: also the integral of 1/lfs_T along every edge of this mesh (PREFIX.node, "
                  "PREFIX.ele; lfs_T of Chapter VII, the mesh's own local feature size)");
  CLI::Option* out_option = sub->add_option("--out", a->out, "Also write the JSON to this file");
  sub->footer("Exit status: 0 printed (and written); 2 bad input, a bad point (file:line) or an unusable --out.");
  run = [a, out_option]() {
    const bool write = out_option->count() > 0;
    if (write) check_output_file(a->out);
    const Pslg g = load_pslg(a->input);
    // Validated like the input (exit 2 naming file and line): LfsIndex needs a valid PSLG.
    const std::optional<Pslg> aug = a->augmented.empty() ? std::nullopt : std::optional<Pslg>(load_pslg(a->augmented));
    std::vector<Point2> queries;
    for (const std::string& text : a->points) {
      Point2 p;
      if (!parse_point(text, p)) {
        std::cerr << "drlab lfs: point '" << text << "' is not X,Y with two finite numbers\n";
        return kExitBadInput;
      }
      queries.push_back(p);
    }
    if (!a->mesh.empty() && !a->integrals) {
      std::cerr << "drlab lfs: --mesh takes --integrals (the integral of 1/lfs_T along the mesh's edges)\n";
      return kExitBadInput;
    }
    if (queries.empty() && a->points_file.empty() && !a->integrals) {
      std::cerr << "drlab lfs: give query points (X,Y or --points FILE) or --integrals\n";
      return kExitBadInput;
    }
    std::optional<TriMesh> mesh;
    if (!a->mesh.empty()) {
      mesh = read_mesh(a->mesh);
      for (std::size_t t = 0; t < mesh->triangles.size(); ++t) {
        for (const Index v : mesh->triangles[t].v) {
          if (v >= mesh->points.size()) {
            std::cerr << a->mesh << ".ele: triangle " << static_cast<long long>(t) + mesh->first_index
                      << " has a corner outside the " << mesh->points.size() << " vertices of " << a->mesh
                      << ".node\n";
            return kExitBadInput;
          }
        }
      }
    }
    if (!a->points_file.empty()) {
      const std::vector<Point2> more = read_points(a->points_file);
      queries.insert(queries.end(), more.begin(), more.end());
    }
    const verify::LfsIndex index(g);
    std::optional<verify::LfsIndex> index_prime;
    if (aug) index_prime.emplace(*aug);
    nlohmann::json rows = nlohmann::json::array();
    for (const Point2& x : queries) {
      const verify::LfsValue v = index.query(x);
      nlohmann::json row = {{"x", x.x}, {"y", x.y}};
      if (v.has_lfs) {
        row["lfs"] = verify::sqrt_approx(v.lfs2);
        row["lfs_squared"] = verify::exact::str(v.lfs2);
        row["lfs_features"] = {feature_json(g, v.lfs_pair[0]), feature_json(g, v.lfs_pair[1])};
      } else {
        row["lfs"] = nullptr;  // no two disjoint features: a single input point
      }
      if (v.has_d1) {
        row["d1"] = verify::sqrt_approx(v.d1_2);
        row["d1_squared"] = verify::exact::str(v.d1_2);
        row["d1_feature"] = feature_json(g, v.d1_feature);
      } else {
        row["d1"] = nullptr;
      }
      if (index_prime) {
        const verify::LfsValue w = index_prime->query(x);
        if (w.has_lfs) {
          row["lfs_prime"] = verify::sqrt_approx(w.lfs2);
          row["lfs_prime_squared"] = verify::exact::str(w.lfs2);
          row["lfs_prime_features"] = {feature_json(*aug, w.lfs_pair[0]), feature_json(*aug, w.lfs_pair[1])};
        } else {
          row["lfs_prime"] = nullptr;
        }
      }
      row["features_visited"] = v.features_visited;
      rows.push_back(std::move(row));
    }
    nlohmann::json j = envelope(kLfsSchema);
    j["input"] = a->input;
    j["augmented"] = aug ? nlohmann::json(a->augmented) : nlohmann::json(nullptr);
    j["definition"] = "lfs(x): radius of the smallest closed disc about x meeting two disjoint features (input points, "
                      "closed input segments), Definition 2.5.1; d1(x): distance to the nearest feature not containing x, "
                      "Definition 2.5.5; lfs_prime(x): lfs relative to the augmented PSLG (--augmented, Chapter IV). *_squared are "
                      "exact rationals; lfs, d1 and lfs_prime are their square roots in double.";
    j["features"] = index.feature_count();
    j["points"] = rows;
    if (a->integrals) {
      verify::IntegralOptions io;
      io.gap = a->gap;
      io.max_cells = a->max_cells;
      io.max_pieces = std::max<std::size_t>(1, a->max_cells / 2);
      io.deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                            std::chrono::duration<double>(a->time_limit));
      const auto t_start = std::chrono::steady_clock::now();
      const auto left_s = [&] {
        return a->time_limit - std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
      };
      const verify::CertifiedIntegral area = verify::integrate_area_lfs_inverse_squared(g, index, io);
      // The segment integrals keep the same deadline (issue 26: a 400-spoke fan ran 70 s under
      // --time-limit 2): at it they stop, the segments not begun are counted as not reached,
      // and the status says time-budget -- every interval is still certified, only wider.
      const verify::SegmentIntegrals segs = verify::integrate_segments_lfs_inverse(g, index, io);
      nlohmann::json per = nlohmann::json::array();
      for (std::size_t i = 0; i < segs.per_segment.size(); ++i) {
        nlohmann::json row = integral_json(segs.per_segment[i]);
        row["segment"] = static_cast<long long>(i) + g.first_index;
        per.push_back(std::move(row));
      }
      const std::string not_done = "the time limit of " + format_double(a->time_limit) + " s was reached";
      j["integrals"] = {
          {"definition",
           "Certified intervals: lower <= integral <= upper, rigorously (lfs is 1-Lipschitz; adaptive subdivision until "
           "(upper - lower) <= gap * lower or a budget; status says which). area: integral over the domain (Triangle's "
           "-p semantics: holes and the exterior excluded exactly) of lfs^-2, the measure of Corollary 2.5.7 (1) and "
           "Corollary 5.6.1 (8). segments: integral of lfs^-1 along each input segment, Corollary 5.6.1 (7); "
           "not_reached counts the segments the time limit came before (each [0, null], status time-budget)."},
          {"gap", a->gap},
          {"area", integral_json(area)},
          {"segments", {{"total", integral_json(segs.total)}, {"not_reached", segs.not_reached}, {"per_segment", per}}}};
      if (mesh) {
        const std::optional<nlohmann::json> edges = json_within(left_s(), [&] {
          const verify::EdgeLfsTIntegrals e = verify::integrate_edges_lfs_t_inverse(*mesh, io);
          nlohmann::json block = integral_json(e.total);
          block["edges"] = e.edges;
          block["edges_unfinished"] = e.edges_unfinished;
          if (e.widest_p != kNoIndex) {
            block["widest_edge"] = {{"p", static_cast<long long>(e.widest_p) + mesh->first_index},
                                    {"q", static_cast<long long>(e.widest_q) + mesh->first_index},
                                    {"lower", e.widest_lower},
                                    {"upper", e.widest_upper}};
          }
          return block;
        });
        nlohmann::json block = edges ? *edges : nlohmann::json{{"not_computed", not_done}};
        block["definition"] =
            "integral of 1/lfs_T ds along every edge of the mesh, summed (each edge once); lfs_T(z) is the radius of "
            "the smallest closed disc about z meeting two disjoint features of the mesh itself (its vertices and "
            "closed edges), Chapter VII eq. (10); each edge integrated to the gap (verify/lfs/integrals_edges.h)";
        block["mesh"] = a->mesh;
        j["integrals"]["mesh_edges"] = std::move(block);
      }
    }
    std::cout << j.dump(2) << '\n';
    if (write) write_json(a->out, j);
    return kExitOk;
  };
}

}  // namespace drlab::cli
