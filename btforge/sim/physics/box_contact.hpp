#pragma once
// Box-box and box-table penalty contact with friction, as a Simbody Force::Custom. Simbody 3.7
// has no Brick-Brick contact tracker (such pairs are skipped silently), so this is our own; the
// scheme is the one measured to work in docs/ARCHITECTURE.md, "Simbody facts": the contact normal is the face normal
// of least separating-axis overlap (blended with the faces of nearly as little); a 3x3 grid on the other box's facing
// face is tested against that face's plane (corner-only sampling lets a box at a small relative yaw fall through), each
// point fading out over edge_margin past the face's edge so that the force is continuous; depth
// is clamped to the overlap; fn = k d + b min(1, d/d0) ddot, clamped at >= 0; regularised
// Coulomb friction -mu fn vt / sqrt(vt^2 + vtr^2).
#include <vector>

#include <Simbody.h>

namespace btforge::sim::physics {

struct BoxContactParams {
  SimTK::Vec3 half_size{0.0159, 0.0159, 0.0096};  // m
  double table_z = 0.0;                           // m: the table is the half-space z < table_z
  double stiffness = 1.0e4;                       // N/m per sample point
  double damping = 2.3;                           // N s/m per sample point
  double damping_depth = 1.0e-5;                  // m
  double friction = 0.5;
  double transition_velocity = 0.01;  // m/s
  double edge_margin = 2.0e-4;        // m: a sample point's force fades out this far past a face edge
  double face_band = 1.0e-4;          // m: faces whose overlap is within this of the least share the force
};

// Forces on the body origins (which are the box centres) of two touching boxes, expressed in
// Ground. Exposed for tests.
struct PairForce {
  SimTK::SpatialVec on_a{SimTK::Vec3(0), SimTK::Vec3(0)};
  SimTK::SpatialVec on_b{SimTK::Vec3(0), SimTK::Vec3(0)};
  int points = 0;  // sample points in contact
};

// Two boxes of p.half_size.
PairForce box_box_force(const SimTK::Transform& X_GA, const SimTK::SpatialVec& V_GA, const SimTK::Transform& X_GB,
                        const SimTK::SpatialVec& V_GB, const BoxContactParams& p);
// Boxes of half sizes ha and hb (p.half_size unused).
PairForce box_box_force(const SimTK::Transform& X_GA, const SimTK::SpatialVec& V_GA, const SimTK::Vec3& ha,
                        const SimTK::Transform& X_GB, const SimTK::SpatialVec& V_GB, const SimTK::Vec3& hb,
                        const BoxContactParams& p);
PairForce box_table_force(const SimTK::Transform& X_GB, const SimTK::SpatialVec& V_GB, const BoxContactParams& p);

class BoxContact : public SimTK::Force::Custom::Implementation {
 public:
  // params[i]: box i's size and damping (every box its own).
  BoxContact(std::vector<SimTK::MobilizedBody> boxes, std::vector<BoxContactParams> params)
      : boxes_(std::move(boxes)), params_(std::move(params)) {}

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }
  // Forces depend on velocities (damping, friction).
  bool dependsOnlyOnPositions() const override { return false; }

 private:
  std::vector<SimTK::MobilizedBody> boxes_;
  std::vector<BoxContactParams> params_;
};

}  // namespace btforge::sim::physics
