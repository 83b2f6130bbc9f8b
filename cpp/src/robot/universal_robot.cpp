// The UR family: DH tables, velocity limits, and each arm as a SerialRobot.
#include "rvc/robot/universal_robot.hpp"

#include <algorithm>
#include <cctype>

#include "rvc/error.hpp"

namespace rvc::robot {
namespace {

struct Model {
  UrModel model;
  const char* name;
  UrGeometry g;
  double wrist_speed, shoulder_speed, elbow_speed;  // degrees per second
};

// Universal Robots, "DH parameters for calculations of kinematics and dynamics"; speeds from
// the arms' technical specifications (base and shoulder, elbow, wrists).
const Model kModels[] = {
    {UrModel::UR3, "UR3", {0.1519, -0.24365, -0.21325, 0.11235, 0.08535, 0.0819}, 360, 180, 180},
    {UrModel::UR5, "UR5", {0.089159, -0.425, -0.39225, 0.10915, 0.09465, 0.0823}, 180, 180, 180},
    {UrModel::UR10, "UR10", {0.1273, -0.612, -0.5723, 0.163941, 0.1157, 0.0922}, 180, 120, 180},
    {UrModel::UR3e, "UR3e", {0.15185, -0.24355, -0.2132, 0.13105, 0.08535, 0.0921}, 360, 180, 180},
    {UrModel::UR5e, "UR5e", {0.1625, -0.425, -0.3922, 0.1333, 0.0997, 0.0996}, 180, 180, 180},
    {UrModel::UR10e, "UR10e", {0.1807, -0.6127, -0.57155, 0.17415, 0.11985, 0.11655}, 180, 120, 180},
    {UrModel::UR16e, "UR16e", {0.1807, -0.4784, -0.36, 0.17415, 0.11985, 0.11655}, 180, 120, 180},
};

const Model& lookup(UrModel m) {
  for (const Model& x : kModels)
    if (x.model == m) return x;
  throw InvalidInput("unknown UR model");
}

std::vector<DhRow> table(UrModel m) {
  const UrGeometry& g = lookup(m).g;
  return {{0, M_PI / 2, g.d1, 0}, {g.a2, 0, 0, 0},         {g.a3, 0, 0, 0},
          {0, M_PI / 2, g.d4, 0}, {0, -M_PI / 2, g.d5, 0}, {0, 0, g.d6, 0}};
}

std::vector<Joint> ur_joints(UrModel m, const Vector6d& lower, const Vector6d& upper) {
  static const char* names[6] = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                 "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  const Vector6d v = ur_velocity_limits(m);
  const std::vector<DhRow> rows = table(m);
  std::vector<Joint> joints(6);
  for (int i = 0; i < 6; ++i) {
    Joint& j = joints[i];
    const DhRow& r = rows[i];
    // Rz(0) Tz(d) Tx(a) Rx(alpha) with exact zeros for alpha = 0, +-pi/2.
    const double ca = std::abs(r.alpha) == M_PI / 2 ? 0.0 : std::cos(r.alpha),
                 sa = r.alpha > 0 ? 1.0 : (r.alpha < 0 ? -1.0 : 0.0);
    j.tip.linear() << 1, 0, 0, 0, ca, -sa, 0, sa, ca;
    j.tip.translation() << r.a, 0, r.d;
    j.name = names[i];
    j.link = i == 5 ? "flange" : str("link", i + 1);
    j.lower = lower[i], j.upper = upper[i], j.velocity = v[i];
  }
  return joints;
}

}  // namespace

const std::vector<UrModel>& ur_models() {
  static const std::vector<UrModel> all = [] {
    std::vector<UrModel> v;
    for (const Model& x : kModels) v.push_back(x.model);
    return v;
  }();
  return all;
}

const UrGeometry& ur_geometry(UrModel m) { return lookup(m).g; }
const char* ur_name(UrModel m) { return lookup(m).name; }

UrModel ur_model(const std::string& name) {
  auto lower = [](std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
  };
  std::string known;
  for (const Model& x : kModels) {
    if (lower(x.name) == lower(name)) return x.model;
    known += (known.empty() ? "" : ", ") + std::string(x.name);
  }
  throw InvalidInput(str("unknown UR model '", name, "' (known: ", known, ")"));
}

Vector6d ur_velocity_limits(UrModel m) {
  const Model& x = lookup(m);
  Vector6d v;
  v << x.shoulder_speed, x.shoulder_speed, x.elbow_speed, x.wrist_speed, x.wrist_speed, x.wrist_speed;
  return v * (M_PI / 180);
}

UniversalRobot::UniversalRobot(UrModel model, const Eigen::Isometry3d& tool, const Vector6d& lower,
                               const Vector6d& upper, const Eigen::Isometry3d& base)
    : SerialRobot(ur_joints(model, lower, upper), base, tool, ur_name(model), "base"),
      model_(model),
      base_inv_(base.inverse(Eigen::Isometry)),
      tool_inv_(tool.inverse(Eigen::Isometry)) {}

std::array<DhRow, 6> UniversalRobot::dh() const {
  const std::vector<DhRow> t = table(model_);
  std::array<DhRow, 6> a;
  std::copy(t.begin(), t.end(), a.begin());
  return a;
}

}  // namespace rvc::robot
