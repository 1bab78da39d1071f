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
#include <cstddef>
#include <initializer_list>
#include <utility>
#include <vector>

namespace dp3d {

using Point3 = std::array<double, 3>;

class RadicalCell {
 public:
  // the box lo..hi, in coordinates relative to the particle (lo < 0 < hi)
  void reset(const double *lo, const double *hi)
  {
    verts.clear();
    face_start.assign(1, 0);
    auto v = [&](int a, int b, int c) { return Point3{a ? hi[0] : lo[0], b ? hi[1] : lo[1],
                                                      c ? hi[2] : lo[2]}; };
    // each face counter-clockwise seen from outside
    add_face(verts, face_start, {v(0, 0, 0), v(0, 1, 0), v(1, 1, 0), v(1, 0, 0)});    // -z
    add_face(verts, face_start, {v(0, 0, 1), v(1, 0, 1), v(1, 1, 1), v(0, 1, 1)});    // +z
    add_face(verts, face_start, {v(0, 0, 0), v(1, 0, 0), v(1, 0, 1), v(0, 0, 1)});    // -y
    add_face(verts, face_start, {v(0, 1, 0), v(0, 1, 1), v(1, 1, 1), v(1, 1, 0)});    // +y
    add_face(verts, face_start, {v(0, 0, 0), v(0, 0, 1), v(0, 1, 1), v(0, 1, 0)});    // -x
    add_face(verts, face_start, {v(1, 0, 0), v(1, 1, 0), v(1, 1, 1), v(1, 0, 1)});    // +x
    reach_sq = scan_max_vertex_sq();
  }

  // keep the points p with n.p <= c (n need not be a unit vector)
  void cut(const double *n, double c)
  {
    const double size = std::sqrt(reach_sq);
    const double tol = 1e-12 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) * size;
    // the signed distances (times |n|) of the vertices; no vertex beyond the plane: the
    // cell is kept as it is
    side.resize(verts.size());
    double beyond = -HUGE_VAL;
    for (std::size_t k = 0; k < verts.size(); k++) {
      const Point3 &p = verts[k];
      side[k] = n[0] * p[0] + n[1] * p[1] + n[2] * p[2] - c;
      beyond = std::max(beyond, side[k]);
    }
    if (beyond <= tol) return;
    kept_verts.clear();
    kept_start.assign(1, 0);
    cap.clear();
    for (std::size_t f = 0; f + 1 < face_start.size(); f++) {
      const std::size_t first = face_start[f], m = face_start[f + 1] - first;
      const double *s = side.data() + first;
      const Point3 *face = verts.data() + first;
      double smax = -HUGE_VAL, smin = HUGE_VAL;
      for (std::size_t k = 0; k < m; k++) {
        smax = std::max(smax, s[k]);
        smin = std::min(smin, s[k]);
      }
      if (smax <= tol) {    // no vertex beyond the plane: kept whole
        for (std::size_t k = 0; k < m; k++) {
          kept_verts.push_back(face[k]);
          if (s[k] >= -tol) cap.push_back(face[k]);    // a vertex on the plane
        }
        kept_start.push_back(kept_verts.size());
        continue;
      }
      if (smin >= -tol) {    // no vertex inside: cut away, its vertices on the plane kept
        for (std::size_t k = 0; k < m; k++)
          if (s[k] <= tol) cap.push_back(face[k]);
        continue;
      }
      const std::size_t g0 = kept_verts.size();    // Sutherland-Hodgman: the part inside
      for (std::size_t k = 0; k < m; k++) {
        const Point3 &p = face[k], &q = face[(k + 1) % m];
        const double sp = s[k], sq = s[(k + 1) % m];
        if (sp <= tol) kept_verts.push_back(p);
        if (std::fabs(sp) <= tol) cap.push_back(p);
        if ((sp < -tol && sq > tol) || (sp > tol && sq < -tol)) {
          const double t = sp / (sp - sq);
          const Point3 x{p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]),
                         p[2] + t * (q[2] - p[2])};
          kept_verts.push_back(x);
          cap.push_back(x);
        }
      }
      if (kept_verts.size() - g0 >= 3)
        kept_start.push_back(kept_verts.size());
      else
        kept_verts.resize(g0);
    }
    ordered_cap(n, 1e-9 * size);
    verts.swap(kept_verts);
    face_start.swap(kept_start);
    reach_sq = scan_max_vertex_sq();
  }

  // the polyhedron's volume: a fan of tetrahedra from the origin over each face
  double volume() const
  {
    double v = 0.0;
    for (std::size_t f = 0; f + 1 < face_start.size(); f++) {
      const Point3 *face = verts.data() + face_start[f];
      const std::size_t m = face_start[f + 1] - face_start[f];
      for (std::size_t k = 1; k + 1 < m; k++) {
        const Point3 &a = face[0], &b = face[k], &c = face[k + 1];
        v += a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) +
            a[2] * (b[0] * c[1] - b[1] * c[0]);
      }
    }
    return v / 6.0;
  }

  // the largest squared distance of a vertex from the particle's centre
  double max_vertex_sq() const { return reach_sq; }

  bool empty() const { return face_start.size() < 5; }    // fewer than 4 faces

 private:
  // the faces, flat: face f is verts[face_start[f] .. face_start[f + 1])
  std::vector<Point3> verts;
  std::vector<std::size_t> face_start{0};
  double reach_sq = 0.0;
  // scratch of cut(), kept between calls so that a tessellation allocates once
  std::vector<Point3> kept_verts, cap;
  std::vector<std::size_t> kept_start;
  std::vector<double> side;
  std::vector<std::pair<double, int>> by_angle;

  static void add_face(std::vector<Point3> &v, std::vector<std::size_t> &start,
                       std::initializer_list<Point3> face)
  {
    v.insert(v.end(), face);
    start.push_back(v.size());
  }

  double scan_max_vertex_sq() const
  {
    double r2 = 0.0;
    for (const auto &p : verts) r2 = std::max(r2, p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    return r2;
  }

  // a monotonic stand-in for atan2(y, x), in (-2, 2] as atan2 is in (-pi, pi]: the same
  // order about the centre, from the same start (the diamond angle, no trigonometry)
  static double pseudo_angle(double y, double x)
  {
    const double l1 = std::fabs(x) + std::fabs(y);
    if (l1 == 0.0) return 0.0;
    const double t = 1.0 - x / l1;    // 0 on +x, 1 on +-y, 2 on -x
    return std::signbit(y) ? -t : t;    // y = -0 and x < 0: -2, as atan2 gives -pi
  }

  // the new face on the cutting plane, appended to the kept faces: the points of 'cap'
  // ordered counter-clockwise about the outward normal n, each once
  void ordered_cap(const double *n, double merge)
  {
    if (cap.empty()) return;
    Point3 centre{0.0, 0.0, 0.0};
    for (const auto &p : cap)
      for (int k = 0; k < 3; k++) centre[k] += p[k] / (double) cap.size();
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
    by_angle.clear();
    for (std::size_t k = 0; k < cap.size(); k++) {
      const Point3 &p = cap[k];
      const double d[3] = {p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]};
      by_angle.emplace_back(pseudo_angle(d[0] * w[0] + d[1] * w[1] + d[2] * w[2],
                                         d[0] * u[0] + d[1] * u[1] + d[2] * u[2]), (int) k);
    }
    // by angle; equal angles in the order the points were found (an insertion sort: a
    // face has a few points, and it allocates nothing)
    for (std::size_t k = 1; k < by_angle.size(); k++) {
      const auto e = by_angle[k];
      std::size_t b = k;
      for (; b > 0 && e.first < by_angle[b - 1].first; b--) by_angle[b] = by_angle[b - 1];
      by_angle[b] = e;
    }
    const std::size_t f0 = kept_verts.size();
    for (const auto &e : by_angle) {    // a cut edge gives its point from both its faces
      const Point3 &p = cap[e.second];
      bool seen = false;
      for (std::size_t b = f0; b < kept_verts.size() && !seen; b++) {
        const Point3 &q = kept_verts[b];
        seen = std::fabs(p[0] - q[0]) + std::fabs(p[1] - q[1]) + std::fabs(p[2] - q[2]) <= merge;
      }
      if (!seen) kept_verts.push_back(p);
    }
    if (kept_verts.size() - f0 >= 3)
      kept_start.push_back(kept_verts.size());
    else
      kept_verts.resize(f0);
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
