// Parameters: parsing, defaults, ranges, and refusals whose message names the family, the key
// and the constraint that failed.
#include <gtest/gtest.h>

#include <string>

#include "generators/params.h"
#include "generators/registry.h"

namespace drlab::generators {
namespace {

// The message of the ParameterError thrown by generate(name, settings), "" if none.
std::string refusal(const std::string& name, const std::map<std::string, std::string>& settings) {
  try {
    (void)generators::generate(name, settings, 0);
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

void expect_contains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "message: " << text << "\nmissing: " << part;
}

TEST(generatorsParams, DefaultsReproduceTheSpecification) {
  for (const FamilyInfo& f : families()) {
    SCOPED_TRACE(f.name);
    EXPECT_NE(f.make, nullptr);
    EXPECT_FALSE(f.description.empty());
    EXPECT_FALSE(f.thesis_sentence.empty());
    const Params p = resolve_params(f.name, f.params, {});
    EXPECT_EQ(p.keys().size(), f.params.size());
    for (const ParamSpec& s : f.params) {
      EXPECT_FALSE(p.set_by_user(s.name));
      EXPECT_FALSE(s.range().empty());
    }
  }
  const Params p = resolve_params("ping-pong", find_family("ping-pong")->params, {{"angle", "30"}});
  EXPECT_EQ(p.real("angle"), 30.0);
  EXPECT_TRUE(p.set_by_user("angle"));
  EXPECT_EQ(p.list("lengths"), (std::vector<double>{1, 0.7}));
  EXPECT_TRUE(p.boolean("box"));
  EXPECT_EQ(p.to_text(), "angle=30 lengths=1,0.7 box=true box_margin=1");
}

TEST(generatorsParams, FamilyNamesAreUniqueAndMatchTheIssue) {
  const std::vector<std::string> expected = {"ping-pong",    "spiral",         "recursion-1",    "recursion-2",
                                             "fan",          "sliver-pair",    "small-angle-fan", "lake",
                                             "spiral-mesh",  "augment-demo",   "random-polygon", "random-segments",
                                             "grid",         "pythagorean-fans"};
  std::vector<std::string> names;
  for (const FamilyInfo& f : families()) names.push_back(f.name);
  EXPECT_EQ(names, expected);
}

TEST(generatorsParams, UnknownFamily) {
  const std::string m = refusal("pingpong", {});
  expect_contains(m, "unknown generator family 'pingpong'");
  expect_contains(m, "ping-pong");  // the list of families
}

TEST(generatorsParams, UnknownKeyNamesFamilyAndKey) {
  const std::string m = refusal("spiral", {{"K", "7"}});
  expect_contains(m, "spiral: unknown parameter 'K'");
  expect_contains(m, "k, ratio, box, box_margin");
}

TEST(generatorsParams, NotANumber) {
  expect_contains(refusal("ping-pong", {{"angle", "abc"}}), "ping-pong: angle=abc: not a finite number");
  expect_contains(refusal("ping-pong", {{"angle", "nan"}}), "not a finite number");
  expect_contains(refusal("ping-pong", {{"angle", "inf"}}), "not a finite number");
  expect_contains(refusal("ping-pong", {{"angle", "27deg"}}), "not a finite number");
  expect_contains(refusal("spiral", {{"k", "7.5"}}), "spiral: k=7.5: not an integer");
  expect_contains(refusal("ping-pong", {{"box", "maybe"}}), "ping-pong: box=maybe: not a boolean");
  expect_contains(refusal("ping-pong", {{"lengths", "1,x"}}), "item 2 ('x') is not a finite number");
}

TEST(generatorsParams, OutOfRange) {
  expect_contains(refusal("ping-pong", {{"angle", "0"}}), "ping-pong: angle=0: out of range, must be in (0, 180]");
  expect_contains(refusal("spiral", {{"k", "6"}}), "spiral: k=6: out of range, must be an integer in [7, 1000]");
  expect_contains(refusal("ping-pong", {{"lengths", "1,-2"}}), "item 2 = -2 out of range");
  expect_contains(refusal("ping-pong", {{"lengths", "1"}}), "has 1 values, expected 2 comma-separated values");
  expect_contains(refusal("spiral-mesh", {{"n", "7"}}), "spiral-mesh: n=7: must be even");
  expect_contains(refusal("ping-pong", {{"box_margin", "0.5"}}), "box_margin=0.5: out of range");
}

TEST(generatorsParams, SpiralRatioMustGiveTheSpiral) {
  // k = 7: ratio must be in [1/(2 cos(2pi/7)), cos(2pi/7)^(1/6)] = [0.8019.., 0.9243..].
  const std::string hi = refusal("spiral", {{"ratio", "0.95"}});
  expect_contains(hi, "spiral: ratio=0.95: must be <= cos(2pi/k)^(1/(k-1))");
  expect_contains(hi, "endpoint of S_{k-1} encroaches S_0");
  const std::string lo = refusal("spiral", {{"ratio", "0.7"}});
  expect_contains(lo, "spiral: ratio=0.7: must be >= 1/(2cos(2pi/k))");
  expect_contains(lo, "midpoint of each S_i encroaches S_{i+1}");
  EXPECT_EQ(refusal("spiral", {{"ratio", "0.9"}}), "");
  EXPECT_EQ(refusal("spiral", {{"k", "12"}}), "");
}

TEST(generatorsParams, FamilyConstraints) {
  expect_contains(refusal("small-angle-fan", {{"angles", "100,100,100,100,100"}}), "must sum to less than 360");
  expect_contains(refusal("small-angle-fan", {{"angles", "1,2"}}), "m=6 needs m - 1 = 5");
  expect_contains(refusal("small-angle-fan", {{"m", "20"}, {"angle_max", "30"}}),
                  "(m - 1) * angle_max + angle_min = 571 > 360");
  expect_contains(refusal("small-angle-fan", {{"angle_min", "40"}}), "angle_min=40 exceeds angle_max=30");
  expect_contains(refusal("lake", {{"vertices", "30"}}), "lake: vertices=30 leaves fewer than 8 coastline vertices");
  expect_contains(refusal("lake", {{"vertices", "100"}, {"corners", "40"}}), "lake: corners=40 needs at least 3");
  expect_contains(refusal("random-polygon", {{"vertices", "8"}, {"holes", "3"}}), "is too few for holes=3");
  expect_contains(refusal("random-segments", {{"count", "2000"}, {"length_min", "0.5"}, {"length_max", "0.6"}}),
                  "random-segments: could place only");
  // Issue 26: a crowded box is refused by the count of candidate tests, not after 200 x count
  // draws of thousands of tests each (count=20000 took 109 s to refuse).
  expect_contains(refusal("random-segments", {{"count", "20000"}}), "candidate tests; lower count");
  expect_contains(refusal("augment-demo", {{"k", "3"}, {"lengths", "1,2"}}), "k=3 needs k");
}

TEST(generatorsParams, InvalidResultIsRefusedWithTheValidatorsReason) {
  // Two segments in the same direction (10 + 1e-16 rounds to 10) of equal length: the same point twice.
  const std::string same = refusal("small-angle-fan", {{"m", "2"}, {"angles", "1e-16"}, {"lengths", "1,1"},
                                                       {"rotation", "10"}});
  expect_contains(same, "small-angle-fan: the parameters");
  expect_contains(same, "give an invalid PSLG; constraint failed: the points of P are distinct");
  expect_contains(same, "same coordinates");
  // ... of different lengths: the shorter lies on the longer.
  const std::string on = refusal("small-angle-fan", {{"m", "2"}, {"angles", "1e-16"}, {"lengths", "1,0.5"},
                                                     {"rotation", "10"}});
  expect_contains(on, "constraint failed: ");
  expect_contains(on, "Assumption 2.2.1");
}

TEST(generatorsParams, SettingsParsing) {
  const auto s = parse_settings("fan", {"n=10", "eps = 0.01", "box=off"});
  EXPECT_EQ(s.at("n"), "10");
  EXPECT_EQ(s.at("eps"), " 0.01");
  EXPECT_EQ(generators::generate("fan", s).pslg.points.size(), 1u + 11u + 1u);
  try {
    (void)parse_settings("fan", {"n=10", "n=12"});
    FAIL();
  } catch (const ParameterError& e) {
    expect_contains(e.what(), "fan: parameter 'n' is set twice");
  }
  try {
    (void)parse_settings("fan", {"n"});
    FAIL();
  } catch (const ParameterError& e) {
    expect_contains(e.what(), "fan: 'n' is not of the form key=value");
  }
}

TEST(generatorsParams, ShortestNumbers) {
  EXPECT_EQ(shortest(0.7), "0.7");
  EXPECT_EQ(shortest(1e-3), "0.001");
  EXPECT_EQ(shortest(1000), "1000");
  EXPECT_EQ(shortest(-0.0), "0");
  EXPECT_EQ(shortest(0.1 + 0.2), "0.30000000000000004");
}

}  // namespace
}  // namespace drlab::generators
