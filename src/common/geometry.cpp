#include "grasp/common/geometry.hpp"

#include <algorithm>
#include <cmath>

#include "grasp/common/math.hpp"

namespace grasp {

Eigen::AlignedBox3d bounding_box(const std::vector<Eigen::Vector3d>& points) {
  Eigen::AlignedBox3d box;  // empty
  for (const Eigen::Vector3d& p : points) box.extend(p);
  return box;
}

Eigen::AlignedBox3d bounding_box(const std::vector<Eigen::Vector3d>& vertices,
                                 const std::vector<std::array<int, 3>>& triangles) {
  Eigen::AlignedBox3d box;  // empty
  for (const auto& t : triangles)
    for (int k : t) box.extend(vertices[k]);
  return box;
}

double winding_number(const std::vector<Eigen::Vector3d>& vertices,
                      const std::vector<std::array<int, 3>>& triangles, const Eigen::Vector3d& p) {
  double sum = 0.0;
  for (const auto& t : triangles) {
    const Eigen::Vector3d a = vertices[t[0]] - p, b = vertices[t[1]] - p, c = vertices[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    sum += 2.0 * std::atan2(num, den);  // the solid angle of triangle t
  }
  return sum / (4.0 * kPi);
}

bool winding_inside(const std::vector<Eigen::Vector3d>& vertices,
                    const std::vector<std::array<int, 3>>& triangles,
                    const Eigen::AlignedBox3d& box, const Eigen::Vector3d& p) {
  return box.contains(p) && std::abs(winding_number(vertices, triangles, p)) > 0.5;
}

double segment_segment_distance_sq(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                   const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s, t;
  if (a <= 1e-300 && e <= 1e-300) return r.squaredNorm();
  if (a <= 1e-300) {
    s = 0.0;
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-300) {
      t = 0.0;
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 1e-300 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p0 + s * d1) - (q0 + t * d2)).squaredNorm();
}

Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + (vb * denom) * ab + (vc * denom) * ac;
}

namespace {

// Whether the segment [p0, p1] crosses the triangle abc (Moller-Trumbore, the
// segment's parameter in [0, 1]); a segment parallel to the plane never does here
// (its distance comes from the edges and endpoints).
bool segment_crosses_triangle(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                              const Eigen::Vector3d& c) {
  const Eigen::Vector3d d = p1 - p0, e1 = b - a, e2 = c - a;
  const Eigen::Vector3d h = d.cross(e2);
  const double det = e1.dot(h);
  const double scale = e1.squaredNorm() * e2.squaredNorm() * d.squaredNorm();
  if (!(det * det > 1e-24 * scale)) return false;
  const double inv = 1.0 / det;
  const Eigen::Vector3d s = p0 - a;
  const double u = s.dot(h) * inv;
  if (u < 0.0 || u > 1.0) return false;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = d.dot(q) * inv;
  if (v < 0.0 || u + v > 1.0) return false;
  const double t = e2.dot(q) * inv;
  return t >= 0.0 && t <= 1.0;
}

}  // namespace

double segment_triangle_distance_sq(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                    const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  if (segment_crosses_triangle(p0, p1, a, b, c)) return 0.0;
  double best = (closest_point_on_triangle(p0, a, b, c) - p0).squaredNorm();
  best = std::min(best, (closest_point_on_triangle(p1, a, b, c) - p1).squaredNorm());
  best = std::min(best, segment_segment_distance_sq(p0, p1, a, b));
  best = std::min(best, segment_segment_distance_sq(p0, p1, b, c));
  return std::min(best, segment_segment_distance_sq(p0, p1, c, a));
}

Eigen::AlignedBox3d Cylinder::bounding_box() const {
  Eigen::Vector3d half;
  for (int k = 0; k < 3; ++k) {
    const double w = axis_O(k);
    half(k) = half_height * std::abs(w) + radius * std::sqrt(std::max(0.0, 1.0 - w * w));
  }
  return Eigen::AlignedBox3d(centre_O - half, centre_O + half);
}

bool cylinder_meets_triangle(const Cylinder& cyl, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  // The triangle in the cylinder's frame: (e1, e2) across the axis, h along it.
  const Eigen::Vector3d& w = cyl.axis_O;
  const Eigen::Vector3d e1 = w.unitOrthogonal(), e2 = w.cross(e1);
  struct P {
    double x, y, h;
  };
  auto local = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d q = p - cyl.centre_O;
    return P{q.dot(e1), q.dot(e2), q.dot(w)};
  };
  // Clip to the slab |h| <= H (Sutherland-Hodgman against each cap plane).
  P poly[8] = {local(a), local(b), local(c)};
  int count = 3;
  for (const double side : {1.0, -1.0}) {
    P out[8];
    int m = 0;
    for (int i = 0; i < count; ++i) {
      const P& p = poly[i];
      const P& q = poly[(i + 1) % count];
      const double fp = cyl.half_height - side * p.h, fq = cyl.half_height - side * q.h;
      if (fp >= 0.0) out[m++] = p;
      if ((fp >= 0.0) != (fq >= 0.0)) {
        const double t = fp / (fp - fq);
        out[m++] = P{p.x + t * (q.x - p.x), p.y + t * (q.y - p.y), p.h + t * (q.h - p.h)};
      }
    }
    count = m;
    std::copy(out, out + m, poly);
    if (count == 0) return false;
  }
  // The clipped polygon across the axis: does it come within the radius of the
  // origin? Inside the (convex) projected polygon, or near one of its edges.
  const double r2 = cyl.radius * cyl.radius;
  bool pos = false, neg = false;
  for (int i = 0; i < count; ++i) {
    const P& p = poly[i];
    const P& q = poly[(i + 1) % count];
    const double dx = q.x - p.x, dy = q.y - p.y;
    const double cross = dx * (-p.y) - dy * (-p.x);  // origin's side of edge p->q
    pos |= cross > 0.0;
    neg |= cross < 0.0;
    const double len2 = dx * dx + dy * dy;
    const double t = len2 > 0.0 ? std::clamp(-(p.x * dx + p.y * dy) / len2, 0.0, 1.0) : 0.0;
    const double ex = p.x + t * dx, ey = p.y + t * dy;
    if (ex * ex + ey * ey < r2) return true;
  }
  return pos != neg;  // strictly on one side of every edge: the origin is inside
}

}  // namespace grasp
