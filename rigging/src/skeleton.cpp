#include <rigging/skeleton.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <tuple>

#include "union_find.h"

namespace posable::rigging {

Skeleton build_skeleton(const SphereMesh& mesh) {
  const auto n = static_cast<int>(mesh.spheres.size());
  std::vector<std::vector<int>> adjacent(static_cast<std::size_t>(n));
  UnionFind groups(n);
  for (const auto& [a, b] : mesh.edges) {
    adjacent[a].push_back(b);
    adjacent[b].push_back(a);
    groups.unite(a, b);
  }

  // Members of each group, and the group's centre weighted by radius: a sphere counts for the
  // length of body it spans, so one big sphere (a robot's head) does not pull the centre onto
  // itself the way its volume would, and the root stays on the trunk between the limbs.
  std::vector<std::vector<int>> members(static_cast<std::size_t>(n));
  for (int s = 0; s < n; ++s) members[groups.find(s)].push_back(s);
  std::vector<int> group_roots;
  for (int s = 0; s < n; ++s) {
    if (!members[s].empty()) group_roots.push_back(s);
  }
  std::stable_sort(group_roots.begin(), group_roots.end(),
                   [&](int a, int b) { return members[a].size() > members[b].size(); });

  Skeleton skeleton;
  skeleton.joint_of.assign(static_cast<std::size_t>(n), -1);
  std::vector<int> parent_sphere(static_cast<std::size_t>(n), -1);
  for (int g : group_roots) {
    const std::vector<int>& group = members[g];
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double weight = 0.0;
    for (int s : group) {
      const double r = std::max(mesh.spheres[s].radius, 1e-9);
      centre += r * mesh.spheres[s].center;
      weight += r;
    }
    centre /= weight;
    // A sphere at a limb's tip is not the body, whatever its size (a robot's big head): the root
    // is among the spheres that hold no tip. Where every sphere holds one, at few handles, the
    // body is the sphere where the most limbs meet, the one with the most neighbours (a table's
    // top, a stool's seat, a robot's hips, not a foot), and among those the one whose tip is a
    // bump of it, the least prominent.
    const auto prominence = [&](int s) {
      return mesh.tip_prominence.empty() ? 0.0 : mesh.tip_prominence[static_cast<std::size_t>(s)];
    };
    double least = std::numeric_limits<double>::infinity();
    for (int s : group) least = std::min(least, prominence(s));
    std::size_t most = 0;  // neighbours a candidate needs
    if (least > 0.0) {
      for (int s : group) most = std::max(most, adjacent[s].size());
      least = std::numeric_limits<double>::infinity();
      for (int s : group) {
        if (adjacent[s].size() == most) least = std::min(least, prominence(s));
      }
    }
    int root = group.front();
    double best = -std::numeric_limits<double>::infinity();
    for (int s : group) {
      if (adjacent[s].size() < most || prominence(s) != least) continue;
      const double score = mesh.spheres[s].radius - (mesh.spheres[s].center - centre).norm();
      if (score > best) {
        best = score;
        root = s;
      }
    }

    // Prim's minimum spanning tree from the root.
    std::vector<int> local(static_cast<std::size_t>(n), -1);
    for (std::size_t i = 0; i < group.size(); ++i) local[group[i]] = static_cast<int>(i);
    using Item = std::tuple<double, int, int>;  // distance, sphere, parent sphere
    std::priority_queue<Item, std::vector<Item>, std::greater<>> frontier;
    std::vector<char> in_tree(group.size(), 0);
    std::vector<std::vector<int>> children(group.size());
    frontier.emplace(0.0, root, -1);
    while (!frontier.empty()) {
      const auto [d, s, p] = frontier.top();
      frontier.pop();
      if (in_tree[local[s]]) continue;
      in_tree[local[s]] = 1;
      if (p >= 0) {
        children[local[p]].push_back(s);
        parent_sphere[s] = p;
      }
      for (int t : adjacent[s]) {
        if (!in_tree[local[t]]) {
          frontier.emplace((mesh.spheres[s].center - mesh.spheres[t].center).norm(), t, s);
        }
      }
    }

    // Breadth-first numbering so parents come before children.
    std::queue<int> order;
    order.push(root);
    skeleton.roots += 1;
    while (!order.empty()) {
      const int s = order.front();
      order.pop();
      const int joint = static_cast<int>(skeleton.joints.size());
      skeleton.joint_of[s] = joint;
      skeleton.sphere_of.push_back(s);
      skeleton.joints.push_back(mesh.spheres[s]);
      skeleton.parent.push_back(parent_sphere[s] < 0 ? -1 : skeleton.joint_of[parent_sphere[s]]);
      std::vector<int>& kids = children[local[s]];
      std::sort(kids.begin(), kids.end());
      for (int c : kids) order.push(c);
    }
  }
  return skeleton;
}

}  // namespace posable::rigging
