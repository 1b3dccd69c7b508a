#include "demo/support.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace di::demo {

double support_below(const world::Scene& s, int index) {
  const world::Body& b = s.bodies[static_cast<std::size_t>(index)];
  const Eigen::Vector3d c = b.pose.translation();
  double top = s.table.top();
  for (const world::Fixture& f : s.fixtures) {
    const world::PlacementRegion r = world::placement_region(f);
    const Eigen::Vector3d local = f.pose.inverse() * c;
    if (std::abs(local.x()) <= r.half_extents.x() && std::abs(local.y()) <= r.half_extents.y())
      top = std::max(top, f.pose.translation().z() + r.floor);
  }
  for (std::size_t j = 0; j < s.bodies.size(); ++j) {
    const int o = static_cast<int>(j);
    if (o == index || s.holding(o))
      continue;
    const world::Body& other = s.bodies[j];
    const world::Footprint f = world::footprint(other);
    const bool under = c.x() >= f.min.x() && c.x() <= f.max.x() && c.y() >= f.min.y() &&
                       c.y() <= f.max.y() && world::top_z(other) < c.z();
    if (under)
      top = std::max(top, world::top_z(other));
  }
  return top;
}

double support_gap(const world::Scene& s, int index) {
  return world::bottom_z(s.bodies[static_cast<std::size_t>(index)]) - support_below(s, index);
}

void settle(world::Scene& s, const std::vector<double>& within) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < s.bodies.size(); ++i)
    if (within[i] >= 0)
      order.push_back(i);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return world::bottom_z(s.bodies[a]) < world::bottom_z(s.bodies[b]);
  });
  for (const std::size_t i : order) {
    world::Body& b = s.bodies[i];
    const world::Pose was = b.pose;
    const Eigen::Vector3d c = was.translation();
    b.pose = world::make_pose(c.x(), c.y(), c.z(), world::yaw_of(was));
    const double gap = support_gap(s, static_cast<int>(i));
    if (std::abs(gap) <= within[i])
      b.pose.translation().z() -= gap;
    else
      b.pose = was;  // not at rest on anything near: as it was seen
  }
}

void settle(world::Scene& s, double within) {
  std::vector<double> limits(s.bodies.size(), within);
  for (std::size_t i = 0; i < limits.size(); ++i)
    if (s.holding(static_cast<int>(i)))
      limits[i] = -1;
  settle(s, limits);
}

bool in_through_support(const LogicalState& state, const std::string& x, const std::string& p) {
  return std::any_of(state.begin(), state.end(), [&](const NamedAtom& a) {
    return a.predicate == "on" && a.args.size() == 2 && a.args[0] == x &&
           state.contains(NamedAtom{"in", {a.args[1], p}});
  });
}

}  // namespace di::demo
