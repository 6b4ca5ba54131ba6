// drlab core types: the planar straight line graph (PSLG) of Assumption 2.2.1 and the
// triangle mesh that engines output. Every module (engine, generators, verify, cli)
// meets the others through these plain types and the Triangle-format files of io.h;
// nothing here computes geometry (that is engine/kernel's job).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace drlab {

using Index = std::uint32_t;
inline constexpr Index kNoIndex = static_cast<Index>(-1);

struct Point2 {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Point2&, const Point2&) = default;
};

struct Segment {
  Index a = kNoIndex;
  Index b = kNoIndex;
  int marker = 0;  // Triangle's boundary marker; 0 when the file has none
  friend bool operator==(const Segment&, const Segment&) = default;
};

// Triangle's .poly "regional attributes and area constraints" section.
struct Region {
  Point2 seed;
  double attribute = 0.0;
  double max_area = -1.0;  // negative: no constraint
  friend bool operator==(const Region&, const Region&) = default;
};

// Assumption 2.2.1: points P, segments S (indices into points). Holes are seed points
// in Triangle's sense: the connected region of the triangulation containing a seed,
// bounded by segments, is removed. Attributes and markers are carried through unchanged
// so that a read/write round trip loses nothing.
struct Pslg {
  std::vector<Point2> points;
  std::vector<int> point_markers;              // empty, or one per point
  int attributes_per_point = 0;
  std::vector<double> point_attributes;        // points.size() * attributes_per_point
  std::vector<Segment> segments;
  bool has_segment_markers = false;
  std::vector<Point2> holes;
  std::vector<Region> regions;
  int first_index = 1;                         // numbering of the file it came from (0 or 1)

  [[nodiscard]] bool has_point_markers() const { return !point_markers.empty(); }
};

// Where each item of a Pslg was read from, so that validation can name file and line.
struct SourceMap {
  std::string file;
  // The file the points were read from when it is not `file`: a .poly with an empty vertex
  // section takes them from the .node beside it (Triangle's rule). Empty: `file`.
  std::string point_file;
  std::vector<int> point_lines;    // 1-based line numbers (of point_file's lines), one per point
  std::vector<int> segment_lines;  // one per segment
  std::vector<int> hole_lines;     // one per hole
};

// A triangle mesh as Triangle writes it (.node/.ele/.poly): vertices, counter-clockwise
// triangles, and the output segments (subsegments of input segments, with markers).
struct TriMesh {
  std::vector<Point2> points;
  std::vector<int> point_markers;          // empty, or one per point
  int attributes_per_point = 0;
  std::vector<double> point_attributes;
  struct Triangle {
    Index v[3] = {kNoIndex, kNoIndex, kNoIndex};
    friend bool operator==(const Triangle&, const Triangle&) = default;
  };
  std::vector<Triangle> triangles;
  int attributes_per_triangle = 0;
  std::vector<double> triangle_attributes;
  std::vector<Segment> segments;           // output segments (Triangle's .poly / .edge)
  bool has_segment_markers = false;
  int first_index = 1;
};

}  // namespace drlab
