// A particle's cell in the radical (power) Voronoi tessellation, bounded by walls, as
// large_dens's local density needs it (guide 2.7, eq. 18: rho = particle volume / cell
// volume). The cell is a convex polyhedron, here a list of planar faces, cut by one
// half-space after another:
// - a neighbour j at d = x_j - x_i (radii r_i, r_j) keeps the points p (relative to x_i)
//   with p.d <= (|d|^2 + r_i^2 - r_j^2) / 2, the radical plane of the two spheres;
// - a wall (an object of guide 4.3) keeps its side of a plane: a plane object's own plane,
//   or for a cylinder or a sphere the plane tangent to it at the point nearest x_i. This is
//   the geometry of voro++'s walls, which dp3D 3.6 tessellates with (measured: the cells of
//   a packing in a cylinder between two pistons, docs/contact_laws.md).
#ifndef DP3D_LAW_RADICAL_CELL_H
#define DP3D_LAW_RADICAL_CELL_H

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace dp3d {

using Point3 = std::array<double, 3>;

class RadicalCell {
 public:
  // the box lo..hi, in coordinates relative to the particle (lo < 0 < hi)
  void reset(const double *lo, const double *hi)
  {
    faces.clear();
    auto v = [&](int a, int b, int c) { return Point3{a ? hi[0] : lo[0], b ? hi[1] : lo[1],
                                                      c ? hi[2] : lo[2]}; };
    // each face counter-clockwise seen from outside
    faces.push_back({v(0, 0, 0), v(0, 1, 0), v(1, 1, 0), v(1, 0, 0)});    // -z
    faces.push_back({v(0, 0, 1), v(1, 0, 1), v(1, 1, 1), v(0, 1, 1)});    // +z
    faces.push_back({v(0, 0, 0), v(1, 0, 0), v(1, 0, 1), v(0, 0, 1)});    // -y
    faces.push_back({v(0, 1, 0), v(0, 1, 1), v(1, 1, 1), v(1, 1, 0)});    // +y
    faces.push_back({v(0, 0, 0), v(0, 0, 1), v(0, 1, 1), v(0, 1, 0)});    // -x
    faces.push_back({v(1, 0, 0), v(1, 1, 0), v(1, 1, 1), v(1, 0, 1)});    // +x
  }

  // keep the points p with n.p <= c (n need not be a unit vector)
  void cut(const double *n, double c)
  {
    const double size = std::sqrt(max_vertex_sq());
    const double tol = 1e-12 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) * size;
    std::vector<std::vector<Point3>> kept;
    std::vector<Point3> cap;
    bool changed = false;
    for (const auto &f : faces) {
      const std::size_t m = f.size();
      std::vector<double> s(m);
      double smax = -HUGE_VAL, smin = HUGE_VAL;
      for (std::size_t k = 0; k < m; k++) {
        s[k] = n[0] * f[k][0] + n[1] * f[k][1] + n[2] * f[k][2] - c;
        smax = std::max(smax, s[k]);
        smin = std::min(smin, s[k]);
      }
      if (smax <= tol) {    // no vertex beyond the plane: kept whole
        kept.push_back(f);
        for (std::size_t k = 0; k < m; k++)
          if (s[k] >= -tol) cap.push_back(f[k]);    // a vertex on the plane
        continue;
      }
      changed = true;
      if (smin >= -tol) {    // no vertex inside: cut away, its vertices on the plane kept
        for (std::size_t k = 0; k < m; k++)
          if (s[k] <= tol) cap.push_back(f[k]);
        continue;
      }
      std::vector<Point3> g;    // Sutherland-Hodgman: the part inside
      for (std::size_t k = 0; k < m; k++) {
        const Point3 &p = f[k], &q = f[(k + 1) % m];
        const double sp = s[k], sq = s[(k + 1) % m];
        if (sp <= tol) g.push_back(p);
        if (std::fabs(sp) <= tol) cap.push_back(p);
        if ((sp < -tol && sq > tol) || (sp > tol && sq < -tol)) {
          const double t = sp / (sp - sq);
          const Point3 x{p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]),
                         p[2] + t * (q[2] - p[2])};
          g.push_back(x);
          cap.push_back(x);
        }
      }
      if (g.size() >= 3) kept.push_back(g);
    }
    if (!changed) return;
    faces.swap(kept);
    std::vector<Point3> face = ordered_cap(cap, n, 1e-9 * size);
    if (face.size() >= 3) faces.push_back(face);
  }

  // the polyhedron's volume: a fan of tetrahedra from the origin over each face
  double volume() const
  {
    double v = 0.0;
    for (const auto &f : faces)
      for (std::size_t k = 1; k + 1 < f.size(); k++) {
        const Point3 &a = f[0], &b = f[k], &c = f[k + 1];
        v += a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) +
            a[2] * (b[0] * c[1] - b[1] * c[0]);
      }
    return v / 6.0;
  }

  // the largest squared distance of a vertex from the particle's centre
  double max_vertex_sq() const
  {
    double r2 = 0.0;
    for (const auto &f : faces)
      for (const auto &p : f) r2 = std::max(r2, p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    return r2;
  }

  bool empty() const { return faces.size() < 4; }

 private:
  std::vector<std::vector<Point3>> faces;

  // the new face on the cutting plane: its points ordered counter-clockwise about the
  // outward normal n
  static std::vector<Point3> ordered_cap(const std::vector<Point3> &pts, const double *n,
                                         double merge)
  {
    Point3 centre{0.0, 0.0, 0.0};
    for (const auto &p : pts)
      for (int k = 0; k < 3; k++) centre[k] += p[k] / (double) pts.size();
    // two axes u, w of the plane, u x w along n
    double u[3] = {0.0, 0.0, 0.0};
    const int a = std::fabs(n[0]) < std::fabs(n[1]) ?
        (std::fabs(n[0]) < std::fabs(n[2]) ? 0 : 2) : (std::fabs(n[1]) < std::fabs(n[2]) ? 1 : 2);
    u[a] = 1.0;    // the axis least along n, made orthogonal to n
    const double nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    const double un = n[a] / nn;
    for (int k = 0; k < 3; k++) u[k] -= un * n[k];
    const double w[3] = {n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2],
                         n[0] * u[1] - n[1] * u[0]};
    std::vector<std::pair<double, Point3>> by_angle;
    by_angle.reserve(pts.size());
    for (const auto &p : pts) {
      const double d[3] = {p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]};
      by_angle.emplace_back(std::atan2(d[0] * w[0] + d[1] * w[1] + d[2] * w[2],
                                       d[0] * u[0] + d[1] * u[1] + d[2] * u[2]), p);
    }
    std::sort(by_angle.begin(), by_angle.end(),
              [](const auto &l, const auto &r) { return l.first < r.first; });
    std::vector<Point3> out;    // each point once (a cut edge gives it from both its faces)
    for (const auto &e : by_angle) {
      const Point3 &p = e.second;
      bool seen = false;
      for (const auto &b : out)
        if (std::fabs(p[0] - b[0]) + std::fabs(p[1] - b[1]) + std::fabs(p[2] - b[2]) <= merge)
          seen = true;
      if (!seen) out.push_back(p);
    }
    return out;
  }
};

// A wall's half-space for the cell of a particle at x (absolute coordinates), written as
// n.p <= c for p relative to x. Shapes: a plane (normal away from the particles, the plane
// at normal.P = size), a cylinder (axis point, unit axis, radius, particles inside or
// outside), a sphere (centre, radius, particles outside). Returns false where no plane is
// defined (a particle on a cylinder's axis or at a sphere's centre).
struct CellWall {
  enum Shape { PLANE = 0, SPHERE = 1, CYLINDER = 2 };
  int shape = PLANE;
  double vec[3] = {0.0, 0.0, 1.0};      // plane: unit normal; cylinder: unit axis
  double point[3] = {0.0, 0.0, 0.0};    // sphere: centre; cylinder: a point of the axis
  double size = 0.0;                    // plane: offset; sphere, cylinder: radius
  bool inside = true;                   // cylinder: the particles are inside it

  bool halfspace(const double *x, double *n, double &c) const
  {
    if (shape == PLANE) {
      for (int k = 0; k < 3; k++) n[k] = vec[k];
      c = size - (vec[0] * x[0] + vec[1] * x[1] + vec[2] * x[2]);
      return true;
    }
    double d[3] = {x[0] - point[0], x[1] - point[1], x[2] - point[2]};
    if (shape == CYLINDER) {
      const double along = d[0] * vec[0] + d[1] * vec[1] + d[2] * vec[2];
      for (int k = 0; k < 3; k++) d[k] -= along * vec[k];
    }
    const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (r <= 1e-12 * size) return false;
    const double s = (shape == CYLINDER && inside) ? 1.0 : -1.0;
    for (int k = 0; k < 3; k++) n[k] = s * d[k] / r;
    c = s * (size - r);    // inside: the tangent plane at size - r beyond x; outside: behind
    return true;
  }
};

}    // namespace dp3d

#endif
