// libFuzzer target: the Triangle-format readers (engine/core/io.h) and the PSLG validator
// (engine/kernel/validate.h) on arbitrary bytes.
//
// Contract (io.h, validate.h): each reader either returns or throws InputError carrying at
// least one problem, each naming the file it is in and a line (file:line); never another
// exception, a crash, undefined behaviour or a hang. A PSLG that reads is either valid or
// validate_pslg lists its problems (file:line again); a valid PSLG written back with
// write_poly reads back equal, coordinates bit for bit (io.h: 17 significant digits; -0 is
// written 0).
//
// The input is split into in.poly / in.node / in.ele / in.edge (fuzz/fuzz_support.h), written
// to a scratch directory, and read through every path-taking reader: read_poly (which reads
// in.node when the .poly's vertex section is empty, as Triangle does), read_node and
// read_mesh (in.node + in.ele + in.poly or in.edge); the .poly text is also parsed from memory.
#include <cstring>
#include <sstream>

#include "engine/core/io.h"
#include "engine/kernel/validate.h"
#include "fuzz/fuzz_support.h"

namespace {

using namespace drlab;
using fuzz::violated;

// Bit for bit, but for the sign of a zero: the writer writes -0 as 0 (format_double, io.h),
// the same coordinate. For finite doubles, == is bit equality everywhere else.
bool same_bits(double a, double b) {
  if (a == 0 && b == 0) return true;
  return std::memcmp(&a, &b, sizeof a) == 0;
}

bool same_points(const std::vector<Point2>& a, const std::vector<Point2>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!same_bits(a[i].x, b[i].x) || !same_bits(a[i].y, b[i].y)) return false;
  }
  return true;
}

void check_validation(const Pslg& g, const SourceMap& where, const std::string& file) {
  const Diagnostics problems = kernel::validate_pslg(g, where);
  if (!problems.empty()) {
    fuzz::check_input_error(InputError(problems), {file});
    return;
  }
  // A valid PSLG round-trips through the writer.
  std::ostringstream out;
  write_poly(out, g);
  std::istringstream in(out.str());
  Pslg back;
  try {
    back = parse_poly(in, "roundtrip.poly");
  } catch (const InputError& e) {
    violated("a valid PSLG written by write_poly does not read back", e.what() + std::string("\n") + out.str());
  }
  if (!same_points(g.points, back.points) || g.segments != back.segments || !same_points(g.holes, back.holes) ||
      g.point_markers != back.point_markers || g.first_index != back.first_index) {
    violated("a valid PSLG does not round-trip through write_poly / parse_poly", out.str());
  }
}

template <class Read>
void expect_contract(const char* what, std::initializer_list<std::string_view> files, Read read) {
  try {
    read();
  } catch (const InputError& e) {
    fuzz::check_input_error(e, files);
  } catch (const std::exception& e) {
    violated(std::string(what) + " threw something other than InputError", e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fuzz::Files f = fuzz::split_files(data, size);
  const std::string poly = fuzz::put_file("in.poly", f.poly);
  const std::string node = fuzz::put_file("in.node", f.node, f.has_node);
  const std::string ele = fuzz::put_file("in.ele", f.ele, f.has_ele);
  const std::string edge = fuzz::put_file("in.edge", f.edge, f.has_edge);
  const std::string prefix = (fuzz::scratch_dir() / "in").string();

  expect_contract("parse_poly", {"mem.poly", "mem.node"}, [&] {
    std::istringstream in(f.poly);
    SourceMap where;
    const Pslg g = parse_poly(in, "mem.poly", &where);
    check_validation(g, where, "mem.poly");
  });
  expect_contract("read_poly", {poly, node}, [&] {
    SourceMap where;
    const Pslg g = read_poly(poly, &where);
    // Vertices read from in.node are named there; the rest in in.poly.
    const Diagnostics problems = kernel::validate_pslg(g, where);
    if (!problems.empty()) fuzz::check_input_error(InputError(problems), {poly, node});
  });
  if (f.has_node) {
    expect_contract("read_node", {node}, [&] {
      SourceMap where;
      const Pslg g = read_node(node, &where);
      check_validation(g, where, node);
    });
  }
  if (f.has_ele) {
    expect_contract("read_mesh", {node, ele, poly, edge}, [&] {
      const TriMesh m = read_mesh(prefix);
      for (const auto& t : m.triangles) {
        for (const Index v : t.v) {
          if (v >= m.points.size()) violated("read_mesh returned a triangle with a vertex out of range");
        }
      }
      for (const auto& s : m.segments) {
        if (s.a >= m.points.size() || s.b >= m.points.size()) violated("read_mesh returned a segment out of range");
      }
    });
  }
  return 0;
}
