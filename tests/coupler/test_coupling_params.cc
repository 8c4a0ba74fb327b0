// The `coupling:` section: defaults, rigid walls, and one clear InputError
// for every kind of bad input.
#include <gtest/gtest.h>

#include "seiche/core/config.h"
#include "seiche/core/errors.h"
#include "seiche/coupler/coupled_model.h"

using namespace seiche;
using namespace seiche::coupling;

namespace {

CouplingParams read(const std::string& yaml) {
  const ConfigNode root = ConfigNode::load_string(yaml, {}, "scene.yaml");
  CouplingParams p = CouplingParams::read(root.child("coupling"), Tank{});
  root.check_no_unknown_keys();
  return p;
}

std::string error_of(const std::string& yaml) {
  try {
    read(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(CouplingParams, DefaultsAndWalls) {
  const CouplingParams p = read(R"(
coupling:
  tunnelling_fraction: 0.5
  rigid_walls:
    - name: baffle
      shape: rectangle
      corner: [0.2, 0.0]
      size: [0.005, 0.08]
      motion: {type: sine, amplitude: [0.01, 0.0], frequency: 1.5}
    - name: ramp
      shape: polygon
      vertices: [[0.0, 0.0], [0.05, 0.0], [0.0, 0.02]]
      edge_length: 0.01
)");
  EXPECT_EQ(p.active_set_max_iterations, 20);
  EXPECT_EQ(p.tunnelling_fraction, 0.5);
  EXPECT_EQ(p.load_iterations, 0);
  ASSERT_EQ(p.rigid_walls.size(), 2u);
  EXPECT_EQ(p.rigid_walls[0].motion.type, RigidMotion::Type::sine);
  EXPECT_NEAR(p.rigid_walls[0].vertices[2].y(), 0.08, 1e-15);
  EXPECT_EQ(p.rigid_walls[1].vertices.size(), 3u);
  const RigidWall ramp(p.rigid_walls[1].name, p.rigid_walls[1].vertices, {},
                       p.rigid_walls[1].edge_length);
  EXPECT_EQ(ramp.n_boundary_nodes(), 5u + 6u + 2u);  // sides of 0.05, 0.054, 0.02 m split
}

// A flap hinged on the floor: its base corners rock through the floor's line
// (the part behind it holds no water), which a translation may not do.
TEST(CouplingParams, RotatingWallAboutAPivot) {
  const CouplingParams p = read(R"(
coupling:
  rigid_walls:
    - {name: flap, shape: rectangle, corner: [0.1485, 0.0], size: [0.003, 0.08],
       motion: {type: sine, rotation_deg: 2.0, pivot: [0.15, 0.0], frequency: 2.0}}
)");
  const RigidMotion& m = p.rigid_walls[0].motion;
  EXPECT_NEAR(m.rotation, 2.0 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(m.amplitude, Vec2(0.0, 0.0));
  EXPECT_EQ(m.pivot, Vec2(0.15, 0.0));
  // Without a motion, the moment's point is the first vertex (a rectangle's corner).
  const CouplingParams fixed = read(R"(
coupling:
  rigid_walls:
    - {name: w, shape: rectangle, corner: [0.1, 0.0], size: [0.01, 0.05]}
)");
  EXPECT_EQ(fixed.rigid_walls[0].motion.pivot, Vec2(0.1, 0.0));
  const std::string no_pivot = error_of(R"(
coupling:
  rigid_walls:
    - {name: flap, shape: rectangle, corner: [0.1485, 0.0], size: [0.003, 0.08],
       motion: {type: sine, rotation_deg: 2.0, frequency: 2.0}}
)");
  EXPECT_NE(no_pivot.find("coupling.rigid_walls[0].motion.rotation_deg"), std::string::npos) << no_pivot;
  EXPECT_NE(no_pivot.find("pivot"), std::string::npos) << no_pivot;
  const std::string still = error_of(R"(
coupling:
  rigid_walls:
    - {name: flap, shape: rectangle, corner: [0.1485, 0.0], size: [0.003, 0.08],
       motion: {type: sine, frequency: 2.0}}
)");
  EXPECT_NE(still.find("coupling.rigid_walls[0].motion.amplitude"), std::string::npos) << still;
  // The flap's top, 0.08 m above a pivot 0.005 m from the tank's end wall,
  // swings through that wall at 5 degrees.
  const std::string through = error_of(R"(
coupling:
  rigid_walls:
    - {name: flap, shape: rectangle, corner: [0.0035, 0.0], size: [0.003, 0.08],
       motion: {type: sine, rotation_deg: 5.0, pivot: [0.005, 0.0], frequency: 2.0}}
)");
  EXPECT_NE(through.find("outside the tank"), std::string::npos) << through;
  // A block on the floor may rock on it, not sink through it, rocking or not.
  for (const std::string rotation : {"", "rotation_deg: 1.0, pivot: [0.105, 0.0], "}) {
    const std::string sinks = error_of(R"(
coupling:
  rigid_walls:
    - {name: block, shape: rectangle, corner: [0.1, 0.0], size: [0.01, 0.05],
       motion: {type: sine, amplitude: [0.0, -0.005], )" + rotation + R"(frequency: 2.0}}
)");
    EXPECT_NE(sinks.find("outside the tank"), std::string::npos) << rotation << ": " << sinks;
  }
}

TEST(CouplingParams, RejectsBadInput) {
  EXPECT_NE(error_of("coupling: {tunnelling_fractio: 0.5}").find("tunnelling_fractio"),
            std::string::npos);
  EXPECT_NE(error_of("coupling: {tunnelling_fraction: 1.5}").find("coupling.tunnelling_fraction"),
            std::string::npos);
  EXPECT_NE(error_of("coupling: {active_set_max_iterations: 0}").find("active_set_max_iterations"),
            std::string::npos);
  EXPECT_NE(error_of("coupling: {load_iterations: 11}").find("coupling.load_iterations"), std::string::npos);
  EXPECT_NE(error_of("coupling: {load_iterations: -1}").find("coupling.load_iterations"), std::string::npos);
  const std::string cw = error_of(R"(
coupling:
  rigid_walls:
    - {name: w, shape: polygon, vertices: [[0.0, 0.0], [0.0, 0.02], [0.05, 0.0]]}
)");
  EXPECT_NE(cw.find("coupling.rigid_walls[0].vertices"), std::string::npos) << cw;
  EXPECT_NE(cw.find("counter-clockwise"), std::string::npos) << cw;
  const std::string crossing = error_of(R"(
coupling:
  rigid_walls:
    - {name: w, shape: polygon, vertices: [[0.0, 0.0], [0.05, 0.05], [0.05, 0.0], [0.0, 0.05]]}
)");
  EXPECT_NE(crossing.find("crosses itself"), std::string::npos) << crossing;
  const std::string outside = error_of(R"(
coupling:
  rigid_walls:
    - {name: w, shape: rectangle, corner: [0.28, 0.0], size: [0.01, 0.05],
       motion: {type: sine, amplitude: [0.02, 0.0], frequency: 1.0}}
)");
  EXPECT_NE(outside.find("outside the tank"), std::string::npos) << outside;
  EXPECT_NE(outside.find("scene.yaml:"), std::string::npos) << outside;
  EXPECT_NE(error_of(R"(
coupling:
  rigid_walls:
    - {name: w, shape: circle}
)").find("shape"), std::string::npos);
  EXPECT_NE(error_of(R"(
coupling:
  rigid_walls:
    - {name: w, shape: rectangle, corner: [0.1, 0.0], size: [0.01, 0.05], colour: red}
)").find("colour"), std::string::npos);
  EXPECT_NE(error_of(R"(
coupling:
  rigid_walls:
    - {name: w, shape: rectangle, corner: [0.1, 0.0], size: [0.01, 0.05]}
    - {name: w, shape: rectangle, corner: [0.2, 0.0], size: [0.01, 0.05]}
)").find("same name"), std::string::npos);
}
