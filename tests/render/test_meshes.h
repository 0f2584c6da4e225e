#pragma once
// Meshes the render tests and benchmark build at run time (no binary inputs
// in the repository): a UV sphere and a zig-zag folded sheet with vt in mm.

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "io/obj_file.h"

namespace cf::render::testing {

/// A closed UV sphere of `radius` at the origin, outward (CCW) faces, with
/// its exact normals as vn.
inline io::ObjMesh sphere_mesh(double radius, int rings, int segments) {
  io::ObjMesh m;
  const int nv = 2 + (rings - 1) * segments;
  m.V.resize(nv, 3);
  m.V.row(0) << 0, 0, radius;
  m.V.row(nv - 1) << 0, 0, -radius;
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double th = std::numbers::pi * i / rings, ph = 2 * std::numbers::pi * j / segments;
      m.V.row(1 + (i - 1) * segments + j) << radius * std::sin(th) * std::cos(ph),
          radius * std::sin(th) * std::sin(ph), radius * std::cos(th);
    }
  auto ring = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  m.F.resize(2 * segments * (rings - 1), 3);
  int f = 0;
  for (int j = 0; j < segments; ++j) {
    m.F.row(f++) << 0, ring(1, j), ring(1, j + 1);
    m.F.row(f++) << nv - 1, ring(rings - 1, j + 1), ring(rings - 1, j);
  }
  for (int i = 1; i < rings - 1; ++i)
    for (int j = 0; j < segments; ++j) {
      m.F.row(f++) << ring(i, j), ring(i + 1, j), ring(i + 1, j + 1);
      m.F.row(f++) << ring(i, j), ring(i + 1, j + 1), ring(i, j + 1);
    }
  m.N = m.V / radius;
  m.FN = m.F;
  return m;
}

/// A sheet bent into a circular arc about the y axis: `segments` flat strips
/// (two triangles each) spanning arc_deg of a cylinder of `radius`, centred
/// on +z, depth along y; front faces outward, vn the cylinder's normals.
inline io::ObjMesh curved_sheet_mesh(int segments, double radius, double arc_deg, double depth) {
  io::ObjMesh m;
  m.V.resize(2 * (segments + 1), 3);
  m.N.resize(2 * (segments + 1), 3);
  const double a = arc_deg * std::numbers::pi / 180;
  for (int i = 0; i <= segments; ++i) {
    const double th = -a / 2 + a * i / segments;
    for (int j = 0; j < 2; ++j) {
      m.V.row(2 * i + j) << radius * std::sin(th), depth * (j - 0.5), radius * std::cos(th);
      m.N.row(2 * i + j) << std::sin(th), 0, std::cos(th);
    }
  }
  m.F.resize(2 * segments, 3);
  for (int i = 0; i < segments; ++i) {
    m.F.row(2 * i) << 2 * i, 2 * i + 2, 2 * i + 3;
    m.F.row(2 * i + 1) << 2 * i, 2 * i + 3, 2 * i + 1;
  }
  m.FN = m.F;
  return m;
}

/// A width × depth mm sheet folded in `folds` alternating creases along x
/// (each panel tilted by angle_deg), nx by ny quads, two triangles each; vt is
/// the flat position in mm, like a fold step.
inline io::ObjMesh folded_sheet_mesh(int nx, int ny, int folds, double angle_deg, double width = 200,
                                     double depth = 140) {
  io::ObjMesh m;
  m.V.resize((nx + 1) * (ny + 1), 3);
  m.UV.resize((nx + 1) * (ny + 1), 2);
  const double a = angle_deg * std::numbers::pi / 180, panel = width / folds;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const double x = width * i / nx, y = depth * j / ny;
      // Position along a zig-zag: panels alternate up and down by angle a,
      // with a gentle curl in y so the sheet is not a ruled surface.
      const double s = x / panel;
      const double k = std::floor(s), f = s - k;
      const double tri = (static_cast<long>(k) % 2 == 0) ? f : 1 - f;
      const int row = j * (nx + 1) + i;
      m.V.row(row) << x * std::cos(a), y, panel * std::sin(a) * tri + 0.0008 * (y - depth / 2) * (y - depth / 2);
      m.UV.row(row) << x, y;
    }
  m.F.resize(2 * nx * ny, 3);
  int f = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int v00 = j * (nx + 1) + i, v10 = v00 + 1, v01 = v00 + nx + 1, v11 = v01 + 1;
      m.F.row(f++) << v00, v10, v11;
      m.F.row(f++) << v00, v11, v01;
    }
  m.FT = m.F;
  return m;
}

}  // namespace cf::render::testing
