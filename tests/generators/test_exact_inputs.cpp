// Inputs on which the hypotheses hold exactly (issue 22, requirement 2): the pythagorean-fans
// family and the exact corpus, decided by the verifier's own classification of the input
// assumptions (verify/hypotheses/assumptions.h), the one the theorem checks' hypotheses read.
// (Suites are named generators* so that `ctest -R generators` selects them.)
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "engine/core/io.h"
#include "generators/corpus.h"
#include "generators/registry.h"
#include "verify/hypotheses/assumptions.h"

namespace drlab::generators {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const json& assumption(const json& c, const std::string& name) {
  for (const json& a : c["assumptions"])
    if (a["name"] == name) return a;
  static const json none;
  ADD_FAILURE() << "no " << name << " in the classification";
  return none;
}

bool holds(const json& c, const std::string& name) { return assumption(c, name)["holds"].get<bool>(); }

// Every part of 2.2.1 (the hull's boundary a union of segments included), 3.3.3 and 5.4.1.
void expect_exact(const Pslg& g, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_TRUE(g.holes.empty());  // Omega is the hull: no holes
  const json c = verify::classify_assumptions(g);
  for (const char* name : {"Assumption 2.2.1", "Assumption 3.3.3", "Assumption 5.4.1"})
    EXPECT_TRUE(holds(c, name)) << name << ": " << assumption(c, name).dump();
  // (d), the hull condition, by name: Omega = the hull made of segments.
  bool hull = false;
  for (const json& p : assumption(c, "Assumption 2.2.1")["parts"])
    if (p["condition"].get<std::string>().rfind("(d)", 0) == 0) hull = p["holds"].get<bool>();
  EXPECT_TRUE(hull);
}

TEST(generatorsExactInputs, DefaultsMeetAssumptions221And541ExactlyWithAnglesDownToTwoDegrees) {
  double smallest = 180, largest_min = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const Generated g = generators::generate("pythagorean-fans", {}, seed);
    expect_exact(g.pslg, "seed " + std::to_string(seed));
    const json c = verify::classify_assumptions(g.pslg);
    const double theta = c["theta_star_deg"].get<double>();
    // angle_min = 2, tight_window = 1: every cluster has a pair in [2, 3] degrees, none below 2.
    EXPECT_GE(theta, 2.0) << seed;
    EXPECT_LE(theta, 3.0) << seed;
    smallest = std::min(smallest, theta);
    largest_min = std::max(largest_min, theta);
    // Many clusters: 9 cell centers and 12 box vertices.
    EXPECT_EQ(g.properties["clusters"].get<int>(), 21);
  }
  EXPECT_LT(smallest, 2.5);
}

TEST(generatorsExactInputs, OtherParametersStayExact) {
  const std::vector<std::map<std::string, std::string>> settings = {
      {{"cols", "1"}, {"rows", "1"}, {"boundary_fans", "false"}},
      {{"cols", "6"}, {"rows", "2"}, {"levels", "8"}, {"spokes_max", "14"}},
      {{"primes", "5"}, {"angle_min", "5"}},
      {{"primes", "5,5,13,17,29,37"}, {"angle_min", "0.5"}, {"tight_window", "0.5"}},
      {{"angle_min", "10"}, {"tight_window", "0"}, {"levels", "1"}},
  };
  for (const auto& s : settings)
    for (std::uint64_t seed = 0; seed < 6; ++seed) {
      std::string what;
      for (const auto& [k, v] : s) what += k + "=" + v + " ";
      const Generated g = generators::generate("pythagorean-fans", s, seed);
      expect_exact(g.pslg, what + "seed " + std::to_string(seed));
    }
}

TEST(generatorsExactInputs, LargeAnglesAndFewSpokesMeetAssumption321) {
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const Generated g =
        generators::generate("pythagorean-fans", {{"angle_min", "45"}, {"spokes_max", "6"}, {"spokes_min", "4"}}, seed);
    expect_exact(g.pslg, "seed " + std::to_string(seed));
    const json c = verify::classify_assumptions(g.pslg);
    EXPECT_TRUE(holds(c, "Assumption 3.2.1")) << seed << ": " << assumption(c, "Assumption 3.2.1").dump();
    EXPECT_GE(c["theta_star_deg"].get<double>(), 45.0);
  }
}

TEST(generatorsExactInputs, SevenSpokesAtFortyFiveDegreesCanBreakAssumption321) {
  // The family claims 3.2.1 only for spokes_max <= 6: seven angles near 51.4 degrees have
  // prod 2 cos = 1.247^7 > 2. That the classification sees it somewhere shows the 3.2.1 test
  // above can fail.
  bool broken = false;
  for (std::uint64_t seed = 0; seed < 40 && !broken; ++seed) {
    const Generated g = generators::generate(
        "pythagorean-fans", {{"angle_min", "45"}, {"spokes_min", "7"}, {"spokes_max", "7"}, {"tight_window", "0"}}, seed);
    const json c = verify::classify_assumptions(g.pslg);
    expect_exact(g.pslg, "seed " + std::to_string(seed));
    broken = !holds(c, "Assumption 3.2.1");
  }
  EXPECT_TRUE(broken);
}

// One ulp on one coordinate of one spoke's far end: that spoke's length is no longer M 2^j,
// and Assumption 5.4.1 must fail at its apex (so the exactness the tests above see is not a
// tolerance in the test).
TEST(generatorsExactInputs, OneUlpBreaksAssumption541) {
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    Generated g = generators::generate("pythagorean-fans", {}, seed);
    // The last point is the far end of the last spoke of the last cluster (a cell center).
    Pslg p = g.pslg;
    const Segment last = p.segments.back();
    ASSERT_EQ(last.b, p.points.size() - 1);
    std::size_t degree = 0;
    for (const Segment& s : p.segments) degree += (s.a == last.a || s.b == last.a);
    ASSERT_GE(degree, 2u) << "the last cluster has one spoke; pick another seed";
    p.points.back().x = std::nextafter(p.points.back().x, HUGE_VAL);
    const json c = verify::classify_assumptions(p);
    EXPECT_TRUE(holds(c, "Assumption 2.2.1"));
    EXPECT_FALSE(holds(c, "Assumption 5.4.1")) << seed;
    const json& w = assumption(c, "Assumption 5.4.1")["parts"][1]["witness"];
    ASSERT_TRUE(w.is_object());
    EXPECT_EQ(w["vertex"].get<long>(), static_cast<long>(last.a) + p.first_index);
  }
}

TEST(generatorsExactInputs, RefusesWhatIsNotAHypotenuse) {
  EXPECT_THROW(generators::generate("pythagorean-fans", {{"primes", "7"}}), ParameterError);    // 3 mod 4
  EXPECT_THROW(generators::generate("pythagorean-fans", {{"primes", "25"}}), ParameterError);   // not prime
  EXPECT_THROW(generators::generate("pythagorean-fans", {{"primes", "5,13,17,29,37,41"}}), ParameterError);  // > 2^24
  EXPECT_THROW(generators::generate("pythagorean-fans", {{"spokes_min", "5"}, {"spokes_max", "4"}}), ParameterError);
}

TEST(generatorsExactInputs, ExactCorpusIsExactAndDeterministic) {
  const fs::path a = fs::temp_directory_path() / ("drlab-exact-corpus-a-" + std::to_string(::getpid()));
  const fs::path b = fs::temp_directory_path() / ("drlab-exact-corpus-b-" + std::to_string(::getpid()));
  fs::remove_all(a);
  fs::remove_all(b);
  const json manifest = write_corpus(a.string(), 12, 7, /*exact=*/true);
  write_corpus(b.string(), 12, 7, true);
  EXPECT_EQ(manifest["kind"], "exact");
  ASSERT_EQ(manifest["items"].size(), 12u);
  const auto slurp = [](const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  };
  for (const json& item : manifest["items"]) {
    const std::string file = item["file"];
    SCOPED_TRACE(file);
    EXPECT_EQ(item["family"], "pythagorean-fans");
    EXPECT_EQ(slurp(a / file), slurp(b / file));
    const Pslg g = read_poly((a / file).string());
    expect_exact(g, file);
    const json c = verify::classify_assumptions(g);
    if (item["index"].get<int>() % 4 == 3) EXPECT_TRUE(holds(c, "Assumption 3.2.1"));
    else EXPECT_LE(c["theta_star_deg"].get<double>(), 7.0);
  }
  fs::remove_all(a);
  fs::remove_all(b);
}

}  // namespace
}  // namespace drlab::generators
