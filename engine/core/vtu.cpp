#include "engine/core/vtu.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace drlab {

namespace {

double angle_at(const Point2& o, const Point2& p, const Point2& q) {
  const double ux = p.x - o.x, uy = p.y - o.y, vx = q.x - o.x, vy = q.y - o.y;
  return std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180 / M_PI;
}

void put(std::ostream& os, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  os << buf;
}

}  // namespace

void write_vtu(std::ostream& os, const TriMesh& mesh, const std::vector<std::string>& kinds) {
  os << "<?xml version=\"1.0\"?>\n<!-- drlab mesh: vertex_kind codes";
  for (std::size_t k = 0; k < std::size(kVtuKindCodes); ++k) os << ' ' << k << '=' << kVtuKindCodes[k];
  os << "; -1 unknown -->\n"
     << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
     << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << mesh.points.size() << "\" NumberOfCells=\""
     << mesh.triangles.size() << "\">\n";
  os << "<PointData Scalars=\"vertex_kind\">\n<DataArray type=\"Int32\" Name=\"vertex_kind\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    int code = -1;
    if (i < kinds.size()) {
      const auto it = std::find(std::begin(kVtuKindCodes), std::end(kVtuKindCodes), kinds[i]);
      if (it != std::end(kVtuKindCodes)) code = static_cast<int>(it - std::begin(kVtuKindCodes));
    }
    os << code << '\n';
  }
  os << "</DataArray>\n</PointData>\n";
  os << "<CellData Scalars=\"min_angle_deg\">\n<DataArray type=\"Float64\" Name=\"min_angle_deg\" format=\"ascii\">\n";
  for (const TriMesh::Triangle& t : mesh.triangles) {
    const Point2 &a = mesh.points[t.v[0]], &b = mesh.points[t.v[1]], &c = mesh.points[t.v[2]];
    put(os, std::min({angle_at(a, b, c), angle_at(b, c, a), angle_at(c, a, b)}));
    os << '\n';
  }
  os << "</DataArray>\n</CellData>\n";
  os << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Point2& p : mesh.points) {
    put(os, p.x);
    os << ' ';
    put(os, p.y);
    os << " 0\n";
  }
  os << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const TriMesh::Triangle& t : mesh.triangles) os << t.v[0] << ' ' << t.v[1] << ' ' << t.v[2] << '\n';
  os << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) os << 3 * (i + 1) << '\n';
  os << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) os << "5\n";  // VTK_TRIANGLE
  os << "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

}  // namespace drlab
