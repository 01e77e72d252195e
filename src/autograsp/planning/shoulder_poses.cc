#include "autograsp/planning/shoulder_poses.h"

namespace autograsp::planning {

Result<std::vector<ShoulderPose>> ShoulderPoses(const robot::RobotPackage& package,
                                                const ReachabilityMap& map) {
  const robot::RobotDescription& d = package.description;
  const std::string where = package.dir + "/robot.json: ";
  const robot::ChainDescription* arm = nullptr;
  for (const auto& c : d.chains)
    if (c.name == map.chain) arm = &c;
  if (!arm)
    return InvalidInput(where + "no chain '" + map.chain + "', which the map was built for");
  const robot::ChainDescription* carrier = nullptr;
  for (const auto& c : d.chains)
    if (c.tip == arm->base) carrier = &c;
  std::vector<ShoulderPose> out;
  if (!carrier) {
    if (arm->base != d.base)
      return InvalidInput(where + "no chain ends at '" + arm->base + "', the root of chain '" +
                          arm->name + "', and it is not the base body '" + d.base + "'");
    ShoulderPose p;
    p.name = "fixed";
    p.X_B_S = map.X_R_S;
    out.push_back(p);
    return out;
  }
  if (carrier->base != d.base)
    return InvalidInput(where + "chain '" + carrier->name + "' carries the arm but starts at '" +
                        carrier->base + "', not at the base body '" + d.base + "'");
  auto it = d.poses.find(carrier->name);
  if (it == d.poses.end() || it->second.empty())
    return InvalidInput(where + "chain '" + carrier->name +
                        "' carries the arm but has no named poses (\"poses\": {\"" + carrier->name +
                        "\": {...}})");
  auto kin = robot::ArmKinematics::Create(package.model, carrier->base, carrier->tip);
  if (!kin.ok()) return kin.status();
  for (const auto& [name, q] : it->second) {
    ShoulderPose p;
    p.name = name;
    p.q = q;
    p.X_B_S = kin->ForwardKinematics(q) * map.X_R_S;
    out.push_back(p);
  }
  return out;
}

}  // namespace autograsp::planning
