#include "verify/report/reproducer.h"

#include <stdexcept>

#include "verify/events/event_checks.h"
#include "verify/exact.h"
#include "verify/lfs/lfs.h"

namespace drlab::verify {

namespace {

using nlohmann::json;

Point2 point_of(const json& j, const char* what) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number()) {
    throw std::invalid_argument(std::string("reproducer: '") + what + "' is not a point [x, y]");
  }
  return {j[0].get<double>(), j[1].get<double>()};
}

// Lemma 3.3.6's two inequalities from the points alone: r_q <= r_p (the subsegments' lengths)
// and |p - q| >= 2 r_q sin(theta/2) (lemma_3_3_6_separation_holds), exactly. A rounding
// allowance is the check's policy about a run's rounded midpoints, not part of the lemma: the
// re-check reports the exact verdict.
Recheck recheck_lemma_3_3_6(const json& j, const json& v) {
  const Point2 p = point_of(v.at("p"), "p"), q = point_of(v.at("q"), "q");
  const Point2 a = point_of(v.at("p_subsegment").at(0), "p_subsegment[0]");
  const Point2 b = point_of(v.at("p_subsegment").at(1), "p_subsegment[1]");
  const Point2 c = point_of(v.at("q_subsegment").at(0), "q_subsegment[0]");
  const Point2 d = point_of(v.at("q_subsegment").at(1), "q_subsegment[1]");
  const Point2 x = point_of(v.at("x"), "x"), y = point_of(v.at("y"), "y"), z = point_of(v.at("z"), "z");
  Rational lp2, lq2;
  exact::squared_distance(a, b, lp2);
  exact::squared_distance(c, d, lq2);
  const bool order = lq2 <= lp2;
  const bool separation = lemma_3_3_6_separation_holds(p, q, lq2 / 4, x, y, z);
  Recheck r;
  r.violated = !order || !separation;
  r.report = json{{"check", j.value("check", "")},
                  {"step", v.value("step", 0)},
                  {"r_p_squared", exact::str(lp2 / 4)},
                  {"r_q_squared", exact::str(lq2 / 4)},
                  {"radius_order_holds", order},
                  {"separation_holds", separation},
                  {"violated", r.violated}};
  return r;
}

// F |a - b| < G |c - d| (<= unless strict), exactly for the stated doubles F, G >= 0:
// F^2 |a - b|^2 against G^2 |c - d|^2 in rationals.
Recheck recheck_lengths(const json& j, const json& v) {
  const json& l = v.at("lhs");
  const json& rr = v.at("rhs");
  const Point2 a = point_of(l.at("a"), "lhs.a"), b = point_of(l.at("b"), "lhs.b");
  const Point2 c = point_of(rr.at("a"), "rhs.a"), d = point_of(rr.at("b"), "rhs.b");
  const double f = l.at("factor").get<double>(), g = rr.at("factor").get<double>();
  if (!(f >= 0) || !(g >= 0)) throw std::invalid_argument("reproducer: a negative or NaN factor");
  Rational l2, r2;
  exact::squared_distance(a, b, l2);
  exact::squared_distance(c, d, r2);
  l2 *= Rational(f) * Rational(f);
  r2 *= Rational(g) * Rational(g);
  const bool strict = v.at("strict").get<bool>();
  Recheck r;
  r.violated = strict ? l2 >= r2 : l2 > r2;
  r.report = json{{"check", j.value("check", "")},
                  {"step", v.value("step", 0)},
                  {"lhs", sqrt_approx(l2)},
                  {"rhs", sqrt_approx(r2)},
                  {"lhs_squared", exact::str(l2)},
                  {"rhs_squared", exact::str(r2)},
                  {"strict", strict},
                  {"violated", r.violated}};
  return r;
}

}  // namespace

json make_reproducer(const CheckResult& c, const Pslg& input, const Options& options) {
  if (!c.details.contains("violation")) return nullptr;
  json points = json::array(), segments = json::array();
  for (const Point2& p : input.points) points.push_back({p.x, p.y});
  for (const Segment& s : input.segments) segments.push_back({s.a, s.b});
  const json v = json::parse(c.details.at("violation").dump());
  json opts{{"engine", options.engine.empty() ? json(nullptr) : json(options.engine)},
            {"kappa_deg", options.kappa_deg ? json(*options.kappa_deg) : json(nullptr)},
            {"kappa_hat_deg", options.kappa_hat_deg ? json(*options.kappa_hat_deg) : json(nullptr)},
            {"disc", options.disc == Disc::Closed ? "closed" : "open"}};
  return json{{"schema", kReproducerSchema},
              {"what", "a per-event inequality of the thesis violated by a run whose hypotheses held: lfs(p) > C "
                       "rhs, rhs = |a - b| (halved when half); input points and segments 0-based"},
              {"check", c.name},
              {"theorem", c.details.value("theorem", "")},
              {"options", opts},
              {"violation", v},
              {"input", {{"points", points}, {"segments", segments}}},
              {"recheck", "drlab verify --reproducer THIS_FILE"}};
}

Recheck recheck_reproducer(const json& j) {
  if (!j.is_object() || j.value("schema", "") != kReproducerSchema) {
    throw std::invalid_argument(std::string("not a reproducer (schema ") + kReproducerSchema + " expected)");
  }
  const json& v = j.at("violation");
  const json& in = j.at("input");
  Pslg g;
  g.first_index = 0;
  for (const json& p : in.at("points")) g.points.push_back(point_of(p, "input point"));
  for (const json& s : in.at("segments")) {
    if (!s.is_array() || s.size() != 2 || !s[0].is_number_unsigned() || !s[1].is_number_unsigned() ||
        s[0].get<std::size_t>() >= g.points.size() || s[1].get<std::size_t>() >= g.points.size()) {
      throw std::invalid_argument("reproducer: an input segment is not a pair of point indices");
    }
    g.segments.push_back({s[0].get<Index>(), s[1].get<Index>(), 0});
  }
  if (v.value("form", "lfs") == "lemma-3.3.6") return recheck_lemma_3_3_6(j, v);
  if (v.value("form", "lfs") == "lengths") return recheck_lengths(j, v);
  const Point2 p = point_of(v.at("p"), "p");
  const Point2 a = point_of(v.at("rhs").at("a"), "rhs.a");
  const Point2 b = point_of(v.at("rhs").at("b"), "rhs.b");
  const bool half = v.at("rhs").at("half").get<bool>();
  const double c = v.at("constant").get<double>();
  const LfsIndex lfs(g);
  const LfsValue value = lfs.query(p);
  Rational rhs2;
  exact::squared_distance(a, b, rhs2);
  if (half) rhs2 /= 4;
  const Rational bound2 = Rational(c) * Rational(c) * rhs2;
  Recheck r;
  r.violated = value.has_lfs && value.lfs2 > bound2;
  r.report = json{{"check", j.value("check", "")},
                  {"step", v.value("step", 0)},
                  {"lfs", value.has_lfs ? json(sqrt_approx(value.lfs2)) : json(nullptr)},
                  {"lfs_squared", value.has_lfs ? json(exact::str(value.lfs2)) : json(nullptr)},
                  {"rhs", sqrt_approx(rhs2)},
                  {"rhs_squared", exact::str(rhs2)},
                  {"constant", c},
                  {"ratio", value.has_lfs && rhs2 > 0 ? json(sqrt_approx(value.lfs2 / rhs2)) : json(nullptr)},
                  {"violated", r.violated}};
  return r;
}

}  // namespace drlab::verify
