// exact: the optimum of eq. (4) over the candidate nodes, by label setting on the time-ordered DAG.
//
// A label at node v is a path from the virtual start ending in v: its profit, and the set of its
// targets that still have a node later than v (the only ones that could be repeated, eq. 4d).
// Nodes are processed in time order; each label of each predecessor is extended to v unless v's
// target is in its set. A label dominates another at the same node when it earns at least as much
// and its set is a subset: every completion of the second is open to the first. Nodes of profit 0
// are left out: eq. (1) is subadditive and eq. (2) a metric, so dropping a node from a feasible
// sequence keeps it feasible, and such nodes add nothing.
//
// At the time limit (or the label budget) the search stops where it is: the nodes before that
// point carry all their labels, the later ones none. It returns the better of its best label
// completed by the greedy rule and the greedy schedule itself, and an upper bound that holds for
// every path: one that touches a searched node has a prefix whose profit some kept label at its
// last searched node u matches or beats, plus at most the best relaxed completion after u (a
// longest path that may repeat targets); one that does not starts at an unsearched node v and earns
// at most relaxed(v). So a stopped search says how far it got and how far from proven it is,
// within its limit, instead of claiming an optimum.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "core/schedule/environment.hpp"
#include "core/schedule/schedulers.hpp"
#include "core/geometry/transition.hpp"

namespace aeos {

namespace {

struct Label {
  double profit;
  int parent_node;   // -1: the virtual start
  int parent_label;
  uint32_t set_begin;
  uint32_t set_size;
};

// The path of a label, from the start.
std::vector<int> path_of(const std::vector<std::vector<Label>>& labels, int node, int label) {
  std::vector<int> path;
  for (int v = node, k = label; v >= 0;) {
    path.push_back(v);
    const Label& l = labels[static_cast<size_t>(v)][static_cast<size_t>(k)];
    v = l.parent_node, k = l.parent_label;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

Schedule schedule_exact(const SchedulingGraph& graph, const SchedulerOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const Instance& inst = graph.instance();
  const auto& nodes = inst.nodes;

  // Useful nodes in time order, and the last useful time of each target.
  std::vector<int> order;
  for (int v : graph.time_order())
    if (nodes[static_cast<size_t>(v)].profit > 0.0) order.push_back(v);
  std::vector<double> last_time(inst.targets.size(), -1e300);
  for (int v : order) last_time[static_cast<size_t>(nodes[static_cast<size_t>(v)].target)] = nodes[static_cast<size_t>(v)].t_s;

  // Relaxed bound: best profit of a path starting at v, repeats allowed (backwards over the DAG).
  std::vector<double> relaxed(nodes.size(), 0.0);
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    double tail = 0.0;
    graph.successors(*it).for_each([&](int w) {
      if (nodes[static_cast<size_t>(w)].profit > 0.0) tail = std::max(tail, relaxed[static_cast<size_t>(w)]);
    });
    relaxed[static_cast<size_t>(*it)] = nodes[static_cast<size_t>(*it)].profit + tail;
  }

  std::vector<std::vector<Label>> labels(nodes.size());
  std::vector<int32_t> pool;  // the label sets, back to back, each sorted
  long long created = 0;
  size_t searched = 0;  // order[0, searched) carry all their labels
  std::string stop;

  std::vector<Label> fresh;
  std::vector<int32_t> scratch;
  std::vector<int> preds;
  for (; searched < order.size(); ++searched) {
    const int v = order[searched];
    char why[96] = "";
    if (elapsed() > options.time_limit_s)
      std::snprintf(why, sizeof why, "its time limit (%g s)", options.time_limit_s);
    else if (created > options.max_labels)
      std::snprintf(why, sizeof why, "its label budget (%lld labels)", options.max_labels);
    if (why[0] != '\0') {
      stop = why;
      break;
    }
    if (options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed)) throw Cancelled();
    const Node& nv = nodes[static_cast<size_t>(v)];
    const double t_v = nv.t_s;

    // Predecessors among useful nodes: earlier nodes with an edge to v.
    preds.clear();
    for (int u : order) {
      if (nodes[static_cast<size_t>(u)].t_s >= t_v) break;
      if (graph.successors(u).test(v)) preds.push_back(u);
    }

    fresh.clear();
    const size_t pool_mark = pool.size();
    auto add = [&](double profit, int pnode, int plabel, const int32_t* set, uint32_t n) {
      const auto begin = static_cast<uint32_t>(pool.size());
      // Keep the targets still open after t_v, plus v's own target if it has a later node.
      bool placed = false;
      auto push_if_open = [&](int32_t tg) {
        if (last_time[static_cast<size_t>(tg)] > t_v) pool.push_back(tg);
      };
      for (uint32_t k = 0; k < n; ++k) {
        if (!placed && set[k] > nv.target) push_if_open(nv.target), placed = true;
        push_if_open(set[k]);
      }
      if (!placed) push_if_open(nv.target);
      fresh.push_back({profit, pnode, plabel, begin, static_cast<uint32_t>(pool.size() - begin)});
    };
    if (graph.start_successors().test(v)) add(nv.profit, -1, -1, nullptr, 0);
    for (int u : preds) {
      const auto& lu = labels[static_cast<size_t>(u)];
      for (size_t k = 0; k < lu.size(); ++k) {
        const Label& l = lu[k];
        const int32_t* s = pool.data() + l.set_begin;
        if (std::binary_search(s, s + l.set_size, nv.target)) continue;
        // `add` may grow the pool: copy the parent's set out first.
        scratch.assign(s, s + l.set_size);
        add(l.profit + nv.profit, u, static_cast<int>(k), scratch.data(), static_cast<uint32_t>(scratch.size()));
      }
    }
    created += static_cast<long long>(fresh.size());

    // Pareto filter: by profit, best first; drop any label whose set contains a kept label's set.
    std::sort(fresh.begin(), fresh.end(), [](const Label& a, const Label& b) {
      return a.profit != b.profit ? a.profit > b.profit : a.set_size < b.set_size;
    });
    auto& kept = labels[static_cast<size_t>(v)];
    for (const Label& cand : fresh) {
      const int32_t* cs = pool.data() + cand.set_begin;
      bool dominated = false;
      for (const Label& k : kept) {
        const int32_t* ks = pool.data() + k.set_begin;
        if (k.set_size <= cand.set_size && std::includes(cs, cs + cand.set_size, ks, ks + k.set_size)) {
          dominated = true;
          break;
        }
      }
      if (!dominated) kept.push_back(cand);
    }
    // Compact the pool: move the kept sets down over this node's scratch area.
    std::vector<int32_t> keep_sets;
    for (Label& k : kept) {
      const auto b = static_cast<uint32_t>(keep_sets.size());
      keep_sets.insert(keep_sets.end(), pool.begin() + k.set_begin, pool.begin() + k.set_begin + k.set_size);
      k.set_begin = b;
    }
    pool.resize(pool_mark);
    for (Label& k : kept) k.set_begin += static_cast<uint32_t>(pool_mark);
    pool.insert(pool.end(), keep_sets.begin(), keep_sets.end());
  }

  // The best label anywhere ends the best path found; the bound (see the top) over the searched
  // nodes' labels and the unsearched start nodes.
  int best_node = -1, best_label = -1;
  double best = 0.0, bound = 0.0;
  for (size_t i = 0; i < searched; ++i) {
    const int v = order[i];
    const auto& lv = labels[static_cast<size_t>(v)];
    const double tail = relaxed[static_cast<size_t>(v)] - nodes[static_cast<size_t>(v)].profit;
    for (size_t k = 0; k < lv.size(); ++k) {
      if (lv[k].profit > best) best = lv[k].profit, best_node = v, best_label = static_cast<int>(k);
      bound = std::max(bound, lv[k].profit + tail);
    }
  }
  for (size_t i = searched; i < order.size(); ++i)
    if (graph.start_successors().test(order[i])) bound = std::max(bound, relaxed[static_cast<size_t>(order[i])]);

  Schedule s;
  const std::vector<int> path = best_node >= 0 ? path_of(labels, best_node, best_label) : std::vector<int>{};
  if (stop.empty()) {
    Attitude prev = kStartAttitude;
    for (int v : path) {
      const Node& n = nodes[static_cast<size_t>(v)];
      s.observations.push_back({n, v, transition_time_s(prev, n.attitude)});
      prev = n.attitude;
    }
    s.report.proven_optimal = true;
    bound = best;
  } else {
    Environment env(graph);
    for (int v : path) env.step(v);
    greedy_complete(env);
    s = env.schedule();
    if (Schedule g = schedule_greedy(graph); g.total_profit() > s.total_profit()) s = std::move(g);
    s.report = {};
    s.report.proven_optimal = s.total_profit() >= bound - 1e-9;
    char buf[200];
    std::snprintf(buf, sizeof buf, "stopped at %s after %zu of %zu useful nodes (%.0f %%)", stop.c_str(), searched,
                  order.size(), 100.0 * static_cast<double>(searched) / static_cast<double>(order.size()));
    s.report.stopped = buf;
  }
  s.algorithm = "exact";
  s.report.wall_s = elapsed();
  s.report.labels = created;
  s.report.upper_bound = std::max(bound, s.total_profit());
  return s;
}

}  // namespace aeos
