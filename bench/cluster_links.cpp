// How many initial links the cluster tree would leave (issue 14, the plan in
// server/engine/README.md "Clusters"), measured on the furnished offices before the solver
// uses clusters: for each receiver root polygon (and work-plane point), the source cluster
// tree is walked top-down; a cluster whose visible transfer bound is at most tau becomes one
// link, others are opened, and a leaf's members become today's polygon links. Prints, per
// office size and tau, the links against today's receivers x sources, the time of the walk
// (bounds only: no shaft tests, no form-factor bounds of the polygon links), and the largest
// sum over one receiver of the accepted clusters' bounds (the form factor left as [0, upper]).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <queue>
#include <vector>

#include "bench/furnished_office.h"
#include "luxbound/scene.h"
#include "server/api/scene_conversion.h"
#include "src/bounds/cluster_transfer_bound.h"
#include "src/hierarchy/cluster_tree.h"
#include "src/hierarchy/element_tree.h"

namespace luxbound {
namespace {

using Clock = std::chrono::steady_clock;

struct Count {
  int64_t cluster_links = 0, polygon_links = 0;
  double worst_open_share = 0;  // the largest sum of accepted cluster bounds at one receiver
};

// Opens the cluster of largest bound (or any not separated) until the bounds of the clusters
// left add up to at most `share`: the receiver's part of the tolerance, met by construction.
template <class Bound>
void walk_budgeted(const ClusterTree& tree, double share, int self,
                   const std::vector<int>& source_root, const Bound& bound, Count& count) {
  std::priority_queue<std::pair<double, int>> open;  // (bound, node); +inf: must be opened
  double total = 0;
  auto push = [&](int node) {
    const double b = bound(tree.nodes()[node]);
    if (b == 0) return;
    const double key = b < 0 ? 1e300 : b;
    if (key < 1e300) total += key;
    open.push({key, node});
  };
  push(0);
  while (!open.empty() && (open.top().first >= 1e300 || total > share)) {
    const auto [b, index] = open.top();
    open.pop();
    if (b < 1e300) total -= b;
    const ClusterNode& node = tree.nodes()[index];
    if (node.leaf()) {
      for (int m : tree.members(node)) count.polygon_links += source_root[m] != self;
      continue;
    }
    push(node.first_child);
    push(node.first_child + 1);
  }
  count.cluster_links += static_cast<int64_t>(open.size());
  count.worst_open_share = std::max(count.worst_open_share, std::max(0.0, total));
}

// Walks the tree for one receiver; `bound(node)` gives the visible bound, or < 0 to open.
template <class Bound>
void walk(const ClusterTree& tree, double tau, int self, const std::vector<int>& source_root,
          const Bound& bound, Count& count) {
  double share = 0;
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const ClusterNode& node = tree.nodes()[stack.back()];
    stack.pop_back();
    const double b = bound(node);
    if (b == 0) continue;  // every member faces away or lies below the receiver's horizon
    if (b > 0 && b <= tau) {
      ++count.cluster_links;
      share += b;
      continue;
    }
    if (node.leaf()) {
      for (int m : tree.members(node)) count.polygon_links += source_root[m] != self;
      continue;
    }
    stack.push_back(node.first_child + 1);
    stack.push_back(node.first_child);
  }
  count.worst_open_share = std::max(count.worst_open_share, share);
}

void run(int cells) {
  auto scene = api::to_engine_scene(bench::furnished_office(cells));
  if (!scene.ok()) {
    std::cerr << scene.status() << "\n";
    std::exit(1);
  }
  const ElementTree elements(*scene);
  const auto& el = elements.elements();
  std::vector<int> sources, receivers;
  std::vector<const ConvexPolygon*> polygons;
  for (int r : elements.roots()) {
    if (el[r].is_source) {
      sources.push_back(r);
      polygons.push_back(&el[r].poly);
    }
    if (el[r].is_source) receivers.push_back(r);  // the default outputs ask for no surface
  }
  std::vector<std::pair<Vec3, Vec3>> points;
  for (const CalculationGrid& g : scene->grids)
    for (int j = 0; j < g.count_v; ++j)
      for (int i = 0; i < g.count_u; ++i)
        points.push_back(
            {g.origin + g.edge_u * ((i + 0.5) / g.count_u) + g.edge_v * ((j + 0.5) / g.count_v),
             g.normal});
  const auto t_build = Clock::now();
  const ClusterTree tree(polygons);
  const double build_s = std::chrono::duration<double>(Clock::now() - t_build).count();
  std::vector<int> source_root;
  for (int s : sources) source_root.push_back(el[s].root_polygon);
  const int64_t today = static_cast<int64_t>(receivers.size()) * (sources.size() - 1) +
                        static_cast<int64_t>(points.size()) * sources.size();
  struct Rule {
    bool budgeted;
    double value;
  };
  for (const Rule rule :
       {Rule{false, 1e-2}, Rule{false, 1e-3}, Rule{true, 0.05}, Rule{true, 0.01}}) {
    Count count;
    const auto t0 = Clock::now();
    auto one = [&](int self, const auto& bound) {
      if (rule.budgeted) {
        walk_budgeted(tree, rule.value, self, source_root, bound, count);
      } else {
        walk(tree, rule.value, self, source_root, bound, count);
      }
    };
    for (int r : receivers) {
      const ClusterReceiver region = ClusterReceiver::polygon(el[r].poly);
      one(el[r].root_polygon, [&](const ClusterNode& node) {
        const ClusterTransferBound b = cluster_transfer_bound(region, SourceCluster::of(node));
        return b.separated ? b.visible : -1.0;
      });
    }
    for (const auto& [x, n] : points) {
      one(-1, [&](const ClusterNode& node) {
        const ClusterTransferBound b = point_cluster_transfer_bound(x, n, SourceCluster::of(node));
        return b.separated ? b.visible : -1.0;
      });
    }
    const double walk_s = std::chrono::duration<double>(Clock::now() - t0).count();
    const int64_t links = count.cluster_links + count.polygon_links;
    std::printf("| %dx%d | %zu | %zu | %s %g | %lld | %lld | %lld | %.3f | %.3f | %.3f | %.4f |\n",
                cells, cells, sources.size(), points.size(),
                rule.budgeted ? "share <=" : "each <=", rule.value, static_cast<long long>(today),
                static_cast<long long>(links), static_cast<long long>(count.cluster_links),
                static_cast<double>(links) / static_cast<double>(today), build_s, walk_s,
                count.worst_open_share);
    std::fflush(stdout);
  }
}

}  // namespace
}  // namespace luxbound

int main(int argc, char** argv) {
  std::printf(
      "| cells | polygons | grid points | rule | links today | links | of which clusters | "
      "ratio | tree s | walk s | largest open share |\n|---:|---:|---:|---:|---:|---:|---:|---:|"
      "---:|---:|---:|\n");
  std::vector<int> sizes{1, 2, 4, 6, 12, 23};
  if (argc > 1) {
    sizes.clear();
    for (int i = 1; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  }
  for (int cells : sizes) luxbound::run(cells);
}
