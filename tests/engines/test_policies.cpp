// The policies on hand-built states, where the configuration is exactly the one a rule is
// about: §6.1's skip test on the imaginary input (where it differs from §5.1's on the input),
// the state's bookkeeping of imaginary input segments, and the encroachment decisions.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/policies/encroachment.h"
#include "engine/policies/quality_adaptive.h"
#include "engine/state/refine_state.h"

namespace {

using drlab::Index;
using drlab::Point2;
using drlab::state::RefineState;
using drlab::state::VertexKind;

// Two input segments s0 = (x, y0) and s1 = (x, y1) at 30° about x = vertex 0.
struct TwoSegments {
  std::vector<Point2> points;
  RefineState st;
  TwoSegments() {
    const double t = 30.0 * M_PI / 180.0;
    points = {{0, 0}, {1, 0}, {std::cos(t), std::sin(t)}};
    st.vertices.assign(3, {});
    st.input_segments = {{0, 1, 0, 0}, {0, 2, 0, 1}};
    st.start_from_input_segments();
  }
  // Splits current segment s at point p of kind k (an off-center split keeps the pieces in
  // the imaginary input); returns the new vertex.
  Index split(std::uint32_t s, Point2 p, VertexKind k) {
    const Index v = static_cast<Index>(points.size());
    points.push_back(p);
    const auto& sub = st.subsegments[s];
    st.set_vertex(v, k, sub.input_segment, sub.imaginary_segment);
    st.split_subsegment(s, v, 1, k == VertexKind::SegmentOffCenter && sub.imaginary, drlab::kernel::SegmentParam(0.5));
    return v;
  }
  drlab::policies::AdaptiveQuality quality() const {
    return {drlab::kernel::AngleBound(drlab::kernel::radians(26.45)), {}, &points};
  }
};

TEST(ImaginaryInput, OffCenterSplitsTheImaginarySegmentAndAMidpointFinishesIt) {
  TwoSegments f;
  ASSERT_EQ(f.st.imaginary_segment_count(), 2u);
  const Index o = f.split(0, {0.5, 0}, VertexKind::SegmentOffCenter);
  ASSERT_EQ(f.st.imaginary_segment_count(), 4u);  // (x, o) and (o, y0) added
  // Copies: the next split appends to subsegments, which may move them (ASan found the
  // references dangling).
  const auto left = f.st.subsegments[2];
  const auto right = f.st.subsegments[3];
  EXPECT_TRUE(left.imaginary);
  EXPECT_EQ(f.st.imaginary_segment(left.imaginary_segment).b, o);
  EXPECT_EQ(f.st.imaginary_segment(right.imaginary_segment).a, o);
  // A midpoint split of (o, y0): its halves lie on the finished imaginary segment (o, y0),
  // which is not split further.
  const Index m = f.split(3, {0.75, 0}, VertexKind::Midpoint);
  EXPECT_EQ(f.st.imaginary_segment_count(), 4u);
  EXPECT_EQ(f.st.vertices[m].imaginary_segment, right.imaginary_segment);
  EXPECT_FALSE(f.st.subsegments[4].imaginary);
  EXPECT_EQ(f.st.subsegments[4].imaginary_segment, right.imaginary_segment);
}

// Midpoint a on (o, y0) — a piece of s0 beyond the off-center point o — and midpoint b on
// s1. §5.1's test on the input would skip the small angle opposite ab (a, b are midpoints on
// input segments adjoining at x, 30° <= 60°); §6.1's test on the imaginary input does not:
// (o, y0) and (x, y1) share no imaginary input point.
TEST(ImaginaryInput, MidpointsOnImaginarySegmentsThatDoNotAdjoinAreNotSkipped) {
  TwoSegments f;
  f.split(0, {0.5, 0}, VertexKind::SegmentOffCenter);
  const Index a = f.split(3, {0.75, 0}, VertexKind::Midpoint);
  const Index b = f.split(1, {0.5 * f.points[2].x, 0.5 * f.points[2].y}, VertexKind::Midpoint);
  ASSERT_EQ(f.st.vertices[a].input_segment, 0);
  ASSERT_EQ(f.st.vertices[b].input_segment, 1);
  ASSERT_NE(f.st.shared_input_endpoint(0, 1), drlab::kNoIndex);  // adjoining input segments
  EXPECT_FALSE(f.quality().skipped(f.st, a, b));
  // On the other side of o: a midpoint on (x, o) and b share x, 30° <= 60°: skipped.
  const Index c = f.split(2, {0.25, 0}, VertexKind::Midpoint);
  EXPECT_TRUE(f.quality().skipped(f.st, c, b));
  EXPECT_TRUE(f.quality().skipped(f.st, b, c));
  // Off-center points are not midpoints "even if it happens to be the midpoint".
  EXPECT_FALSE(f.quality().skipped(f.st, 3, b));
}

// Without off-center splits the imaginary input is the input: §6.1's test is §5.1's.
TEST(ImaginaryInput, WithoutOffCentersTheTestIsSectionFiveOnes) {
  TwoSegments f;
  const Index a = f.split(0, {0.5, 0}, VertexKind::Midpoint);
  const Index b = f.split(1, {0.5 * f.points[2].x, 0.5 * f.points[2].y}, VertexKind::Midpoint);
  EXPECT_EQ(f.st.imaginary_segment_count(), 2u);
  EXPECT_TRUE(f.quality().skipped(f.st, a, b));
}

}  // namespace
