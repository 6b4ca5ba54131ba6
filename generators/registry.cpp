#include "generators/registry.h"

#include <set>

#include "engine/kernel/hull.h"
#include "engine/kernel/validate.h"
#include "generators/families.h"
#include "generators/geometry.h"

namespace drlab::generators {

std::vector<ParamSpec> box_params() {
  return {bool_param("box", "true",
                     "surround the figure by a rectangle so that the hull boundary is a union of segments "
                     "(Assumption 2.2.1(d))"),
          real_param("box_margin", "1", 0.75, 1000, false, false,
                     "gap between the figure's bounding box and the rectangle, in units of the figure's extent")};
}

void apply_box(Built& b, const Params& p) {
  const bool on = p.boolean("box");
  if (on) {
    const auto figure_points = b.pslg.points.size();
    kernel::add_bounding_box(b.pslg, p.real("box_margin"));
    b.properties["box_points"] = {figure_points, figure_points + 3};  // indices (0-based) of the rectangle
  }
  b.properties["box"] = on;
}

const std::vector<FamilyInfo>& families() {
  static const std::vector<FamilyInfo> all = {
      ping_pong_family(),    spiral_family(),         recursion_1_family(),   recursion_2_family(),
      fan_family(),          sliver_pair_family(),    small_angle_fan_family(), lake_family(),
      spiral_mesh_family(),  augment_demo_family(),   random_polygon_family(),  random_segments_family(),
      grid_family(),         pythagorean_fans_family(),
  };
  return all;
}

const FamilyInfo* find_family(const std::string& name) {
  for (const FamilyInfo& f : families())
    if (f.name == name) return &f;
  return nullptr;
}

std::map<std::string, std::string> parse_settings(const std::string& family, const std::vector<std::string>& sets) {
  std::map<std::string, std::string> out;
  for (const std::string& s : sets) {
    auto [key, value] = split_setting(family, s);
    if (out.count(key)) refuse(family, "parameter '" + key + "' is set twice");
    out.emplace(std::move(key), std::move(value));
  }
  return out;
}

namespace {

// Which condition of Assumption 2.2.1 a validator message (engine/kernel/validate.h) is about.
std::string constraint_of(const std::string& message) {
  auto has = [&](const char* w) { return message.find(w) != std::string::npos; };
  if (has("not finite")) return "every coordinate is a finite number";
  if (has("same coordinates")) return "the points of P are distinct";
  if (has("zero length")) return "a segment has two distinct endpoints (Assumption 2.2.1(a))";
  if (has("duplicates")) return "the segments of S are distinct";
  if (has("does not exist")) return "the endpoints of a segment are in P (Assumption 2.2.1(a))";
  if (has("lies in the interior") || has("touches"))
    return "a point of P meets a segment only at an endpoint (Assumption 2.2.1(b))";
  if (has("crosses") || has("overlap") || has("coincides")) return "two segments meet only at their endpoints (Assumption 2.2.1(c))";
  return "the PSLG conditions of Assumption 2.2.1(a)-(c)";
}

}  // namespace

Generated generate(const std::string& name, const std::map<std::string, std::string>& settings, std::uint64_t seed) {
  const FamilyInfo* info = find_family(name);
  if (!info) {
    std::string names;
    for (const FamilyInfo& f : families()) names += (names.empty() ? "" : ", ") + f.name;
    throw ParameterError("unknown generator family '" + name + "' (families: " + names + ")");
  }
  const Params params = resolve_params(info->name, info->params, settings);
  Built built = info->make(params, seed);
  // -0.0 and 0.0 are the same coordinate; write both as "0" (x + 0.0 maps -0.0 to +0.0 and
  // leaves every other value unchanged).
  for (Point2& q : built.pslg.points) q = {q.x + 0.0, q.y + 0.0};
  for (Point2& q : built.pslg.holes) q = {q.x + 0.0, q.y + 0.0};
  if (built.mesh)
    for (Point2& q : built.mesh->points) q = {q.x + 0.0, q.y + 0.0};

  SourceMap where;
  where.file = info->name;
  where.point_lines.assign(built.pslg.points.size(), 0);
  where.segment_lines.assign(built.pslg.segments.size(), 0);
  where.hole_lines.assign(built.pslg.holes.size(), 0);
  const Diagnostics d = kernel::validate_pslg(built.pslg, where);
  if (!d.empty()) {
    const std::string first = d.items().empty() ? std::string() : d.items().front().message;
    refuse(info->name, "the parameters " + params.to_text() + " give an invalid PSLG; constraint failed: " +
                           constraint_of(first) + "\n" + d.str());
  }

  Generated g;
  g.family = info->name;
  g.figure = info->figure;
  g.seed = seed;
  g.params = params.to_json();
  g.params_text.clear();
  for (const std::string& key : params.keys()) {
    std::string text = params.value(key).text;
    if (built.chosen.contains(key)) {
      g.params[key] = built.chosen[key];
      g.auto_params.push_back(key);
      const auto& v = built.chosen[key];
      if (v.is_array()) {
        text.clear();
        for (std::size_t i = 0; i < v.size(); ++i) text += (i ? "," : "") + shortest(v[i].get<double>());
      } else {
        text = shortest(v.get<double>());
      }
    }
    g.params_text += (g.params_text.empty() ? "" : " ") + key + "=" + text;
    g.param_texts.emplace_back(key, text);
  }

  nlohmann::json props = nlohmann::json::object();
  props["points"] = built.pslg.points.size();
  props["segments"] = built.pslg.segments.size();
  props["holes"] = built.pslg.holes.size();
  if (built.mesh) props["triangles"] = built.mesh->triangles.size();
  const std::vector<AngleAt> angles = vertex_angles(built.pslg);
  if (!angles.empty()) {
    AngleAt best = angles.front();
    for (const AngleAt& a : angles)
      if (a.angle < best.angle) best = a;
    props["theta_star_deg"] = degrees(best.angle);
    props["theta_star_vertex"] = best.vertex;  // 0-based index into the points
  } else {
    props["theta_star_deg"] = nullptr;
  }
  props["hull_condition"] = hull_is_union_of_segments(built.pslg);
  for (auto it = built.properties.begin(); it != built.properties.end(); ++it) props[it.key()] = it.value();
  g.properties = std::move(props);
  g.pslg = std::move(built.pslg);
  g.mesh = std::move(built.mesh);
  return g;
}

}  // namespace drlab::generators
