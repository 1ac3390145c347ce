#include "btforge/sim/physics/box_contact.hpp"

#include <algorithm>
#include <cmath>

namespace btforge::sim::physics {

using SimTK::SpatialVec;
using SimTK::Transform;
using SimTK::Vec3;

namespace {

// The force of one sample point: `p` is the point (Ground), `n` the unit normal pointing from
// the reference body into the incident one, `depth` > 0, `v_rel` the incident point's velocity
// relative to the reference point. Returns the force on the incident body (zero if none).
Vec3 point_force(const Vec3& n, double depth, const Vec3& v_rel, const BoxContactParams& p) {
  const double depth_rate = -SimTK::dot(v_rel, n);
  const double fn = p.stiffness * depth + p.damping * std::min(1.0, depth / p.damping_depth) * depth_rate;
  if (fn <= 0.0) return Vec3(0);
  const Vec3 vt = v_rel - SimTK::dot(v_rel, n) * n;
  const double vt2 = vt.normSqr();
  const double vtr2 = p.transition_velocity * p.transition_velocity;
  return fn * n - (p.friction * fn / std::sqrt(vt2 + vtr2)) * vt;
}

void add_at_point(SpatialVec& on_body, const Vec3& origin, const Vec3& point, const Vec3& force) {
  on_body[0] += SimTK::cross(point - origin, force);
  on_body[1] += force;
}

Vec3 point_velocity(const SpatialVec& V, const Vec3& origin, const Vec3& point) {
  return V[1] + SimTK::cross(V[0], point - origin);
}

const double kGrid[3] = {-1.0, 0.0, 1.0};

// 1 for a point `inside` >= 0 within a face's edge, falling linearly to 0 at `margin` outside.
double edge_weight(double inside, double margin) {
  if (inside >= 0.0) return 1.0;
  if (margin <= 0.0 || inside <= -margin) return 0.0;
  return 1.0 + inside / margin;
}

}  // namespace

namespace {

// Samples a 3x3 grid on the face of the incident box that faces the reference box's face with
// normal +-axis k (n points from the reference into the incident box), and adds the forces of
// the points that lie over the reference face. Returns the number of points in contact.
int sample_face(const Transform& X_ref, const SpatialVec& V_ref, const Vec3& h_ref, int k, const Transform& X_inc,
                const SpatialVec& V_inc, const Vec3& h, double overlap, double weight, const BoxContactParams& p,
                SpatialVec& on_ref, SpatialVec& on_inc) {
  const SimTK::Rotation& Rref = X_ref.R();
  const SimTK::Rotation& Rinc = X_inc.R();
  const Vec3 cref = X_ref.p(), cinc = X_inc.p();
  Vec3 n(Rref.col(k));
  if (SimTK::dot(cinc - cref, n) < 0.0) n = -n;
  // Incident face: the face of the incident box most anti-parallel to n.
  int j = 0;
  double best_dot = -1.0;
  for (int i = 0; i < 3; ++i) {
    const double a = std::abs(SimTK::dot(Vec3(Rinc.col(i)), n));
    if (a > best_dot) {
      best_dot = a;
      j = i;
    }
  }
  const Vec3 bj(Rinc.col(j));
  const double side = SimTK::dot(bj, n) > 0.0 ? -1.0 : 1.0;  // the face towards the reference box
  const Vec3 face_centre = cinc + side * h[j] * bj;
  const int u = (j + 1) % 3, v = (j + 2) % 3;
  const Vec3 eu = h[u] * Vec3(Rinc.col(u)), ev = h[v] * Vec3(Rinc.col(v));
  const int r1 = (k + 1) % 3, r2 = (k + 2) % 3;
  const Vec3 a1(Rref.col(r1)), a2(Rref.col(r2));
  int points = 0;
  for (double s : kGrid) {
    for (double t : kGrid) {
      const Vec3 point = face_centre + s * eu + t * ev;
      const Vec3 rel = point - cref;
      double depth = h_ref[k] - SimTK::dot(rel, n);
      if (depth <= 0.0) continue;
      // Only points over the reference face count, and a point fades out over edge_margin past
      // the face's edge: a hard cut makes the force jump when a point sits on the edge, which is
      // where every point of a stack aligned exactly lies (the implicit stepper then crawls).
      const double over = edge_weight(h_ref[r1] - std::abs(SimTK::dot(rel, a1)), p.edge_margin) *
                          edge_weight(h_ref[r2] - std::abs(SimTK::dot(rel, a2)), p.edge_margin);
      if (over <= 0.0) continue;
      depth = std::min(depth, overlap);
      const Vec3 v_rel = point_velocity(V_inc, cinc, point) - point_velocity(V_ref, cref, point);
      const Vec3 f = (weight * over) * point_force(n, depth, v_rel, p);
      add_at_point(on_inc, cinc, point, f);
      add_at_point(on_ref, cref, point, -f);
      ++points;
    }
  }
  return points;
}

}  // namespace

PairForce box_box_force(const Transform& X_GA, const SpatialVec& V_GA, const Transform& X_GB, const SpatialVec& V_GB,
                        const BoxContactParams& p) {
  return box_box_force(X_GA, V_GA, p.half_size, X_GB, V_GB, p.half_size, p);
}

PairForce box_box_force(const Transform& X_GA, const SpatialVec& V_GA, const Vec3& ha, const Transform& X_GB,
                        const SpatialVec& V_GB, const Vec3& hb, const BoxContactParams& p) {
  PairForce out;
  const Vec3 d = X_GB.p() - X_GA.p();
  // Cheap reject: bounding spheres.
  const double reach = ha.norm() + hb.norm();
  if (d.normSqr() > reach * reach) return out;

  const SimTK::Rotation& RA = X_GA.R();
  const SimTK::Rotation& RB = X_GB.R();
  // Separating-axis overlaps along the six face normals, A's three and then B's.
  double overlap[6];
  double least = SimTK::Infinity;
  for (int k = 0; k < 6; ++k) {
    const Vec3 n = k < 3 ? Vec3(RA.col(k)) : Vec3(RB.col(k - 3));
    double rA = 0.0, rB = 0.0;
    for (int i = 0; i < 3; ++i) {
      rA += ha[i] * std::abs(SimTK::dot(Vec3(RA.col(i)), n));
      rB += hb[i] * std::abs(SimTK::dot(Vec3(RB.col(i)), n));
    }
    overlap[k] = rA + rB - std::abs(SimTK::dot(d, n));
    if (overlap[k] <= 0.0) return out;  // separated along this axis
    least = std::min(least, overlap[k]);
  }
  // Each face whose overlap is within face_band of the least is a reference, weighted by how
  // near the least it is, so the force is continuous where two overlaps cross. Taking the one
  // face of least overlap made the force jump there: a square brick resting tilted across a long
  // one's edge has both boxes' top and bottom overlaps tied at millimetres (the long's edge runs
  // on below the square's bottom plane beyond its footprint), and the two faces' forces differed
  // a thousandfold, so the stepper crawled. Parallel faces (a stack) tie exactly and share the
  // force half and half, as they did.
  double weight[6], total = 0.0;
  for (int k = 0; k < 6; ++k) {
    weight[k] = std::max(0.0, 1.0 - (overlap[k] - least) / p.face_band);
    total += weight[k];
  }
  for (int k = 0; k < 6; ++k) {
    if (weight[k] <= 0.0) continue;
    const double w = weight[k] / total;
    if (k < 3)
      out.points += sample_face(X_GA, V_GA, ha, k, X_GB, V_GB, hb, overlap[k], w, p, out.on_a, out.on_b);
    else
      out.points += sample_face(X_GB, V_GB, hb, k - 3, X_GA, V_GA, ha, overlap[k], w, p, out.on_b, out.on_a);
  }
  return out;
}

PairForce box_table_force(const Transform& X_GB, const SpatialVec& V_GB, const BoxContactParams& p) {
  PairForce out;
  const Vec3& h = p.half_size;
  const Vec3 c = X_GB.p();
  if (c[2] - h.norm() > p.table_z) return out;
  const SimTK::Rotation& R = X_GB.R();
  // The face that points most downwards.
  int j = 0;
  double best = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double a = std::abs(R.col(i)[2]);
    if (a > best) {
      best = a;
      j = i;
    }
  }
  const Vec3 bj(R.col(j));
  const double side = bj[2] > 0.0 ? -1.0 : 1.0;
  const Vec3 face_centre = c + side * h[j] * bj;
  const int u = (j + 1) % 3, v = (j + 2) % 3;
  const Vec3 eu = h[u] * Vec3(R.col(u)), ev = h[v] * Vec3(R.col(v));
  const Vec3 n(0, 0, 1);
  for (double s : kGrid) {
    for (double t : kGrid) {
      const Vec3 point = face_centre + s * eu + t * ev;
      const double depth = p.table_z - point[2];
      if (depth <= 0.0) continue;
      const Vec3 f = point_force(n, depth, point_velocity(V_GB, c, point), p);
      add_at_point(out.on_b, c, point, f);
      ++out.points;
    }
  }
  return out;
}

void BoxContact::calcForce(const SimTK::State& state, SimTK::Vector_<SpatialVec>& body_forces, SimTK::Vector_<Vec3>&,
                           SimTK::Vector&) const {
  const std::size_t n = boxes_.size();
  // A locked (sleeping) box ignores forces; a pair of two sleeping boxes needs no work.
  for (std::size_t i = 0; i < n; ++i) {
    const auto& bi = boxes_[i];
    const bool i_asleep = bi.isLocked(state);
    const Transform& Xi = bi.getBodyTransform(state);
    const SpatialVec& Vi = bi.getBodyVelocity(state);
    const BoxContactParams& pi = params_[i];
    if (!i_asleep) {
      const PairForce f = box_table_force(Xi, Vi, pi);
      if (f.points) body_forces[bi.getMobilizedBodyIndex()] += f.on_b;
    }
    for (std::size_t j = i + 1; j < n; ++j) {
      const auto& bj = boxes_[j];
      if (i_asleep && bj.isLocked(state)) continue;
      // The pair's damping is the lighter box's (per sample point, against its mass).
      const BoxContactParams& pj = params_[j];
      const PairForce f = box_box_force(Xi, Vi, pi.half_size, bj.getBodyTransform(state), bj.getBodyVelocity(state),
                                        pj.half_size, pi.damping <= pj.damping ? pi : pj);
      if (!f.points) continue;
      body_forces[bi.getMobilizedBodyIndex()] += f.on_a;
      body_forces[bj.getMobilizedBodyIndex()] += f.on_b;
    }
  }
}

}  // namespace btforge::sim::physics
