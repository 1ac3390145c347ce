// The custom box-box / box-table penalty contact (btforge/sim/physics/box_contact.hpp).
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "btforge/sim/physics/box_contact.hpp"

namespace btforge::testing {
namespace {

using namespace SimTK;
using sim::physics::BoxContactParams;

const SpatialVec kAtRest(Vec3(0), Vec3(0));

BoxContactParams params() {
  BoxContactParams p;
  p.half_size = Vec3(0.0159, 0.0159, 0.0096);
  p.damping = 0.0;
  return p;
}

TEST(BoxContact, BoxAboveTheTableFeelsNothing) {
  const auto f = sim::physics::box_table_force(Transform(Vec3(0, 0, 0.0097)), kAtRest, params());
  EXPECT_EQ(f.points, 0);
  EXPECT_EQ(f.on_b[1].norm(), 0.0);
}

TEST(BoxContact, BoxSunkIntoTheTableIsPushedUpByNineGridPoints) {
  const BoxContactParams p = params();
  const double depth = 1e-5;
  const auto f = sim::physics::box_table_force(Transform(Vec3(0, 0, 0.0096 - depth)), kAtRest, p);
  EXPECT_EQ(f.points, 9);
  EXPECT_NEAR(f.on_b[1][2], 9 * p.stiffness * depth, 1e-9);
  EXPECT_NEAR(f.on_b[1][0], 0.0, 1e-12);
  EXPECT_NEAR(f.on_b[0].norm(), 0.0, 1e-12);  // symmetric: no torque
}

TEST(BoxContact, FrictionOpposesSliding) {
  const auto f = sim::physics::box_table_force(Transform(Vec3(0, 0, 0.0096 - 1e-5)),
                                               SpatialVec(Vec3(0), Vec3(0.1, 0, 0)), params());
  EXPECT_LT(f.on_b[1][0], 0.0);
  // Regularised Coulomb: below mu * fn.
  EXPECT_LE(-f.on_b[1][0], 0.5 * f.on_b[1][2] + 1e-12);
}

TEST(BoxContact, StackedBoxesPushApartEquallyAndOppositely) {
  const BoxContactParams p = params();
  const Transform below(Vec3(0, 0, 0.0096));
  const Transform above(Rotation(5 * Pi / 180, ZAxis), Vec3(0.002, 0.001, 0.0096 + 0.0192 - 2e-6));
  const auto f = sim::physics::box_box_force(below, kAtRest, above, kAtRest, p);
  EXPECT_GT(f.points, 0);
  EXPECT_GT(f.on_b[1][2], 0.0);  // the upper box is pushed up
  EXPECT_NEAR(f.on_a[1][2], -f.on_b[1][2], 1e-12);
  // At most 9 points' worth (two half-weight 3x3 grids) of k * d; the offset and the yaw put
  // some grid points outside the other face.
  EXPECT_LE(f.on_b[1][2], 9 * p.stiffness * 2e-6 + 1e-12);
  EXPECT_GE(f.on_b[1][2], 3.5 * p.stiffness * 2e-6);
}

TEST(BoxContact, AnExactlyAlignedStackFeelsTheSameForceAfterANanometreShift) {
  // A skill stacks bricks exactly aligned, so every edge and corner sample point sits on the
  // other face's edge. With a hard in-or-out test those points drop out at the first nanometre
  // of sideways motion, the force jumps, and the implicit stepper crawls (372,000 realizations
  // for one press before the fade-out).
  const BoxContactParams p = params();
  const double depth = 2e-6;
  const Transform below(Vec3(0, 0, 0.0096));
  const auto force_at = [&](double dx) {
    const Transform above(Vec3(dx, dx, 0.0096 + 0.0192 - depth));
    return sim::physics::box_box_force(below, kAtRest, above, kAtRest, p).on_b[1][2];
  };
  const double aligned = force_at(0.0);
  EXPECT_NEAR(aligned, 9 * p.stiffness * depth, 1e-12);
  for (double dx : {1e-9, -1e-9, 1e-7})
    EXPECT_NEAR(force_at(dx), aligned, aligned * (std::abs(dx) / p.edge_margin) * 2 + 1e-12) << "shift " << dx;
  // Past the margin the outer points are gone: only the inner 2x2 block of each grid is left.
  EXPECT_NEAR(force_at(2 * p.edge_margin), 4 * p.stiffness * depth, 1e-12);
}

TEST(BoxContact, ASmallRelativeYawDoesNotLetABoxFallThrough) {
  // Corner-only sampling misses this case: at 5 degrees every corner of each square lies
  // outside the other's face (docs/ARCHITECTURE.md, "Simbody facts"). The grid's centre and edge points catch it.
  const Transform below(Vec3(0, 0, 0.0096));
  const Transform above(Rotation(5 * Pi / 180, ZAxis), Vec3(0, 0, 0.0096 + 0.0192 - 1e-5));
  const auto f = sim::physics::box_box_force(below, kAtRest, above, kAtRest, params());
  EXPECT_GE(f.points, 5);
  EXPECT_GT(f.on_b[1][2], 0.0);
}

TEST(BoxContact, SeparatedOrSideBySideBoxesDoNotTouch) {
  const Transform a(Vec3(0, 0, 0.0096));
  EXPECT_EQ(sim::physics::box_box_force(a, kAtRest, Transform(Vec3(0, 0, 0.0096 + 0.0193)), kAtRest, params()).points,
            0);
  EXPECT_EQ(sim::physics::box_box_force(a, kAtRest, Transform(Vec3(0.0319, 0, 0.0096)), kAtRest, params()).points, 0);
  EXPECT_EQ(sim::physics::box_box_force(a, kAtRest, Transform(Vec3(0.2, 0, 0.0096)), kAtRest, params()).points, 0);
}

TEST(BoxContact, SideContactPushesSideways) {
  const Transform a(Vec3(0, 0, 0.0096));
  const Transform b(Vec3(0.0318 - 1e-5, 0.003, 0.0096));
  const auto f = sim::physics::box_box_force(a, kAtRest, b, kAtRest, params());
  EXPECT_GT(f.points, 0);
  EXPECT_GT(f.on_b[1][0], 0.0);
  EXPECT_NEAR(f.on_b[1][2], 0.0, 1e-9);
}

TEST(BoxContact, DampingResistsApproachOnly) {
  BoxContactParams p = params();
  p.damping = 2.3;
  const Transform X(Vec3(0, 0, 0.0096 - 1e-5));
  const double approaching = sim::physics::box_table_force(X, SpatialVec(Vec3(0), Vec3(0, 0, -0.01)), p).on_b[1][2];
  const double still = sim::physics::box_table_force(X, kAtRest, p).on_b[1][2];
  const double leaving = sim::physics::box_table_force(X, SpatialVec(Vec3(0), Vec3(0, 0, 0.01)), p).on_b[1][2];
  EXPECT_GT(approaching, still);
  EXPECT_LT(leaving, still);
  EXPECT_GE(leaving, 0.0);  // never pulls
}

TEST(BoxContact, ASquareTiltedAcrossALongBricksEdgeFeelsNoJumpWhereTheFacesOverlapsCross) {
  // A square brick resting tilted across a long brick's edge (mixed16, bench seed 43, episode
  // 24, t = 9.2 s, a state CPodes tried): the long's top and the square's bottom overlap by 5.7
  // mm each, because the long's edge runs on below the square's bottom plane beyond the
  // square's footprint. Turning the square a few hundredths of a degree swaps which overlap is
  // the least; with that face alone as the reference the force jumped from 22.6 N to 0.02 N
  // there, and the stepper crawled (121,287 realizations in a tick).
  BoxContactParams p = params();
  const Vec3 long_half(0.0318, 0.0159, 0.0096), square_half(0.0159, 0.0159, 0.0096);
  const Transform long_brick(
      Rotation(Mat33(0.999999935074, -0.000360081421036, -1.38929465894e-05, 0.000360080741901, 0.999999933978,
                     -4.88550716423e-05, 1.39105374757e-05, 4.88500658879e-05, 0.99999999871),
               true),
      Vec3(-0.100011285563, -0.100029531951, 0.0095982191706));
  const Rotation square_tilt(Mat33(0.983423432281, -0.0200202078557, -0.180215271599, -0.0202395576323, 0.975555106579,
                                   -0.218820918411, 0.180190768761, 0.218841096015, 0.958978551141),
                             true);
  const Vec3 square_centre(-0.112224586403, -0.10671410883, 0.0290123984056);
  for (int axis = 0; axis < 3; ++axis) {
    double largest = 0.0, largest_step = 0.0;
    Vec3 before(NaN);
    for (int i = -40; i <= 40; ++i) {
      const Transform square(Rotation(i * 0.0025 * Pi / 180, CoordinateAxis(axis)) * square_tilt, square_centre);
      const auto f = sim::physics::box_box_force(long_brick, kAtRest, long_half, square, kAtRest, square_half, p);
      ASSERT_GT(f.points, 0);
      const Vec3 on_square = f.on_b[1];
      EXPECT_NEAR((f.on_a[1] + on_square).norm(), 0.0, 1e-9);
      largest = std::max(largest, on_square.norm());
      if (i > -40) largest_step = std::max(largest_step, (on_square - before).norm());
      before = on_square;
    }
    // Turning 0.0025 degrees changes the force by well under a percent of itself.
    EXPECT_LT(largest_step, 0.01 * largest) << "about axis " << axis;
  }
}

}  // namespace
}  // namespace btforge::testing
