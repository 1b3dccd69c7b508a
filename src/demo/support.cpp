#include "demo/support.h"

#include <algorithm>
#include <cmath>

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

}  // namespace di::demo
