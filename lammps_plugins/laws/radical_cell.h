// A particle's cell in the radical (power) Voronoi tessellation, bounded by walls, as
// large_dens's local density needs it (guide 2.7, eq. 18: rho = particle volume / cell
// volume). The cell is a convex polyhedron, its vertices each held once and its faces as
// loops of vertex numbers, cut by one half-space after another (each edge the plane crosses
// gives one new vertex, shared by its two faces, and the new face is its neighbours' edges
// on the plane chained end to start):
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
    for (int c = 0; c < 2; c++)    // vertex 4c + 2b + a at (a ? hi : lo, b ?, c ?)
      for (int b = 0; b < 2; b++)
        for (int a = 0; a < 2; a++)
          verts.push_back(Point3{a ? hi[0] : lo[0], b ? hi[1] : lo[1], c ? hi[2] : lo[2]});
    // each face counter-clockwise seen from outside
    static const int box_faces[6][4] = {{0, 2, 3, 1},    // -z
                                        {4, 5, 7, 6},    // +z
                                        {0, 1, 5, 4},    // -y
                                        {2, 6, 7, 3},    // +y
                                        {0, 4, 6, 2},    // -x
                                        {1, 3, 7, 5}};   // +x
    face_verts.clear();
    face_start.assign(1, 0);
    for (const auto &f : box_faces) {
      face_verts.insert(face_verts.end(), f, f + 4);
      face_start.push_back(face_verts.size());
    }
    reach_sq = scan_max_vertex_sq();
  }

  // keep the points p with n.p <= c (n need not be a unit vector)
  void cut(const double *n, double c)
  {
    const double size = std::sqrt(reach_sq);
    const double n_len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double tol = 1e-12 * n_len * size;
    // the plane beyond the sphere that holds the cell (n.p <= |n| |p|, the margin tol far
    // above rounding): kept as it is
    if (c - n_len * size > tol) return;
    // each vertex's signed distance (times |n|) and side: beyond the plane, on it (within
    // tol) or inside; no vertex beyond: kept as it is
    const std::size_t nv = verts.size();
    side.resize(nv);
    where.resize(nv);
    bool any_beyond = false, any_inside = false;
    for (std::size_t k = 0; k < nv; k++) {
      const Point3 &p = verts[k];
      const double s = n[0] * p[0] + n[1] * p[1] + n[2] * p[2] - c;
      side[k] = s;
      where[k] = s > tol ? BEYOND : (s < -tol ? INSIDE : ON_PLANE);
      any_beyond |= where[k] == BEYOND;
      any_inside |= where[k] == INSIDE;
    }
    if (!any_beyond) return;
    new_verts.clear();
    on_plane.clear();
    new_face_verts.clear();
    new_start.assign(1, 0);
    cap_edges.clear();
    crossings.clear();
    if (!any_inside) {    // the whole cell beyond (or on) the plane: nothing left
      verts.swap(new_verts);
      face_verts.swap(new_face_verts);
      face_start.swap(new_start);
      reach_sq = 0.0;
      return;
    }
    renumber.assign(nv, -1);
    new_reach_sq = 0.0;    // the largest squared distance of the vertices made below
    for (std::size_t f = 0; f + 1 < face_start.size(); f++) {
      const int *face = face_verts.data() + face_start[f];
      const std::size_t m = face_start[f + 1] - face_start[f];
      const std::size_t g0 = new_face_verts.size();
      // Sutherland-Hodgman on the face: its vertices not beyond the plane, and a new vertex
      // where an edge crosses it (one per edge, shared by the edge's two faces)
      bool meets_plane = false;
      for (std::size_t k = 0; k < m; k++) {
        const int p = face[k], q = face[k + 1 < m ? k + 1 : 0];
        const Side wp = where[p], wq = where[q];
        if (wp != BEYOND) new_face_verts.push_back(kept_vertex(p));
        if (wp != INSIDE) meets_plane = true;
        if ((wp == INSIDE && wq == BEYOND) || (wp == BEYOND && wq == INSIDE))
          new_face_verts.push_back(crossing_vertex(p, q));
      }
      const std::size_t kept = new_face_verts.size() - g0;
      if (kept < 3) {
        new_face_verts.resize(g0);
        continue;
      }
      new_start.push_back(new_face_verts.size());
      if (!meets_plane) continue;    // all its vertices inside: no edge on the plane
      // the face's edges on the plane border the new face, run the other way round there
      for (std::size_t k = 0; k < kept; k++) {
        const int u = new_face_verts[g0 + k], v = new_face_verts[g0 + (k + 1 < kept ? k + 1 : 0)];
        if (on_plane[u] && on_plane[v]) cap_edges.emplace_back(v, u);
      }
    }
    if (!chain_cap()) ordered_cap(n);
    verts.swap(new_verts);
    face_verts.swap(new_face_verts);
    face_start.swap(new_start);
    reach_sq = new_reach_sq;
  }

  // the polyhedron's volume: a fan of tetrahedra from the origin over each face
  double volume() const
  {
    double v = 0.0;
    for (std::size_t f = 0; f + 1 < face_start.size(); f++) {
      const int *face = face_verts.data() + face_start[f];
      const std::size_t m = face_start[f + 1] - face_start[f];
      const Point3 &a = verts[face[0]];
      for (std::size_t k = 1; k + 1 < m; k++) {
        const Point3 &b = verts[face[k]], &c = verts[face[k + 1]];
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
  enum Side : unsigned char { INSIDE = 0, ON_PLANE = 1, BEYOND = 2 };
  // the vertices, each once, and the faces as loops of vertex numbers, flat: face f is
  // face_verts[face_start[f] .. face_start[f + 1])
  std::vector<Point3> verts;
  std::vector<int> face_verts;
  std::vector<std::size_t> face_start{0};
  double reach_sq = 0.0, new_reach_sq = 0.0;
  // scratch of cut(), kept between calls so that a tessellation allocates once
  std::vector<Point3> new_verts;
  std::vector<int> new_face_verts, renumber;
  std::vector<std::size_t> new_start;
  std::vector<double> side;
  std::vector<Side> where;
  std::vector<char> on_plane;                          // by new vertex number
  std::vector<std::pair<int, int>> cap_edges;         // new vertex numbers, from -> to
  std::vector<std::array<int, 3>> crossings;          // inside, beyond, new vertex
  std::vector<std::pair<double, int>> by_angle;
  std::vector<char> used;                              // chain_cap's edges
  std::vector<int> cap_points;                         // ordered_cap's

  // the new number of a vertex kept from before the cut
  int kept_vertex(int p)
  {
    if (renumber[p] < 0) {
      renumber[p] = (int) new_verts.size();
      const Point3 &x = verts[p];
      new_verts.push_back(x);
      on_plane.push_back(where[p] == ON_PLANE);
      new_reach_sq = std::max(new_reach_sq, x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    }
    return renumber[p];
  }

  // the new vertex where the plane crosses edge p-q (one inside, one beyond): computed once,
  // from the inside end, for both faces of the edge
  int crossing_vertex(int p, int q)
  {
    const int in = where[p] == INSIDE ? p : q, out = in == p ? q : p;
    for (const auto &e : crossings)
      if (e[0] == in && e[1] == out) return e[2];
    const double t = side[in] / (side[in] - side[out]);
    const Point3 &a = verts[in], &b = verts[out];
    const Point3 x{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]),
                   a[2] + t * (b[2] - a[2])};
    new_verts.push_back(x);
    new_reach_sq = std::max(new_reach_sq, x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    on_plane.push_back(1);
    const int id = (int) new_verts.size() - 1;
    crossings.push_back({in, out, id});
    return id;
  }

  // the new face on the cutting plane from its edges, chained end to start: counter-clockwise
  // about the outward normal, as its neighbours' edges run the other way. False where they
  // do not make one loop (vertices on the plane within tol, met in a degenerate order)
  bool chain_cap()
  {
    const std::size_t ne = cap_edges.size();
    if (ne == 0) return true;
    if (ne < 3) return false;
    const std::size_t f0 = new_face_verts.size();
    used.assign(ne, 0);
    const int start = cap_edges[0].first;
    int at = start;
    for (std::size_t k = 0; k < ne; k++) {
      std::size_t next = 0;
      while (next < ne && (used[next] || cap_edges[next].first != at)) next++;
      if (next == ne) break;
      used[next] = 1;
      new_face_verts.push_back(at);
      at = cap_edges[next].second;
      if (at == start) {
        if (k + 1 != ne) break;    // a loop that leaves edges out
        new_start.push_back(new_face_verts.size());
        return true;
      }
    }
    new_face_verts.resize(f0);
    return false;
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

  // where the edges do not chain: the new face from the vertices on the plane that its
  // neighbours' edges end at, ordered counter-clockwise about the outward normal n
  void ordered_cap(const double *n)
  {
    std::vector<int> &cap = cap_points;
    cap.clear();
    for (const auto &e : cap_edges)
      for (int v : {e.first, e.second})
        if (std::find(cap.begin(), cap.end(), v) == cap.end()) cap.push_back(v);
    if (cap.size() < 3) return;
    Point3 centre{0.0, 0.0, 0.0};
    for (int v : cap)
      for (int k = 0; k < 3; k++) centre[k] += new_verts[v][k] / (double) cap.size();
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
    for (int v : cap) {
      const Point3 &p = new_verts[v];
      const double d[3] = {p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]};
      by_angle.emplace_back(pseudo_angle(d[0] * w[0] + d[1] * w[1] + d[2] * w[2],
                                         d[0] * u[0] + d[1] * u[1] + d[2] * u[2]), v);
    }
    std::stable_sort(by_angle.begin(), by_angle.end(),
                     [](const auto &l, const auto &r) { return l.first < r.first; });
    for (const auto &e : by_angle) new_face_verts.push_back(e.second);
    new_start.push_back(new_face_verts.size());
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
