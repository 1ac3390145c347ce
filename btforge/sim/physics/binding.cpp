#include "btforge/sim/physics/binding.hpp"

namespace btforge::sim::physics {

Bindings bind(const model::Grounded& grounded, const SceneConfig& cfg) {
  Bindings out;
  out.literals.resize(grounded.literals.size());
  for (model::LiteralId l = 0; l < static_cast<model::LiteralId>(grounded.literals.size()); ++l) {
    const model::Atom& atom = grounded.literal(l);
    BoundLiteral b;
    b.negated = atom.negated;
    const PredicateBinding* pb = cfg.predicate_binding(atom.predicate);
    b.test = pb ? pb->test : GeometricTest::HandEmpty;
    if (!atom.args.empty()) b.brick = cfg.brick_index(atom.args[0]);
    if (b.test == GeometricTest::Clear) {
      b.other_brick = b.brick;
      b.brick = -1;
      const int p = atom.args.empty() ? -1 : cfg.place_index(atom.args[0]);
      if (p >= 0) b.place = &cfg.place(p);
    }
    if (b.test == GeometricTest::On && atom.args.size() == 2) {
      b.other_brick = cfg.brick_index(atom.args[1]);
      const int p = cfg.place_index(atom.args[1]);
      if (p >= 0) b.place = &cfg.place(p);
    }
    out.literals[l] = b;
  }
  out.actions.resize(grounded.actions.size());
  for (model::ActionId i = 0; i < static_cast<model::ActionId>(grounded.actions.size()); ++i) {
    const model::GroundAction& a = grounded.action(i);
    BoundAction b;
    const ActionBinding* ab = cfg.action_binding(a.template_index);
    if (!ab) continue;
    b.skill = ab->skill;
    b.brick = cfg.brick_index(a.args[bt::to_index(ab->brick_param)]);
    if (ab->support_param >= 0) {
      const model::ObjectId s = a.args[bt::to_index(ab->support_param)];
      b.support_brick = cfg.brick_index(s);
      const int p = cfg.place_index(s);
      if (p >= 0) b.place = &cfg.place(p);
    }
    out.actions[i] = b;
  }
  return out;
}

bool test_holds(const BoundLiteral& b, const Geometry& geometry, const PoseSnapshot& s) {
  switch (b.test) {
    case GeometricTest::On:
      if (b.other_brick >= 0) return geometry.on_brick(s, b.brick, b.other_brick);
      return b.place && geometry.on_place(s, b.brick, *b.place);
    case GeometricTest::Clear:
      if (b.other_brick >= 0) return geometry.clear_brick(s, b.other_brick);
      return b.place && geometry.clear_place(s, *b.place);
    case GeometricTest::Holding: return geometry.holding(s, b.brick);
    case GeometricTest::HandEmpty: return geometry.hand_empty(s);
    case GeometricTest::Pressed: return geometry.pressed(s, b.brick);
  }
  return false;
}

}  // namespace btforge::sim::physics
