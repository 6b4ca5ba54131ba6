// libFuzzer target: the exact verifier (verify/verify.h) on corrupted meshes.
//
// The input is a PSLG and a mesh of it (fuzz/fuzz_support.h: the .poly, then `#@node`,
// `#@ele` and `#@edge` sections, read as input.poly and mesh.node / mesh.ele / mesh.edge);
// the seed corpus holds engines' meshes of generated inputs (fuzz/make_seeds.cpp), so the
// mutations are corruptions of valid meshes: moved, merged or duplicated vertices, triangles
// with reordered, repeated or foreign vertices, missing or extra output segments.
//
// Contract (verify.h: "never throws on a bad mesh (every defect is a failed check)"; README:
// `drlab verify` exits 0 or 1 with a report, or 2 on unreadable files): a mesh that reads is
// verified in both modes and the report, pass or fail, serialises to JSON; a mesh that does
// not read is an InputError with file:line problems. An input the verifier does not judge
// (an empty domain; verify.h) is refused with std::invalid_argument saying so, whatever the
// mesh (drlab verify exits 2). Never another exception, a crash, undefined behaviour or a hang.
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "engine/core/io.h"
#include "engine/kernel/validate.h"
#include "fuzz/fuzz_support.h"
#include "verify/verify.h"

namespace {

using namespace drlab;
using fuzz::violated;

void verify_in(const Pslg& input, const TriMesh& mesh, const verify::Options& o, const char* mode) {
  try {
    const verify::Report report = verify::verify_mesh(input, mesh, o);
    const verify::Json json = report.to_json();
    (void)json.dump(1);  // what `drlab verify --out` writes: throws on a value JSON cannot hold
    if (report.checks.empty()) violated(std::string("a report without checks, ") + mode);
    if (report.passed() != json.at("passed").get<bool>()) {
      violated(std::string("the report's JSON does not say what passed() says, ") + mode);
    }
  } catch (const std::invalid_argument& e) {
    if (std::string_view(e.what()).starts_with("the input's domain is empty")) return;
    violated(std::string("verify_mesh threw on a mesh that reads, ") + mode, e.what());
  } catch (const std::exception& e) {
    violated(std::string("verify_mesh threw on a mesh that reads, ") + mode, e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fuzz::Files f = fuzz::split_files(data, size);
  Pslg input;
  try {
    std::istringstream in(f.poly);
    SourceMap where;
    input = parse_poly(in, "input.poly", &where);
    // `drlab verify` refuses an invalid input (exit 2) before it looks at the mesh.
    if (!kernel::validate_pslg(input, where).empty()) return 0;
  } catch (const InputError&) {
    return 0;
  }
  const std::string node = fuzz::put_file("mesh.node", f.node, f.has_node);
  const std::string ele = fuzz::put_file("mesh.ele", f.ele, f.has_ele);
  const std::string edge = fuzz::put_file("mesh.edge", f.edge, f.has_edge);
  fuzz::put_file("mesh.poly", "", false);
  TriMesh mesh;
  try {
    mesh = read_mesh((fuzz::scratch_dir() / "mesh").string());
  } catch (const InputError& e) {
    fuzz::check_input_error(e, {node, ele, edge});
    return 0;
  } catch (const std::exception& e) {
    violated("read_mesh threw something other than InputError", e.what());
  }
  verify::Options conforming;
  conforming.min_angle_deg = 20.7;
  conforming.max_angle_deg = 137.06;
  verify_in(input, mesh, conforming, "conforming");
  verify::Options constrained;
  constrained.constrained = true;
  verify_in(input, mesh, constrained, "constrained");
  return 0;
}
