// Triangle's file formats (https-free summary: Shewchuk's Triangle documentation of
// .node, .ele, .poly, .edge): '#' starts a comment; blank lines are ignored; numbering
// may start at 0 or 1 (taken from the first vertex, as Triangle does); attributes and
// boundary markers are kept. Coordinates are written with 17 significant digits, so every
// double round-trips exactly.
//
// Readers are strict and total: every problem found (bad token, NaN/inf coordinate,
// wrong count, truncated file, absurd header count, index out of range) is reported with
// file and line, up to a cap, and the reader throws InputError carrying all of them, so
// nothing is ever half-loaded. Readers never allocate from a header count before the
// lines are there (a header claiming 10^12 vertices costs nothing).
//
// Input limits (README, "The contract"): a file is read up to kMaxInputBytes, a line up to
// kMaxLineBytes (a file without newlines, such as /dev/zero, stops there), and a section
// holds at most kMaxSectionItems items; beyond any of them the reader reports the limit
// by name and stops, so reading is bounded in time and memory whatever the file.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

#include "engine/core/pslg.h"

namespace drlab {

inline constexpr std::uint64_t kMaxInputBytes = 1ULL << 30;  // 1 GiB per file
inline constexpr std::size_t kMaxLineBytes = 1 << 20;        // 1 MiB per line
inline constexpr std::size_t kMaxSectionItems = 1 << 24;     // 16,777,216 vertices, segments, triangles, ...

// Reads a .poly file. When its vertex section says 0 vertices, vertices come from the
// .node file beside it (same stem), as Triangle does. Throws InputError.
Pslg read_poly(const std::string& path, SourceMap* where = nullptr);
// Reads a .node file as a PSLG with no segments. Throws InputError.
Pslg read_node(const std::string& path, SourceMap* where = nullptr);
// Reads PREFIX.node and PREFIX.ele (and PREFIX.poly or PREFIX.edge for output segments
// when present). Throws InputError.
TriMesh read_mesh(const std::string& prefix);
// Lower-level pieces of read_mesh.
TriMesh read_node_ele(const std::string& node_path, const std::string& ele_path);

// Parses from a stream; `name` is used in messages.
Pslg parse_poly(std::istream& in, const std::string& name, SourceMap* where = nullptr);

void write_poly(const std::string& path, const Pslg& g, const std::string& header_comment = "");
void write_poly(std::ostream& out, const Pslg& g, const std::string& header_comment = "");
void write_node(const std::string& path, const TriMesh& m, const std::string& header_comment = "");
void write_ele(const std::string& path, const TriMesh& m, const std::string& header_comment = "");
void write_edge(const std::string& path, const TriMesh& m, const std::string& header_comment = "");
// Writes the mesh's output segments as a .poly whose vertex section is empty (refers to
// the .node beside it), as Triangle's -p output does.
void write_mesh_poly(const std::string& path, const TriMesh& m, const std::string& header_comment = "");
// Writes PREFIX.node, PREFIX.ele and PREFIX.poly.
void write_mesh(const std::string& prefix, const TriMesh& m, const std::string& header_comment = "");

// "%.17g": 17 significant digits, enough for every double to read back exactly
// (0.1 prints as 0.10000000000000001), except that -0 is written 0, as Triangle writes it:
// the same point, and an output that does not depend on the sign of a zero.
std::string format_double(double v);

// Parses a .node from a stream as a PSLG with no segments; `name` is used in messages.
// (parse_poly, for a .poly whose vertex section is empty, takes `name` as the .poly's
// path and reads the .node beside it, as read_poly does.) Throws InputError.
Pslg parse_node(std::istream& in, const std::string& name, SourceMap* where = nullptr);

}  // namespace drlab
